#include "plan/zmp_qp.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/config_error.h"
#include "plan/gait_problem.h"
#include "plan_test_problems.h"
#include "../testing/default_robot.h"

namespace alphred::plan {
namespace {

using testing::ExpectFeasible;


TEST(ZmpQp, TrotSatisfiesEveryConstraint) {
  const PlanProblem pb = MakeGaitPlanProblem(testing::TrotSpec(0.4));
  ZmpQpPlanner planner;
  ComPlan plan;
  const PlanResult r = planner.Solve(pb, &plan);
  ASSERT_EQ(r.status, PlanStatus::kSolved) << ToString(r.status);
  ExpectFeasible(pb, plan);
  // The trot's CoP moves between the diagonals' mid-points: the CoM ends where asked.
  EXPECT_NEAR(plan.Sample(pb.duration_s).p_PC_m.x(), pb.rf_P_m.x(), 1e-9);
}

TEST(ZmpQp, EveryGaitIncludingLineAndPointSupport) {
  struct Case { GaitType gait; double stance, swing; };
  for (const Case& cs : {Case{GaitType::kWalk, 0.45, 0.15}, Case{GaitType::kPace, 0.25, 0.15},
                         Case{GaitType::kBound, 0.2, 0.1}, Case{GaitType::kAmble, 0.3, 0.2},
                         Case{GaitType::kPronk, 0.3, 0.1}}) {
    SCOPED_TRACE(ToString(cs.gait));
    const PlanProblem pb = MakeGaitPlanProblem(testing::GaitSpec(cs.gait, cs.stance, cs.swing, 0.2, 2));
    ZmpQpPlanner planner;
    ComPlan plan;
    const PlanResult r = planner.Solve(pb, &plan);
    ASSERT_EQ(r.status, PlanStatus::kSolved) << ToString(r.status);
    ExpectFeasible(pb, plan);
  }
}

TEST(ZmpQp, StepUpUsesThe3dDynamics) {
  // Front feet land 0.1 m higher: the height cycloid D (3.23) rises and omega^2 changes.
  PlanProblem pb = MakeGaitPlanProblem(testing::TrotSpec(0.3));
  for (int j : {0, 3}) {
    for (int i = 0; i < pb.feet[j].num_steps; ++i) pb.feet[j].steps[i].p_P_m.z() = 0.1;
  }
  ZmpQpPlanner planner;
  ComPlan plan;
  ASSERT_EQ(planner.Solve(pb, &plan).status, PlanStatus::kSolved);
  ExpectFeasible(pb, plan);
  EXPECT_NEAR(plan.Sample(pb.duration_s).p_PC_m.z(), pb.com_height_m + 0.05, 1e-12);
  bool accelerates_up = false;
  for (int k = 0; k < plan.num_segments; ++k) accelerates_up |= plan.Sample(plan.segments[k].t0_s).a_PC_mps2.z() > 0.1;
  EXPECT_TRUE(accelerates_up);
}

// D 3.3.2, Fig. 3.4: four feet down, the left pair alone, a short four-foot transition, the
// right pair alone, four feet to rest. Without the acceleration cost the loading cost puts
// the CoP in the middle of the transition's support at once, far from the swaying CoM, and
// the CoM accelerates hard; with it the CoP walks across. (On a two-foot line the CoP's
// lateral position is fixed, so the acceleration there, omega^2 times the CoM's distance to
// the line, is the same with or without the cost: the smoothing is in the transition.)
PlanProblem PaceTransition(double transition_s) {
  PlanProblem pb;
  pb.v_nominal_P_m = NominalOffsets(alphred::testing::DefaultRobot().mode_pose(ModePoseId::kDynamic));
  const double t1 = 0.3, line = 0.2;
  pb.duration_s = t1 + 2 * line + transition_s + 0.5;
  for (int j = 0; j < kNumLimbs; ++j) {
    FootSchedule& f = pb.feet[j];
    f.p0_P_m << pb.v_nominal_P_m[j], 0.0;
    f.num_steps = 1;
    const bool left = j < 2;   // limbs 0, 1: +y
    f.steps[0].liftoff_s = left ? t1 + line + transition_s : t1;
    f.steps[0].touchdown_s = left ? t1 + 2 * line + transition_s : t1 + line;
    f.steps[0].p_P_m = f.p0_P_m;
  }
  ValidatePlanProblem(pb);
  return pb;
}

double PeakAccelBetween(const ComPlan& plan, double t0_s, double t1_s) {
  double peak = 0.0;
  for (double t = t0_s + 1e-3; t < t1_s - 1e-9; t += 1e-3) peak = std::max(peak, plan.Sample(t).a_PC_mps2.head<2>().norm());
  return peak;
}

TEST(ZmpQp, AccelerationCostSmoothsPaceTransition) {
  const double transition_s = 0.1, t_begin = 0.5;
  PlanProblem pb = PaceTransition(transition_s);
  ZmpQpPlanner planner;
  ComPlan with_cost, without_cost;
  pb.weights.theta_a = 0.02;
  ASSERT_EQ(planner.Solve(pb, &with_cost).status, PlanStatus::kSolved);
  ExpectFeasible(pb, with_cost);
  pb.weights.theta_a = 0.0;
  ASSERT_EQ(planner.Solve(pb, &without_cost).status, PlanStatus::kSolved);
  ExpectFeasible(pb, without_cost);
  const double peak_with = PeakAccelBetween(with_cost, t_begin, t_begin + transition_s);
  const double peak_without = PeakAccelBetween(without_cost, t_begin, t_begin + transition_s);
  RecordProperty("transition_peak_accel_with_cost_mps2", std::to_string(peak_with));
  RecordProperty("transition_peak_accel_without_cost_mps2", std::to_string(peak_without));
  RecordProperty("plan_peak_accel_with_cost_mps2", std::to_string(testing::PeakAccel(with_cost)));
  RecordProperty("plan_peak_accel_without_cost_mps2", std::to_string(testing::PeakAccel(without_cost)));
  EXPECT_LT(peak_with, 0.8 * peak_without) << peak_with << " vs " << peak_without;
}

// A final foothold held back (as the vision does at an edge) leaves the nominal rest point
// outside its kinematic box D (3.17): no CoM path exists until the rest point moves into
// the final footholds' reach.
TEST(ZmpQp, RestPointFollowsAHeldBackFinalFoothold) {
  PlanProblem pb = MakeGaitPlanProblem(testing::TrotSpec(0.4));
  // A foot of the last pair to land: r_f lies 0.05 m ahead of its box centre (half a stance
  // at 0.4 m/s); held 0.12 m short, r_f is 0.02 m beyond the 0.15 m half box.
  int late = 0;
  for (int j = 1; j < kNumLimbs; ++j)
    if (pb.feet[j].steps[pb.feet[j].num_steps - 1].touchdown_s > pb.feet[late].steps[pb.feet[late].num_steps - 1].touchdown_s)
      late = j;
  FootSchedule& f3 = pb.feet[late];
  f3.steps[f3.num_steps - 1].p_P_m.x() -= 0.12;
  ZmpQpPlanner planner;
  ComPlan plan;
  ASSERT_EQ(planner.Solve(pb, &plan).status, PlanStatus::kInfeasible);
  const Vec2 rf_nominal = pb.rf_P_m;
  const double margin = 0.01;
  ASSERT_TRUE(FitRestPointToFinalFootholds(&pb, margin));
  for (int j = 0; j < kNumLimbs; ++j) {
    const FootSchedule& f = pb.feet[j];
    const Vec2 d = f.Foothold(f.num_steps).head<2>() - pb.rf_P_m - pb.v_nominal_P_m[j];
    EXPECT_LE(std::abs(d.x()), pb.kinematic_half_box_m.x() - margin + 1e-12) << "foot " << j;
    EXPECT_LE(std::abs(d.y()), pb.kinematic_half_box_m.y() - margin + 1e-12) << "foot " << j;
  }
  // The nearest such point: x moves back to the held foot's box edge, y stays.
  const Vec2 held = f3.Foothold(f3.num_steps).head<2>() - pb.v_nominal_P_m[late];
  EXPECT_NEAR(pb.rf_P_m.x(), held.x() + pb.kinematic_half_box_m.x() - margin, 1e-12);
  EXPECT_EQ(pb.rf_P_m.y(), rf_nominal.y());
  ASSERT_EQ(planner.Solve(pb, &plan).status, PlanStatus::kSolved);
  ExpectFeasible(pb, plan);
  EXPECT_NEAR(plan.Sample(pb.duration_s).p_PC_m.x(), pb.rf_P_m.x(), 1e-9);
}

TEST(ZmpQp, RestPointStaysWhenTheFinalFootholdsCannotShareACom) {
  PlanProblem pb = MakeGaitPlanProblem(testing::TrotSpec(0.4));
  pb.feet[0].steps[pb.feet[0].num_steps - 1].p_P_m.x() += 0.2;
  pb.feet[1].steps[pb.feet[1].num_steps - 1].p_P_m.x() -= 0.2;   // 0.4 m apart: boxes 0.3 m long
  const Vec2 rf = pb.rf_P_m;
  EXPECT_FALSE(FitRestPointToFinalFootholds(&pb, 0.01));
  EXPECT_EQ(pb.rf_P_m, rf);
}

TEST(ZmpQp, ReportsTooLongPlans) {
  PlanProblem pb = MakeGaitPlanProblem(testing::TrotSpec(0.0));
  pb.duration_s = 4.0;
  ZmpQpPlanner planner;
  ComPlan plan;
  EXPECT_EQ(planner.Solve(pb, &plan).status, PlanStatus::kBadTimeline);
}

TEST(PlanProblem, BadInputNamesTheKey) {
  PlanProblem pb = MakeGaitPlanProblem(testing::TrotSpec(0.0));
  pb.feet[2].steps[1].alpha = 1.5;
  try {
    ValidatePlanProblem(pb);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "feet[2].steps[1].alpha");
  }
  pb = MakeGaitPlanProblem(testing::TrotSpec(0.0));
  pb.weights.theta_l = 0.0;
  EXPECT_THROW(ValidatePlanProblem(pb), ConfigError);
}

}  // namespace
}  // namespace alphred::plan

#include "gait/footstep_planner.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/config_error.h"
#include "model/robot_model.h"
#include "tolerances.h"

namespace alphred {
namespace {

const RobotModel& Params() {
  static const RobotModel params = LoadRobotModel(ALPHRED_SOURCE_DIR "/robots/alphred2");
  return params;
}

Vec2 Rotate(double a, const Vec2& p) {
  return Vec2(std::cos(a) * p.x() - std::sin(a) * p.y(), std::sin(a) * p.x() + std::cos(a) * p.y());
}

// Trot 0.25 / 0.25 at t = 0.1 s: legs 0, 2 in stance (liftoff in 0.15 s, next touchdown in
// 0.40 s), legs 1, 3 in swing (touchdown in 0.15 s).
class FootstepPlannerTest : public ::testing::Test {
 protected:
  FootstepPlannerTest() : planner_(Params(), ModePoseId::kDynamic), schedule_(GaitType::kTrot, Params().roles, 0.25, 0.25) {
    in_.t_s = 0.1;
    in_.p_WB_m = Vec3(1.0, 2.0, 0.4);
  }
  FootstepPlan Plan() {
    FootstepPlan plan;
    planner_.Plan(schedule_, in_, &plan);
    return plan;
  }
  FootstepPlanner planner_;
  GaitSchedule schedule_;
  FootstepInput in_;
};

TEST_F(FootstepPlannerTest, RaibertTermPlacesTheFootHalfAStanceAhead) {
  in_.v_des_B_mps = Vec2(0.4, 0.0);
  in_.v_WB_mps = Vec3(0.4, 0.0, 0.0);   // tracking: no capture point
  const FootstepPlan plan = Plan();
  // Leg 1 (swing): nominal (-0.38, 0.2) moved by v_d (t_td + T_st/2) = 0.4 (0.15 + 0.125).
  const Foothold& f1 = plan.legs[1].steps[0];
  EXPECT_NEAR(f1.p_W_m.x(), 1.0 - 0.38 + 0.11, test::kPosTolM);
  EXPECT_NEAR(f1.p_W_m.y(), 2.0 + 0.2, test::kPosTolM);
  EXPECT_NEAR(f1.p_W_m.z(), Params().foot_radius_m, test::kPosTolM);
  EXPECT_NEAR(f1.offset_B_m.x(), 0.4 * 0.125, test::kPosTolM);   // the Raibert term
  EXPECT_NEAR(f1.offset_B_m.y(), 0.0, test::kPosTolM);
  EXPECT_NEAR(f1.t_touchdown_s, 0.25, test::kTimeTol);
  EXPECT_NEAR(f1.t_liftoff_s, 0.50, test::kTimeTol);
  EXPECT_FALSE(f1.clamped);
  EXPECT_FALSE(f1.capture_point);
  // Leg 0 (stance): next touchdown in 0.40 s, then a period later.
  const Foothold& f0 = plan.legs[0].steps[0];
  EXPECT_NEAR(f0.p_W_m.x(), 1.0 + 0.38 + 0.4 * (0.40 + 0.125), test::kPosTolM);
  EXPECT_NEAR(f0.p_W_m.y(), 2.0 + 0.2, test::kPosTolM);
  EXPECT_NEAR(f0.t_touchdown_s, 0.5, test::kTimeTol);
  const Foothold& f0b = plan.legs[0].steps[1];
  EXPECT_NEAR(f0b.p_W_m.x(), 1.0 + 0.38 + 0.4 * (0.90 + 0.125), test::kPosTolM);
  EXPECT_NEAR(f0b.t_touchdown_s, 1.0, test::kTimeTol);
  EXPECT_EQ(plan.legs[2].num_steps, 2);
}

TEST_F(FootstepPlannerTest, YawRateRotatesTheNominalFootToMidStance) {
  in_.yaw_rad = 0.3;
  in_.yaw_rate_des_radps = 0.8;
  const FootstepPlan plan = Plan();
  for (int leg : {1, 3}) {   // swing legs: t_td = 0.15, mid-stance 0.275
    const Vec2 p0 = planner_.nominal_foot_B(leg);
    const Vec2 p_H = Rotate(0.8 * 0.275, p0);
    const Vec2 p_W = Vec2(1.0, 2.0) + Rotate(0.3, p_H);
    const Foothold& f = plan.legs[leg].steps[0];
    EXPECT_NEAR(f.p_W_m.x(), p_W.x(), test::kPosTolM);
    EXPECT_NEAR(f.p_W_m.y(), p_W.y(), test::kPosTolM);
    // Offset in the body frame at touchdown: R(w T_st/2) p0 - p0.
    const Vec2 off = Rotate(0.8 * 0.125, p0) - p0;
    EXPECT_NEAR(f.offset_B_m.x(), off.x(), test::kPosTolM);
    EXPECT_NEAR(f.offset_B_m.y(), off.y(), test::kPosTolM);
  }
}

TEST(FootstepPlanner, BodyArcMatchesQuadratureOfTheRotatingVelocity) {
  const Vec2 v(0.3, 0.1);
  const double w = 0.8, tau = 0.53;
  constexpr int n = 2000;   // Simpson's rule on r(tau) = int_0^tau R(w s) v ds
  Vec2 sum = Vec2::Zero();
  for (int k = 0; k <= n; ++k) {
    const double weight = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    sum += weight * Rotate(w * tau * k / n, v);
  }
  const Vec2 r = sum * tau / (3.0 * n);
  const Vec2 r_closed = FootstepPlanner::BodyDisplacement(v, w, tau);
  EXPECT_NEAR(r_closed.x(), r.x(), test::kQuadratureTolM);
  EXPECT_NEAR(r_closed.y(), r.y(), test::kQuadratureTolM);
  const Vec2 r_straight = FootstepPlanner::BodyDisplacement(v, 0.0, tau);
  EXPECT_NEAR(r_straight.x(), 0.3 * tau, test::kPosTolM);
}

TEST_F(FootstepPlannerTest, CombinedVelocityAndYawUseTheArc) {
  in_.v_des_B_mps = Vec2(0.3, 0.1);
  in_.yaw_rate_des_radps = 0.8;
  in_.v_WB_mps = Vec3(0.3, 0.1, 0.0);
  const FootstepPlan plan = Plan();
  const Vec2 p0 = planner_.nominal_foot_B(3);
  const double tm = 0.275, a = 0.8 * tm;
  // r(tm) by hand: (1/w) [[sin a, cos a - 1], [1 - cos a, sin a]] v.
  const Vec2 r((std::sin(a) * 0.3 + (std::cos(a) - 1.0) * 0.1) / 0.8,
               ((1.0 - std::cos(a)) * 0.3 + std::sin(a) * 0.1) / 0.8);
  const Vec2 p = Vec2(1.0, 2.0) + r + Rotate(a, p0);
  EXPECT_NEAR(plan.legs[3].steps[0].p_W_m.x(), p.x(), test::kPosTolM);
  EXPECT_NEAR(plan.legs[3].steps[0].p_W_m.y(), p.y(), test::kPosTolM);
}

TEST_F(FootstepPlannerTest, CapturePointOnlyAboveThresholdAndOnlyForTheFirstStep) {
  in_.yaw_rad = 0.5;   // the velocity error is taken in the heading frame
  in_.v_des_B_mps = Vec2(0.2, 0.0);
  const auto world_velocity = [&](const Vec2& v_H) {
    const Vec2 v = Rotate(0.5, v_H);
    return Vec3(v.x(), v.y(), 0.0);
  };
  in_.v_WB_mps = world_velocity(Vec2(0.2, 0.0));
  const FootstepPlan tracking = Plan();
  // Error 0.14 m/s < 0.15: no change.
  in_.v_WB_mps = world_velocity(Vec2(0.2 + 0.14, 0.0));
  const FootstepPlan small = Plan();
  // Error (0.12, 0.12), |.| = 0.1697 > 0.15: first step moves by sqrt(z0/g) dv, in H.
  const Vec2 dv(0.12, 0.12);
  in_.v_WB_mps = world_velocity(Vec2(0.2, 0.0) + dv);
  const FootstepPlan big = Plan();
  const double z0 = Params().mode_pose(ModePoseId::kDynamic).base_height_m;
  const Vec2 shift_W = Rotate(0.5, std::sqrt(z0 / kGravity) * dv);
  for (int leg = 0; leg < kNumLimbs; ++leg) {
    for (int j = 0; j < 2; ++j) {
      EXPECT_NEAR((small.legs[leg].steps[j].p_W_m - tracking.legs[leg].steps[j].p_W_m).norm(), 0.0, test::kPosTolM);
      EXPECT_FALSE(small.legs[leg].steps[j].capture_point);
    }
    const Vec3 d0 = big.legs[leg].steps[0].p_W_m - tracking.legs[leg].steps[0].p_W_m;
    EXPECT_NEAR(d0.x(), shift_W.x(), test::kPosTolM) << "leg " << leg;
    EXPECT_NEAR(d0.y(), shift_W.y(), test::kPosTolM) << "leg " << leg;
    EXPECT_TRUE(big.legs[leg].steps[0].capture_point);
    EXPECT_NEAR((big.legs[leg].steps[1].p_W_m - tracking.legs[leg].steps[1].p_W_m).norm(), 0.0, test::kPosTolM);
    EXPECT_FALSE(big.legs[leg].steps[1].capture_point);
  }
}

TEST_F(FootstepPlannerTest, FootholdsOutsideTheReachDiscAreClamped) {
  in_.v_des_B_mps = Vec2(2.0, 0.0);   // Raibert offset 2.0 * 0.125 = 0.25 m > 0.15 m
  in_.v_WB_mps = Vec3(2.0, 0.0, 0.0);
  const FootstepPlan plan = Plan();
  const Foothold& f = plan.legs[1].steps[0];
  EXPECT_TRUE(f.clamped);
  EXPECT_NEAR(f.offset_B_m.norm(), planner_.config().reach_radius_m, test::kPosTolM);
  // Nominal at touchdown: -0.38 + 2.0 * 0.15; plus the clamped 0.15 m along x.
  EXPECT_NEAR(f.p_W_m.x(), 1.0 - 0.38 + 0.30 + 0.15, test::kPosTolM);
  EXPECT_NEAR(f.p_W_m.y(), 2.0 + 0.2, test::kPosTolM);
  // A slow command is not clamped.
  in_.v_des_B_mps = Vec2(0.5, 0.0);
  in_.v_WB_mps = Vec3(0.5, 0.0, 0.0);
  EXPECT_FALSE(Plan().legs[1].steps[0].clamped);
}

TEST(FootstepPlanner, StandPlansNoStepsAndBadConfigThrows) {
  const FootstepPlanner planner(Params(), ModePoseId::kDynamic);
  FootstepPlan plan;
  planner.Plan(GaitSchedule(GaitType::kStand, Params().roles, 0.25, 0.25), FootstepInput{}, &plan);
  for (const LegFootsteps& l : plan.legs) EXPECT_EQ(l.num_steps, 0);
  FootstepConfig bad;
  bad.num_steps = kMaxStepsPerLeg + 1;
  EXPECT_THROW(FootstepPlanner(Params(), ModePoseId::kDynamic, bad), ConfigError);
  bad = FootstepConfig{};
  bad.reach_radius_m = 0.0;
  EXPECT_THROW(FootstepPlanner(Params(), ModePoseId::kDynamic, bad), ConfigError);
}

}  // namespace
}  // namespace alphred

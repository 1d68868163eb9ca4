#include "plan/plan_frame.h"

#include <gtest/gtest.h>

#include <cmath>

#include "plan/zmp_qp.h"
#include "plan_test_problems.h"

namespace alphred::plan {
namespace {

TEST(PlanFrame, FrameAtPutsTheOriginAtZeroAndRotates) {
  const PlanFrameTransform X = FrameAt(Vec2(1.0, 2.0), 0.5 * M_PI);
  EXPECT_NEAR((X.Point(Vec2(1.0, 2.0))).norm(), 0.0, 1e-15);
  // N's x axis points along the heading (O's +y at 90 degrees).
  EXPECT_NEAR((X.Point(Vec2(1.0, 3.0)) - Vec2(1.0, 0.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((X.Vector(Vec2(1.0, 0.0)) - Vec2(0.0, -1.0)).norm(), 0.0, 1e-15);
}

TEST(PlanFrame, TransformedPlanIsTheSameCurveInTheNewFrame) {
  const PlanProblem pb = MakeGaitPlanProblem(testing::TrotSpec(0.4));
  ZmpQpPlanner planner;
  ComPlan plan, moved;
  ASSERT_EQ(planner.Solve(pb, &plan).status, PlanStatus::kSolved);
  const double ts = 0.37;   // inside a segment: it is re-expanded
  const PlanFrameTransform X = FrameAt(Vec2(0.15, -0.05), 0.4);
  TransformPlan(plan, X, ts, &moved);
  EXPECT_NEAR(moved.duration_s, pb.duration_s - ts, 1e-15);
  for (double t = 0.0; t < moved.duration_s; t += 0.013) {
    const PlanSample a = plan.Sample(t + ts), b = moved.Sample(t);
    EXPECT_NEAR((X.Point(a.p_PC_m.head<2>()) - b.p_PC_m.head<2>()).norm(), 0.0, 1e-12) << t;
    EXPECT_NEAR((X.Vector(a.v_PC_mps.head<2>()) - b.v_PC_mps.head<2>()).norm(), 0.0, 1e-12) << t;
    EXPECT_NEAR((X.Vector(a.a_PC_mps2.head<2>()) - b.a_PC_mps2.head<2>()).norm(), 0.0, 1e-10) << t;
    EXPECT_NEAR((X.Point(a.p_P_cop_m.head<2>()) - b.p_P_cop_m.head<2>()).norm(), 0.0, 1e-12) << t;
    EXPECT_NEAR(a.p_PC_m.z(), b.p_PC_m.z(), 1e-12);
  }
  // Steps that landed by ts became p0; the rest keep their shifted times.
  for (int f = 0; f < kNumLimbs; ++f) {
    int landed = 0;
    for (int i = 0; i < plan.feet[f].num_steps; ++i) landed += plan.feet[f].steps[i].touchdown_s <= ts;
    ASSERT_EQ(moved.feet[f].num_steps, plan.feet[f].num_steps - landed);
    const Vec3& p_old = plan.feet[f].Foothold(landed);
    EXPECT_NEAR((X.Point(p_old.head<2>()) - moved.feet[f].p0_P_m.head<2>()).norm(), 0.0, 1e-15);
    for (int i = 0; i < moved.feet[f].num_steps; ++i)
      EXPECT_NEAR(moved.feet[f].steps[i].touchdown_s, plan.feet[f].steps[i + landed].touchdown_s - ts, 1e-15);
  }
}

}  // namespace
}  // namespace alphred::plan

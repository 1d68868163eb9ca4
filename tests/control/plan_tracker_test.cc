// PlanTracker: plans handed over with a frame and a start time, read by the controller. Checked
// against the plan's own Sample() moved into the world by hand, and the step times as built.
#include "control/plan_tracker.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace alphred {
namespace {

// One quartic segment x(t) = 0.1 t + 0.2 t^2, y(t) = -0.05 t over 1 s, and two steps per foot.
plan::ComPlan TestPlan() {
  plan::ComPlan p;
  p.duration_s = 1.0;
  p.num_segments = 1;
  p.segments[0].t0_s = 0.0;
  p.segments[0].duration_s = 1.0;
  p.segments[0].a.setZero();
  p.segments[0].a(0, 1) = 0.1;
  p.segments[0].a(0, 2) = 0.2;
  p.segments[0].a(1, 1) = -0.05;
  p.num_knots = 1;
  p.knots[0] = {0.0, 0.42};
  for (int f = 0; f < kNumLimbs; ++f) {
    plan::FootSchedule& s = p.feet[f];
    s.p0_P_m = Vec3(0.1 * f, 0.0, 0.02);
    s.num_steps = 2;
    const double lo = f % 2 == 0 ? 0.25 : 0.0;
    s.steps[0] = {lo, lo + 0.25, Vec3(0.3 + f, 0.1, 0.06), 1.0};
    s.steps[1] = {lo + 0.5, lo + 0.75, Vec3(0.5 + f, 0.1, 0.16), 1.0};
  }
  return p;
}

Vec2 ToWorld(double yaw, const Vec2& origin, const Vec2& p) {
  return Vec2(std::cos(yaw) * p.x() - std::sin(yaw) * p.y(), std::sin(yaw) * p.x() + std::cos(yaw) * p.y()) + origin;
}

TEST(PlanTracker, InactiveUntilTheFirstPlanStarts) {
  PlanTracker t;
  EXPECT_FALSE(t.active());
  EXPECT_EQ(t.StandFrom_s(0), std::numeric_limits<double>::infinity());
  t.Schedule(TestPlan(), Vec2(1.0, 2.0), 0.3, 5.0, 0);
  t.Advance(4.999);
  EXPECT_FALSE(t.active());
  t.Advance(5.0);
  ASSERT_TRUE(t.active());
  EXPECT_EQ(t.current().index, 0);
  EXPECT_EQ(t.plans_started(), 1);
}

TEST(PlanTracker, SampleIsThePlanMovedIntoTheWorld) {
  const plan::ComPlan p = TestPlan();
  const double yaw = 0.3, t0 = 5.0;
  const Vec2 origin(1.0, 2.0);
  PlanTracker t;
  t.Schedule(p, origin, yaw, t0, 0);
  t.Advance(t0);
  for (double tau : {-0.5, 0.0, 0.37, 1.0, 2.0}) {
    const plan::PlanSample s = p.Sample(tau);
    const PlanReference r = t.Sample(t0 + tau);
    const Vec2 p_W = ToWorld(yaw, origin, s.p_PC_m.head<2>());
    const Vec2 v_W = ToWorld(yaw, Vec2::Zero(), s.v_PC_mps.head<2>());
    EXPECT_NEAR((r.p_W_m.head<2>() - p_W).norm(), 0.0, 1e-12) << tau;
    EXPECT_NEAR((r.v_W_mps.head<2>() - v_W).norm(), 0.0, 1e-12) << tau;
    EXPECT_NEAR(r.p_W_m.z(), 0.42, 1e-12);
  }
  // Inside the segment: x' = 0.1 + 0.4 t, y' = -0.05 in P.
  const PlanReference r = t.Sample(t0 + 0.5);
  const Vec2 v_expected = ToWorld(yaw, Vec2::Zero(), Vec2(0.1 + 0.4 * 0.5, -0.05));
  EXPECT_NEAR((r.v_W_mps.head<2>() - v_expected).norm(), 0.0, 1e-12);
}

TEST(PlanTracker, FootholdsAreTheStepsStillToLand) {
  const double yaw = -0.4, t0 = 2.0;
  const Vec2 origin(-1.0, 0.5);
  PlanTracker t;
  t.Schedule(TestPlan(), origin, yaw, t0, 7);
  t.Advance(t0);
  LegFootsteps steps;
  // Foot 1 (liftoff 0, touchdown 0.25, then 0.5 / 0.75): during its first swing both steps.
  t.Footholds(t0 + 0.1, 1, &steps);
  ASSERT_EQ(steps.num_steps, 2);
  EXPECT_NEAR(steps.steps[0].t_touchdown_s, t0 + 0.25, 1e-12);
  EXPECT_NEAR(steps.steps[0].t_liftoff_s, t0 + 0.5, 1e-12);
  EXPECT_NEAR((steps.steps[0].p_W_m.head<2>() - ToWorld(yaw, origin, Vec2(1.3, 0.1))).norm(), 0.0, 1e-12);
  EXPECT_NEAR(steps.steps[0].p_W_m.z(), 0.06, 1e-12);
  EXPECT_EQ(steps.steps[1].t_liftoff_s, std::numeric_limits<double>::infinity());
  // After its first touchdown only the second remains; after the second none.
  t.Footholds(t0 + 0.3, 1, &steps);
  ASSERT_EQ(steps.num_steps, 1);
  EXPECT_NEAR(steps.steps[0].p_W_m.z(), 0.16, 1e-12);
  t.Footholds(t0 + 0.8, 1, &steps);
  EXPECT_EQ(steps.num_steps, 0);
  // The leg stands from its last touchdown on; the terrain under it follows its swings.
  EXPECT_NEAR(t.StandFrom_s(1), t0 + 0.75, 1e-12);
  EXPECT_NEAR(t.StandFrom_s(0), t0 + 1.0, 1e-12);
  EXPECT_NEAR(t.FootholdZ(t0 - 0.1, 0), 0.02, 1e-12);   // on p0
  EXPECT_NEAR(t.FootholdZ(t0 + 0.3, 0), 0.06, 1e-12);   // swinging to step 0 (liftoff 0.25)
  EXPECT_NEAR(t.FootholdZ(t0 + 0.9, 0), 0.16, 1e-12);
}

TEST(PlanTracker, NextPlanTakesOverAtItsStart) {
  PlanTracker t;
  t.Schedule(TestPlan(), Vec2::Zero(), 0.0, 1.0, 0);
  t.Advance(1.0);
  plan::ComPlan next = TestPlan();
  next.segments[0].a(1, 0) = 0.7;   // y offset: tells the plans apart
  t.Schedule(next, Vec2::Zero(), 0.0, 1.5, 1);
  t.Advance(1.4);
  EXPECT_EQ(t.current().index, 0);
  EXPECT_NEAR(t.Sample(1.4).p_W_m.y(), -0.05 * 0.4, 1e-12);
  t.Advance(1.5);
  EXPECT_EQ(t.current().index, 1);
  EXPECT_NEAR(t.Sample(1.5).p_W_m.y(), 0.7, 1e-12);
  EXPECT_EQ(t.plans_started(), 2);
}

}  // namespace
}  // namespace alphred

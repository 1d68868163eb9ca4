#include "control/swing_trajectory.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "tolerances.h"

namespace alphred {
namespace {

constexpr double kPi = std::numbers::pi;

SwingTrajectory Make(const Vec3& a, const Vec3& b, double T = 0.25, double h = 0.08) {
  SwingTrajectory s;
  s.p_initial_m = a;
  s.p_final_m = b;
  s.duration_s = T;
  s.step_height_m = h;
  return s;
}

void ExpectNear(const Vec3& a, const Vec3& b, double tol, const char* what) {
  EXPECT_LE((a - b).norm(), tol) << what << ": " << a.transpose() << " vs " << b.transpose();
}

TEST(SwingTrajectory, StartsAndEndsAtRestOnTheEndPoints) {
  const SwingTrajectory s = Make(Vec3(0.1, 0.2, 0.02), Vec3(0.3, 0.1, 0.05));
  const SwingSample a = s.Evaluate(0.0), b = s.Evaluate(s.duration_s);
  ExpectNear(a.p_m, s.p_initial_m, test::kExactTol, "start");
  ExpectNear(b.p_m, s.p_final_m, test::kExactTol, "end");
  // Just inside the interval the cycloid is at rest too (v ~ tau^2, p - p0 ~ tau^3 in x-y).
  const SwingSample a2 = s.Evaluate(1e-7), b2 = s.Evaluate(s.duration_s - 1e-7);
  ExpectNear(a2.p_m, s.p_initial_m, 1e-9, "near start");
  ExpectNear(b2.p_m, s.p_final_m, 1e-9, "near end");
  EXPECT_LE(a2.v_mps.norm(), 1e-5);
  EXPECT_LE(b2.v_mps.norm(), 1e-5);
  // Outside the swing the foot rests on the nearer end.
  ExpectNear(s.Evaluate(-1.0).p_m, s.p_initial_m, test::kExactTol, "before");
  ExpectNear(s.Evaluate(9.0).p_m, s.p_final_m, test::kExactTol, "after");
}

TEST(SwingTrajectory, MatchesTheClosedFormAtAQuarterAndTheApex) {
  const Vec3 p0(0.1, 0.2, 0.02), p1(0.3, 0.1, 0.05);
  const SwingTrajectory s = Make(p0, p1);
  // tau = T/4: s = pi/2; x-y fraction (pi/2 - 1) / (2 pi); z = p0z + H / 2, H = 0.03 + 0.08.
  const SwingSample q = s.Evaluate(0.0625);
  const double f = (kPi / 2.0 - 1.0) / (2.0 * kPi);
  EXPECT_NEAR(q.p_m.x(), 0.1 + 0.2 * f, test::kExactTol);
  EXPECT_NEAR(q.p_m.y(), 0.2 - 0.1 * f, test::kExactTol);
  EXPECT_NEAR(q.p_m.z(), 0.02 + 0.11 / 2.0, test::kExactTol);
  // Apex (s = pi): x-y half way, z = h_step above the higher end (stepping up: the final one).
  const SwingSample m = s.Evaluate(0.125);
  EXPECT_NEAR(m.p_m.x(), 0.2, test::kExactTol);
  EXPECT_NEAR(m.p_m.z(), 0.05 + 0.08, test::kExactTol);
  EXPECT_NEAR(m.v_mps.z(), 0.0, test::kExactTol);
}

TEST(SwingTrajectory, ApexRuleOfD44) {
  // Stepping up 0.1 m: H = dz + h; stepping down 0.1 m: H = h (clearance over the start).
  EXPECT_NEAR(Make(Vec3::Zero(), Vec3(0, 0, 0.1)).ApexRise(), 0.18, test::kExactTol);
  EXPECT_NEAR(Make(Vec3::Zero(), Vec3(0, 0, -0.1)).ApexRise(), 0.08, test::kExactTol);
  const SwingTrajectory down = Make(Vec3(0, 0, 0.1), Vec3(0.2, 0, 0.0));
  EXPECT_NEAR(down.Evaluate(0.125).p_m.z(), 0.1 + 0.08, test::kExactTol);
}

TEST(SwingTrajectory, PositionAndVelocityAreContinuousAtTheApex) {
  for (double dz : {0.0, 0.07, -0.09}) {
    const SwingTrajectory s = Make(Vec3(0, 0, 0.02), Vec3(0.25, -0.05, 0.02 + dz));
    const double T2 = 0.5 * s.duration_s, d = test::kApexProbeS;
    const SwingSample lo = s.Evaluate(T2 - d), hi = s.Evaluate(T2 + d);
    ExpectNear(lo.p_m, hi.p_m, test::kContinuityTol * 1e-3, "position at s = pi");
    ExpectNear(lo.v_mps, hi.v_mps, test::kContinuityTol, "velocity at s = pi");
    // The vertical acceleration is -A sdot^2 / 2 on each side (A = H, then H - dz).
    const double sd = 2.0 * kPi / s.duration_s, H = s.ApexRise();
    EXPECT_NEAR(lo.a_mps2.z(), -0.5 * H * sd * sd, 1e-3);
    EXPECT_NEAR(hi.a_mps2.z(), -0.5 * (H - dz) * sd * sd, 1e-3);
  }
}

TEST(SwingTrajectory, DerivativesEqualCentralDifferences) {
  for (double dz : {0.0, 0.06, -0.08}) {
    const SwingTrajectory s = Make(Vec3(0.05, -0.1, 0.02), Vec3(0.32, 0.04, 0.02 + dz));
    const double h = test::kFdStepS;
    for (int k = 1; k < 200; ++k) {
      const double tau = s.duration_s * k / 200.0;
      if (std::abs(tau - 0.5 * s.duration_s) < 2 * h) continue;   // the z acceleration jumps at s = pi
      const SwingSample c = s.Evaluate(tau), p = s.Evaluate(tau + h), m = s.Evaluate(tau - h);
      ExpectNear((p.p_m - m.p_m) / (2 * h), c.v_mps, test::kFdTol, "velocity");
      ExpectNear((p.v_mps - m.v_mps) / (2 * h), c.a_mps2, test::kFdTol, "acceleration");
    }
  }
}

}  // namespace
}  // namespace alphred

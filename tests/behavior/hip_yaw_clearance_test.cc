// behavior/hip_yaw_clearance.h against the leg's own kinematics: the foot's distance from the
// hip-yaw axis taken from the joint angles the IK returns (rho cos q1 from the forward
// kinematics of those angles), and the travel fraction where it reaches the bound found by
// bisection on that joint-space path, not from the closed form under test.
#include <gtest/gtest.h>

#include <cmath>

#include "../testing/default_robot.h"
#include "behavior/hip_yaw_clearance.h"

namespace alphred {
namespace {

// x_L of the foot the IK puts at p_BF: through the joints, then forward kinematics in L.
double RadialThroughJoints(const LegKinematics& kin, int limb, const Vec3& p_BF) {
  Vec3 q;
  kin.InverseKinematics(limb, p_BF, &q);
  return kin.FootPositionLimb(q).x();
}

// The fraction s of the travel d_B where the joint-space radial distance first drops to r_min
// (bisection on a fine scan; 1 if it never does, 0 if it starts there).
double FractionByBisection(const LegKinematics& kin, int limb, const Vec3& p_BF, const Vec3& d_B, double r_min) {
  auto x = [&](double s) { return RadialThroughJoints(kin, limb, p_BF - s * Vec3(d_B.x(), d_B.y(), 0.0)); };
  if (x(0.0) <= r_min) return 0.0;
  double lo = 0.0;
  for (int k = 1; k <= 1000; ++k) {
    const double s = k / 1000.0;
    if (x(s) <= r_min) {
      double hi = s;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (x(mid) > r_min ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi);
    }
    lo = s;
  }
  return 1.0;
}

TEST(HipYawClearance, RadialIsTheFootsDistanceFromTheYawAxisThroughTheJoints) {
  const RobotModel& robot = testing::DefaultRobot();
  const LegKinematics& kin = robot.kinematics();
  const ModePose& biped = robot.mode_pose(ModePoseId::kBiped);
  for (int i = 0; i < kNumLimbs; ++i) {
    Vec3 p = biped.foot_pos_B_m[i];
    p.z() = -0.38;
    EXPECT_NEAR(RadialFromHipYawAxisM(kin, i, p), RadialThroughJoints(kin, i, p), 1e-9) << "limb " << i;
  }
}

TEST(HipYawClearance, TheBipedsExitStepStopsWhereTheHindBarIsSixCentimetresFromItsHip) {
  // The exit's first step: the faced (front_left) foot steps out, the CoM travels towards the
  // hind_right bar; 90 % of the way to the three feet's centroid is ~0.12 m along the diagonal
  // (docs/modes.md "Biped"), which put that bar 1.1 cm from its hip-yaw axis on 447fe24.
  const RobotModel& robot = testing::DefaultRobot();
  const LegKinematics& kin = robot.kinematics();
  const ModePose& biped = robot.mode_pose(ModePoseId::kBiped);
  const int faced = robot.roles.biped_stance[0], hind = robot.roles.biped_stance[1];
  Vec3 p_hind = biped.foot_pos_B_m[hind];
  p_hind.z() = -0.38;
  const Vec3 u = biped.foot_pos_B_m[faced].normalized();
  const Vec3 d_B = -0.12 * Vec3(u.x(), u.y(), 0.0);
  const double r_min = 0.06;
  const double s = MaxShiftFraction(kin, hind, p_hind, d_B, r_min);
  EXPECT_GT(s, 0.0);
  EXPECT_LT(s, 1.0);
  EXPECT_NEAR(s, FractionByBisection(kin, hind, p_hind, d_B, r_min), 1e-6);
  EXPECT_NEAR(RadialThroughJoints(kin, hind, p_hind - s * d_B), r_min, 1e-6);
  // The whole way would have put the hip within 6 cm (the defect this bounds).
  EXPECT_LT(RadialThroughJoints(kin, hind, p_hind - d_B), r_min);
}

TEST(HipYawClearance, RandomFeetAndTravelsAgreeWithTheJointSpacePath) {
  const RobotModel& robot = testing::DefaultRobot();
  const LegKinematics& kin = robot.kinematics();
  unsigned seed = 7;
  auto uniform = [&](double a, double b) {
    seed = seed * 1103515245u + 12345u;
    return a + (b - a) * ((seed >> 8) & 0xFFFF) / 65535.0;
  };
  int interior = 0;
  for (int n = 0; n < 200; ++n) {
    const int limb = n % kNumLimbs;
    const Vec3 h = kin.p_BH(limb);
    const Vec3 out = kin.R_BL(limb) * Vec3(uniform(0.07, 0.3), uniform(-0.03, 0.03), 0.0);
    const Vec3 p_BF(h.x() + out.x(), h.y() + out.y(), -uniform(0.3, 0.45));
    const Vec3 d_B(uniform(-0.3, 0.3), uniform(-0.3, 0.3), uniform(-0.05, 0.05));
    const double r_min = uniform(0.03, 0.065);
    const double s = MaxShiftFraction(kin, limb, p_BF, d_B, r_min);
    ASSERT_GE(s, 0.0);
    ASSERT_LE(s, 1.0);
    EXPECT_NEAR(s, FractionByBisection(kin, limb, p_BF, d_B, r_min), 2e-6) << "case " << n;
    EXPECT_GE(RadialThroughJoints(kin, limb, p_BF - s * Vec3(d_B.x(), d_B.y(), 0.0)), r_min - 1e-6) << "case " << n;
    if (s > 0.0 && s < 1.0) ++interior;
  }
  EXPECT_GT(interior, 20);   // the bound binds in a good share of the cases
}

TEST(HipYawClearance, TravelOutwardIsNeverCutAndInwardFromInsideIsStopped) {
  const RobotModel& robot = testing::DefaultRobot();
  const LegKinematics& kin = robot.kinematics();
  const int limb = 0;
  const Vec3 axis = kin.R_BL(limb) * Vec3::UnitX();   // the leg's zero-yaw direction in B
  const Vec3 h = kin.p_BH(limb);
  const Vec3 near(h.x() + 0.02 * axis.x(), h.y() + 0.02 * axis.y(), -0.38);
  // The body moving away from the foot's side (the foot moves outward in B): all of it.
  EXPECT_EQ(MaxShiftFraction(kin, limb, near, -0.2 * axis, 0.06), 1.0);
  // Moving towards it with the foot already inside the bound: none of it.
  EXPECT_EQ(MaxShiftFraction(kin, limb, near, 0.2 * axis, 0.06), 0.0);
  // Across the leg's plane: x_L does not change.
  const Vec3 across = Vec3::UnitZ().cross(axis);
  EXPECT_EQ(MaxShiftFraction(kin, limb, near, 0.2 * across, 0.01), 1.0);
}

}  // namespace
}  // namespace alphred

// The ground-plane fit against closed forms: feet on a known plane give it back exactly; a
// step under one foot of a level rectangle leaves the least-squares plane a quarter of the
// step from every foot (the residual of four points on a rectangle is the twist
// z1 - z2 + z3 - z4 over four, alternating in sign).
#include "control/ground_plane.h"

#include <gtest/gtest.h>

namespace alphred {
namespace {

// ALPHRED-2's dynamic stance: feet at (+-0.38, +-0.2) m about (1.0, 0.5).
LimbArray3 Rectangle(double z1, double z2, double z3, double z4) {
  return {Vec3(1.38, 0.7, z1), Vec3(0.62, 0.7, z2), Vec3(0.62, 0.3, z3), Vec3(1.38, 0.3, z4)};
}

TEST(GroundPlane, FeetOnAPlaneGiveItBack) {
  const Vec2 s(-0.25, 0.1);   // 14 deg down ahead, rising to the left
  LimbArray3 feet = Rectangle(0, 0, 0, 0);
  for (Vec3& p : feet) p.z() = 0.3 + s.dot(p.head<2>() - Vec2(1.0, 0.5));
  const GroundPlaneFit g = FitGroundPlane(feet);
  ASSERT_TRUE(g.has_slope);
  EXPECT_NEAR(g.slope.x(), s.x(), 1e-12);
  EXPECT_NEAR(g.slope.y(), s.y(), 1e-12);
  EXPECT_NEAR(g.HeightAt(Vec2(1.0, 0.5)), 0.3, 1e-12);
  EXPECT_NEAR(g.HeightAt(Vec2(2.0, 0.0)), 0.3 + s.dot(Vec2(1.0, -0.5)), 1e-12);
  EXPECT_LT(g.max_residual_m, 1e-12);
}

TEST(GroundPlane, AStepUnderOneFootIsAQuarterOffThePlane) {
  const double step = -0.14;   // the front-left foot down a cinder block, the others on top
  const GroundPlaneFit g = FitGroundPlane(Rectangle(step, 0, 0, 0));
  ASSERT_TRUE(g.has_slope);
  EXPECT_NEAR(g.max_residual_m, std::abs(step) / 4, 1e-12);
  // The fitted tilt is half the step over each side's length: what the feet cannot tell
  // from a tilted plane.
  EXPECT_NEAR(g.slope.x(), step / 2 / 0.76, 1e-12);
  EXPECT_NEAR(g.slope.y(), step / 2 / 0.4, 1e-12);
}

TEST(GroundPlane, FeetOnALineKeepOnlyTheHeight) {
  const LimbArray3 feet = {Vec3(0, 0, 0.1), Vec3(0.1, 0, 0.2), Vec3(0.2, 0, 0.3), Vec3(0.3, 0, 0.4)};
  const GroundPlaneFit g = FitGroundPlane(feet);
  EXPECT_FALSE(g.has_slope);
  EXPECT_EQ(g.slope, Vec2::Zero());
  EXPECT_NEAR(g.z_mean_m, 0.25, 1e-12);
}

}  // namespace
}  // namespace alphred

// FootReposition's statics against closed forms: the vertical load shares balance the weight
// (barycentric coordinates on three feet, by areas), and the shift target sits where the
// margin first reaches the one asked for. The primitive in closed loop is checked in
// quasi_static_transition_test.cc against MuJoCo's own CoM and contacts.
#include "behavior/foot_reposition.h"

#include <cmath>

#include <gtest/gtest.h>

namespace alphred {
namespace {

double Area(const Vec2& a, const Vec2& b, const Vec2& c) {
  return 0.5 * std::abs((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()));
}

TEST(FootRepositionLoads, ThreeFeetCarryTheirBarycentricShares) {
  const std::array<Vec2, kNumLimbs> feet{Vec2(0.3, 0.3), Vec2(-0.3, 0.3), Vec2(-0.3, -0.3), Vec2(0.3, -0.3)};
  const Vec2 com(-0.05, -0.08);
  const double W = 172.0;
  const auto f = FootReposition::LoadShares(feet, {false, true, true, true}, com, W);
  // Barycentric coordinate of vertex i: the area of the triangle opposite it over the whole.
  const double whole = Area(feet[1], feet[2], feet[3]);
  EXPECT_NEAR(f[1], W * Area(com, feet[2], feet[3]) / whole, 1e-9);
  EXPECT_NEAR(f[2], W * Area(feet[1], com, feet[3]) / whole, 1e-9);
  EXPECT_NEAR(f[3], W * Area(feet[1], feet[2], com) / whole, 1e-9);
  EXPECT_EQ(f[0], 0.0);
}

TEST(FootRepositionLoads, FourFeetBalanceForceAndMomentAndAreEqualAtTheCentre) {
  const std::array<Vec2, kNumLimbs> feet{Vec2(0.38, 0.2), Vec2(-0.38, 0.2), Vec2(-0.38, -0.2), Vec2(0.38, -0.2)};
  const double W = 172.0;
  const auto centre = FootReposition::LoadShares(feet, {true, true, true, true}, Vec2::Zero(), W);
  for (double fi : centre) EXPECT_NEAR(fi, W / 4, 1e-9);
  const Vec2 com(0.07, -0.03);
  const auto f = FootReposition::LoadShares(feet, {true, true, true, true}, com, W);
  double sum = 0.0;
  Vec2 moment = Vec2::Zero();
  for (int i = 0; i < kNumLimbs; ++i) {
    EXPECT_GE(f[i], 0.0);
    sum += f[i];
    moment += f[i] * (feet[i] - com);
  }
  EXPECT_NEAR(sum, W, 1e-9);
  EXPECT_NEAR(moment.norm(), 0.0, 1e-9);
}

TEST(FootRepositionLoads, OutsideTheSupportNoFootPulls) {
  const std::array<Vec2, kNumLimbs> feet{Vec2(0.3, 0.3), Vec2(-0.3, 0.3), Vec2(-0.3, -0.3), Vec2(0.3, -0.3)};
  const auto f = FootReposition::LoadShares(feet, {false, true, true, true}, Vec2(0.2, 0.2), 100.0);
  double sum = 0.0;
  for (double fi : f) {
    EXPECT_GE(fi, 0.0);
    sum += fi;
  }
  EXPECT_NEAR(sum, 100.0, 1e-9);
}

TEST(FootRepositionShift, ReachesTheMarginOnTheWayToTheIncentre) {
  // Omni's square with the front-left foot lifted: the centre lies on the triangle's edge.
  const std::array<Vec2, 3> tri{Vec2(-0.311, 0.311), Vec2(-0.311, -0.311), Vec2(0.311, -0.311)};
  Vec2 target;
  ASSERT_TRUE(FootReposition::ShiftTarget(tri, Vec2::Zero(), 0.05, &target));
  SupportPoints pts;
  for (const Vec2& p : tri) pts.Add(p);
  EXPECT_NEAR(SupportMargin(pts, target), 0.05, 1e-9);
  // Closed form: the CoM moves along the diagonal away from the lifted foot by margin.
  EXPECT_NEAR(target.x(), -0.05 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(target.y(), -0.05 / std::sqrt(2.0), 1e-9);
}

TEST(FootRepositionShift, StaysWhenAlreadyInsideAndFailsBeyondTheInradius) {
  const std::array<Vec2, 3> tri{Vec2(0.0, 0.0), Vec2(1.0, 0.0), Vec2(0.0, 1.0)};
  Vec2 target;
  ASSERT_TRUE(FootReposition::ShiftTarget(tri, Vec2(0.25, 0.25), 0.1, &target));
  EXPECT_EQ(target, Vec2(0.25, 0.25));
  const double inradius = (1.0 + 1.0 - std::sqrt(2.0)) / 2.0;   // a right triangle's (a + b - c) / 2
  EXPECT_FALSE(FootReposition::ShiftTarget(tri, Vec2(0.9, 0.9), inradius + 0.01, &target));
  EXPECT_NEAR(target.x(), inradius, 1e-12);   // the incentre
  EXPECT_NEAR(target.y(), inradius, 1e-12);
}

}  // namespace
}  // namespace alphred

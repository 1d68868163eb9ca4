// SupportMargin against closed forms: the inscribed distances of a square and a triangle,
// the outside distance to a corner and to an edge, degenerate supports (a point, a segment,
// collinear feet), and the hull ignoring interior points and the order of the points.
#include "behavior/support_polygon.h"

#include <cmath>

#include <gtest/gtest.h>

namespace alphred {
namespace {

// Each margin is a few products and a square root of numbers of order 0.1 m: rounding 1e-16.
constexpr double kTolM = 1e-12;

SupportPoints Square(double half_m) {   // corners of [-h, h]^2, in a scrambled order
  SupportPoints s;
  s.Add({half_m, -half_m});
  s.Add({-half_m, half_m});
  s.Add({half_m, half_m});
  s.Add({-half_m, -half_m});
  return s;
}

TEST(SupportMargin, InsideASquareIsTheDistanceToTheNearestEdge) {
  const SupportPoints s = Square(0.2);
  EXPECT_NEAR(SupportMargin(s, {0.0, 0.0}), 0.2, kTolM);
  EXPECT_NEAR(SupportMargin(s, {0.15, -0.05}), 0.05, kTolM);
}

TEST(SupportMargin, OutsideIsMinusTheDistanceToTheHull) {
  const SupportPoints s = Square(0.2);
  EXPECT_NEAR(SupportMargin(s, {0.3, 0.0}), -0.1, kTolM);                   // beyond an edge
  EXPECT_NEAR(SupportMargin(s, {0.5, 0.6}), -std::hypot(0.3, 0.4), kTolM);  // beyond a corner
}

TEST(SupportMargin, EquilateralTriangleCentroidIsTheInradius) {
  const double side = 0.4;
  SupportPoints s;
  for (int k = 0; k < 3; ++k) {
    const double a = 2.0 * M_PI * k / 3.0;
    const double circumradius = side / std::sqrt(3.0);
    s.Add({circumradius * std::cos(a), circumradius * std::sin(a)});
  }
  EXPECT_NEAR(SupportMargin(s, {0.0, 0.0}), side / (2.0 * std::sqrt(3.0)), kTolM);
}

TEST(SupportMargin, InteriorPointsDoNotChangeTheHull) {
  SupportPoints s = Square(0.2);
  s.Add({0.05, 0.05});
  s.Add({0.2, 0.0});   // on an edge
  EXPECT_NEAR(SupportMargin(s, {0.1, 0.0}), 0.1, kTolM);
}

TEST(SupportMargin, DegenerateSupportsHaveNoInside) {
  SupportPoints point;
  point.Add({0.1, 0.0});
  EXPECT_NEAR(SupportMargin(point, {0.1, 0.3}), -0.3, kTolM);
  SupportPoints segment;
  segment.Add({-0.2, 0.0});
  segment.Add({0.2, 0.0});
  EXPECT_NEAR(SupportMargin(segment, {0.0, 0.05}), -0.05, kTolM);
  EXPECT_NEAR(SupportMargin(segment, {0.0, 0.0}), 0.0, kTolM);
  segment.Add({0.0, 0.0});   // collinear: still a segment
  EXPECT_NEAR(SupportMargin(segment, {0.5, 0.0}), -0.3, kTolM);
  EXPECT_TRUE(std::isinf(SupportMargin(SupportPoints{}, {0.0, 0.0})));
}

TEST(SupportMargin, BarFeetMakeARectangle) {   // two 24.5 cm bars across the line between the feet
  SupportPoints s;
  for (double y : {-0.25, 0.25})
    for (double x : {-0.1225, 0.1225}) s.Add({x, y});
  EXPECT_NEAR(SupportMargin(s, {0.0, 0.0}), 0.1225, kTolM);
  EXPECT_NEAR(SupportMargin(s, {0.0, 0.2}), 0.05, kTolM);
}

}  // namespace
}  // namespace alphred

#include "core/ramp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace alphred {
namespace {

// Tolerances (STYLE 14: one place).
constexpr double kClosedFormTol = 1e-15;   // against sin^2(pi s / 2), values in [0, 1]
constexpr double kFdStep = 1e-5;           // central difference step in s
constexpr double kFdTol = 1e-8;            // h^2 |f'''| / 6 = 1.7e-10 plus rounding eps / h = 2e-11

// (1 - cos(pi s)) / 2 = sin^2(pi s / 2): the ramp from the half-angle identity, not its own formula.
double HalfAngle(double s) {
  const double h = std::sin(0.5 * std::numbers::pi * s);
  return h * h;
}

TEST(CosineRamp, MatchesTheHalfAngleFormInsideAndIsFlatOutside) {
  for (int i = 0; i <= 100; ++i) {
    const double s = i / 100.0;
    EXPECT_NEAR(CosineRamp(s), HalfAngle(s), kClosedFormTol) << "s = " << s;
  }
  EXPECT_EQ(CosineRamp(0.0), 0.0);
  EXPECT_EQ(CosineRamp(1.0), 1.0);
  EXPECT_NEAR(CosineRamp(0.5), 0.5, kClosedFormTol);   // cos(pi / 2) rounds to 6e-17, not 0
  for (double s : {-1e9, -2.0, -1e-12}) EXPECT_EQ(CosineRamp(s), 0.0) << "s = " << s;
  for (double s : {1.0 + 1e-12, 3.0, 1e9}) EXPECT_EQ(CosineRamp(s), 1.0) << "s = " << s;
}

TEST(CosineRampRate, IsTheRampsSlopeByCentralDifferences) {
  for (int i = 1; i < 100; ++i) {
    const double s = i / 100.0;
    const double fd = (CosineRamp(s + kFdStep) - CosineRamp(s - kFdStep)) / (2.0 * kFdStep);
    EXPECT_NEAR(CosineRampRate(s), fd, kFdTol) << "s = " << s;
  }
  // Zero slope at both ends and flat outside; the steepest point mid-way, pi / 2.
  for (double s : {-1.0, 0.0, 1.0, 2.0}) EXPECT_EQ(CosineRampRate(s), 0.0) << "s = " << s;
  EXPECT_NEAR(CosineRampRate(0.5), 0.5 * std::numbers::pi, kClosedFormTol);
}

}  // namespace
}  // namespace alphred

// The pronk's vertical reference (control/hop_reference.h) against its closed forms: a
// ballistic flight, a stance that turns -v0 into +v0, continuity at both switches, finite
// differences for vz = dz/dt and az = dvz/dt, and the impulse balance m g (T_s + T_f).
#include "control/hop_reference.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "tolerances.h"

namespace alphred {
namespace {

constexpr double kG = 9.81;
constexpr double kStanceS = 0.25, kFlightS = 0.15;

HopVertical At(double t_s) {   // t from a touchdown, over one cycle
  LegPhase p;
  p.in_stance = t_s < kStanceS;
  p.elapsed_s = p.in_stance ? t_s : t_s - kStanceS;
  return HopVerticalAt(p, kStanceS, kFlightS, kG);
}

TEST(HopReference, TakeoffSpeedFlightAndApexAreBallistic) {
  const double v0 = HopTakeoffSpeed(kFlightS, kG);
  EXPECT_NEAR(v0, kG * kFlightS / 2, test::kExactTol);
  // Lands at the height it left, at the speed it left with, apex g T_f^2 / 8 half-way.
  const HopVertical lo = At(kStanceS), mid = At(kStanceS + kFlightS / 2), td = At(kStanceS + kFlightS);
  EXPECT_NEAR(lo.dz_m, 0.0, test::kExactTol);
  EXPECT_NEAR(lo.vz_mps, v0, test::kExactTol);
  EXPECT_NEAR(mid.dz_m, kG * kFlightS * kFlightS / 8, test::kExactTol);
  EXPECT_NEAR(mid.vz_mps, 0.0, test::kExactTol);
  EXPECT_NEAR(td.dz_m, 0.0, test::kExactTol);
  EXPECT_NEAR(td.vz_mps, -v0, test::kExactTol);
  EXPECT_EQ(mid.az_mps2, -kG);
}

TEST(HopReference, StanceTurnsTheLandingIntoTheTakeoffContinuously) {
  const double v0 = HopTakeoffSpeed(kFlightS, kG);
  const HopVertical td = At(0.0), mid = At(kStanceS / 2), lo = At(kStanceS - 1e-12);
  EXPECT_NEAR(td.vz_mps, -v0, test::kExactTol);   // the flight's landing speed
  EXPECT_NEAR(td.dz_m, 0.0, test::kExactTol);
  EXPECT_NEAR(mid.vz_mps, 0.0, test::kExactTol);
  EXPECT_NEAR(mid.dz_m, -v0 * kStanceS / std::numbers::pi, test::kExactTol);   // the dip
  EXPECT_NEAR(lo.vz_mps, v0, 1e-9);
  EXPECT_NEAR(lo.dz_m, 0.0, 1e-9);
  EXPECT_NEAR(td.az_mps2, 0.0, test::kExactTol);   // no force step at touchdown
}

TEST(HopReference, VelocityAndAccelerationAreTheDerivatives) {
  const double h = test::kFdStepS;
  for (double t = 0.01; t < kStanceS + kFlightS - 0.01; t += 0.013) {
    if (std::abs(t - kStanceS) < 2 * h) continue;
    const HopVertical a = At(t - h), b = At(t + h), c = At(t);
    EXPECT_NEAR((b.dz_m - a.dz_m) / (2 * h), c.vz_mps, test::kFdTol) << "t " << t;
    EXPECT_NEAR((b.vz_mps - a.vz_mps) / (2 * h), c.az_mps2, 1e-4) << "t " << t;
  }
}

TEST(HopReference, StancePushCarriesTheWeightOfTheWholeHop) {
  // Integral of (g + az) over the stance (midpoint rule) = g (T_s + T_f): zero net vertical
  // momentum change over a cycle.
  const int n = 20000;
  double impulse = 0.0;
  for (int j = 0; j < n; ++j) {
    const double t = (j + 0.5) * kStanceS / n;
    impulse += (kG + At(t).az_mps2) * kStanceS / n;
  }
  EXPECT_NEAR(impulse, kG * (kStanceS + kFlightS), 1e-6);
}

}  // namespace
}  // namespace alphred

// Auto-clamp (D 5.2.1) against a closed-form pad-and-face model: each pad commanded inside_m
// into a face that stays flush up to the yield force F_y and then gives way with stiffness k
// (sim/package.h's face), pressed with F = cap / L (a pad stopped on the face presses with the
// cap). Pad error e = inside_m - x(F), x(F) = max(0, (F - F_y) / k). The flex is first seen
// when the pair's error has fallen decrease_m: 2 (F - F_y) / k = decrease_m, so
// cap_flex = L (F_y + k decrease_m / 2), reached at the ramp's rate.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <limits>

#include "task/auto_clamp.h"

namespace alphred::task {
namespace {

constexpr double kDt = 0.001, kInside = 0.01, kLever = 0.6, kYield = 15.0, kStiff = 2000.0;

double Deflection(double cap_nm) { return std::max(0.0, (cap_nm / kLever - kYield) / kStiff); }

TEST(AutoClamp, ClampsWhereTheFacesStartToFlex) {
  AutoClamp clamp;
  clamp.Start(0.0);
  EXPECT_EQ(clamp.cap_nm(), 3.0);   // D 5.2.1's first cap
  double t = 0.0;
  while (clamp.state() != AutoClampState::kClamped && clamp.state() != AutoClampState::kFailed && t < 30.0) {
    t += kDt;
    const double e = kInside - Deflection(clamp.cap_nm());
    clamp.Update(t, kDt, {e, e});
  }
  ASSERT_EQ(clamp.state(), AutoClampState::kClamped) << clamp.failure();
  const AutoClampConfig c;
  const double expected = kLever * (kYield + kStiff * c.decrease_m / 2.0);
  EXPECT_NEAR(clamp.clamp_cap_nm(), expected, c.rate_nmps * kDt * 2.0);
  EXPECT_NEAR(clamp.t_contact_s(), kDt, 1e-9);
  // The ramp from 3 N m at its rate after contact_s of contact.
  EXPECT_NEAR(clamp.t_clamped_s(), c.contact_s + (clamp.clamp_cap_nm() - 3.0) / c.rate_nmps, 0.01);
}

TEST(AutoClamp, ABoxSlidingBetweenThePadsIsNotAFlex) {
  AutoClamp clamp;
  clamp.Start(0.0);
  double t = 0.0, slide = 0.0;
  while (clamp.state() != AutoClampState::kClamped && clamp.state() != AutoClampState::kFailed && t < 30.0) {
    t += kDt;
    slide = std::min(0.005, slide + 0.0005 * kDt);   // 5 mm toward pad 1, faces rigid
    clamp.Update(t, kDt, {kInside + slide, kInside - slide});
  }
  EXPECT_EQ(clamp.state(), AutoClampState::kFailed);
  EXPECT_NEAR(clamp.cap_nm(), AutoClampConfig{}.cap_max_nm, 1e-9);
  EXPECT_STREQ(clamp.failure(), "auto-clamp: the torque cap reached its maximum without the box flexing");
}

TEST(AutoClamp, PadsThatCloseOnNothingFail) {
  AutoClamp clamp;
  clamp.Start(1.0);
  double t = 1.0;
  while (clamp.state() == AutoClampState::kClosing && t < 10.0) {
    t += kDt;
    clamp.Update(t, kDt, {0.0005, 0.0005});   // both reach their targets: nothing between them
  }
  EXPECT_EQ(clamp.state(), AutoClampState::kFailed);
  EXPECT_NEAR(t, 1.0 + AutoClampConfig{}.close_timeout_s, 2 * kDt);
  EXPECT_EQ(clamp.cap_nm(), 3.0);
}

TEST(AutoClamp, ANonFiniteErrorFailsTheClamp) {
  AutoClamp clamp;
  clamp.Start(0.0);
  clamp.Update(0.001, kDt, {0.01, std::numeric_limits<double>::quiet_NaN()});
  EXPECT_EQ(clamp.state(), AutoClampState::kFailed);
}

}  // namespace
}  // namespace alphred::task

// Every tolerance of the gait tests, in one place (STYLE 14), with the reason for its size.
#pragma once

namespace alphred::test {

// Schedule times are sums and products of a few doubles of order 1 s: rounding ~1e-16 s;
// 1e-12 s still catches any wrong offset or sub-phase (those are >= 1 ms off).
inline constexpr double kTimeTol = 1e-12;
// Footholds against the hand-written closed forms: a few trig evaluations of order 1 m.
inline constexpr double kPosTolM = 1e-12;
// The arc r(tau) against Simpson's rule with 2000 intervals: error ~ h^4 |f''''| ~ 1e-15.
inline constexpr double kQuadratureTolM = 1e-10;

}  // namespace alphred::test

// Every tolerance of the control tests, in one place (STYLE 14), with the reason for its size.
#pragma once

namespace alphred::test {

// Closed forms against the implementation: a handful of trig evaluations of order 1.
inline constexpr double kExactTol = 1e-12;
// Central differences with step h on the swing cycloid (T = 0.25 s, |dp| ~ 0.3 m): truncation
// h^2 |p'''| / 6 with |v'''| ~ |dp| (2 pi / T)^4 ~ 1e5 gives ~2e-8 at h = 1e-6; rounding
// eps |v| / h ~ 1e-9. 1e-6 is a comfortable, still failing, bound (m/s and m/s^2).
inline constexpr double kFdStepS = 1e-6;
inline constexpr double kFdTol = 1e-6;
// One-sided limits at the apex s = pi, probed delta = 1e-9 s away: |p jump| <= |v| delta,
// |v jump| <= |a| delta ~ 1e3 * 1e-9.
inline constexpr double kApexProbeS = 1e-9;
inline constexpr double kContinuityTol = 1e-5;
// D (4.5) against a reference built from finite-difference Jacobians (step 1e-6 rad: error
// ~1e-10 m/rad) and RNEA columns: torques of order 10 N m agree to ~1e-8.
inline constexpr double kJacobianFdStepRad = 1e-6;
// Jdot qd as a second difference of p_BF along qd, step 1e-4 s: rounding eps |p| / h^2 ~ 4e-9,
// truncation h^2 |p''''| / 12 ~ 1e-9 m/s^2; through H J^{-1} (~1 kg m) that is < 1e-7 N m.
inline constexpr double kJdotFdStepS = 1e-4;
inline constexpr double kTorqueTolNm = 1e-6;
// Body-frame conversion against finite differences of x_B(t) (step 1e-5 s, smooth motion).
inline constexpr double kFrameFdStepS = 1e-5;
inline constexpr double kFrameFdTol = 1e-6;
// Second differences at that step: rounding eps |x| / h^2 ~ 1e-6 times the 0.5 m lever, plus
// truncation h^2 |x''''| / 12; accelerations are ~10 m/s^2, so 1e-3 still catches a missing term.
inline constexpr double kFrameFd2Tol = 1e-3;

}  // namespace alphred::test

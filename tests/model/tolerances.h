// Every tolerance of the model tests, in one place (STYLE 14), with the reason for its size.
#pragma once

namespace alphred::test {

// Closed form against MuJoCo's own kinematics and dynamics: both evaluate the same
// double-precision expressions, so differences are rounding (~1e-15) times lever arms and
// the 12-decimal model file; 1e-9 leaves room and still catches any wrong term.
inline constexpr double kFkTolM = 1e-9;
inline constexpr double kIkTolRad = 1e-9;
inline constexpr double kDynamicsTol = 1e-9;       // kg m^2 and N m
inline constexpr double kTransmissionTol = 1e-12;  // actuator_moment entries are 0 or 1

// Central finite differences with step h: truncation ~h^2 |f'''|, rounding ~eps |f| / h;
// h = 1e-5 puts both near 1e-10, so 1e-6 is a comfortable, still failing, bound.
inline constexpr double kFdStep = 1e-5;
inline constexpr double kFdTol = 1e-6;

// Whole-robot numbers against D: the yaml writes masses with 12 decimals.
inline constexpr double kMassTolKg = 1e-9;
// D (4.63) is quoted to two decimals (0.85, 1.30, 1.13 kg m^2).
inline constexpr double kNominalInertiaTol = 0.005;

// Random configurations per limb in the sampling tests.
inline constexpr int kNumSamples = 1000;

}  // namespace alphred::test

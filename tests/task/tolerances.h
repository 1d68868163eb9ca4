// Every tolerance of the task tests, in one place (STYLE 14), with the reason for its size.
#pragma once

namespace alphred::task::test {

// Central finite differences with step h on metre-scale kinematics: truncation ~h^2, rounding
// ~eps / h, both near 1e-10 at h = 1e-5; 1e-7 relative still catches any wrong factor.
inline constexpr double kFdStep = 1e-5;
inline constexpr double kFdRelTol = 1e-7;

// Closed forms evaluated two ways in double precision (kg, m, kg m^2, N, N m).
inline constexpr double kExactTol = 1e-9;

// MuJoCo's composite inertia against ours: the same sums in another order, and the model
// file's 12 decimals.
inline constexpr double kMujocoInertiaTol = 1e-9;

// The brief's bounds: mass within 2 % with noise on MuJoCo's torques; scanned size within 1 cm.
inline constexpr double kMassRelTol = 0.02;
inline constexpr double kScanTolM = 0.01;

}  // namespace alphred::task::test

// The one place the MPC tests take their tolerances from (STYLE 14).
#pragma once

namespace alphred::mpc::testing {

inline constexpr double kModelTol = 1e-12;          // A_c, B_c against the hand-built closed form
inline constexpr double kExpmTol = 1e-12;           // closed-form discretization vs Pade expm
inline constexpr double kEulerRateTol = 1e-6;       // D (4.24) vs finite differences (step 1e-7)
inline constexpr double kForceVsIpoptTol = 1e-4;    // N, first-stage forces vs IPOPT (issue 3)
inline constexpr double kPyramidTol = 1e-6;         // N, friction pyramid and f_z bounds
// N, sum of standing forces vs m g with alpha = 1e-8 (near the closed form's limit).
inline constexpr double kStandingForceSumTol = 0.01;
// N, the same with D's alpha = 1e-6, whose last-stage forces drop to f_min (see the test).
inline constexpr double kAlphaForceSagTol = 1.5;
inline constexpr double kMomentBalanceTol = 0.05;   // N m, standing: sum d x f about the CoM
inline constexpr double kTorqueFdTol = 1e-5;        // N m, stance torques by virtual work (FD)
inline constexpr double kSwingForceTol = 1e-9;      // N, swing prediction vs RNEA
inline constexpr double kSwingCancelTol = 1e-5;     // N (and its B_c image), swing-cancelling forces vs pinv (eps damping)
inline constexpr double kClosedLoopVelTol = 0.05;   // m/s, mean velocity vs command
inline constexpr double kClosedLoopHeightTol = 0.02;// m, height vs command

}  // namespace alphred::mpc::testing

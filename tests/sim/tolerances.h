// Tolerances of the simulator tests, in one place.
#pragma once

namespace alphred::sim::tol {

inline constexpr double kExact = 1e-9;          // closed-form geometry against MuJoCo's functions
inline constexpr double kTorqueNm = 1e-9;       // torque arithmetic
inline constexpr double kStaticForceFrac = 0.01;  // sum of contact forces vs m g at rest
inline constexpr double kImpulseMps = 0.03;     // velocity jump vs delta_v over one 1 ms tick
inline constexpr double kNoiseStdFrac = 0.1;    // sample std of 20000 samples vs configured

}  // namespace alphred::sim::tol

// The one place the QP tests take their tolerances from (STYLE 14).
#pragma once

namespace alphred::qp::testing {

inline constexpr double kObjectiveRelTol = 1e-6;     // any backend vs IPOPT (issue 3)
inline constexpr double kConstraintTol = 1e-8;       // bound and D-row violation, N
inline constexpr double kDynamicsTol = 1e-8;         // |x_{k+1} - A x_k - B u_k - b|
inline constexpr double kStationarityRelTol = 1e-6;  // |dL/dz| relative to the gradient scale
inline constexpr double kComplementarityTol = 1e-6;  // |lam * slack|
inline constexpr double kInputAbsTol = 1e-4;         // N, first-step forces vs IPOPT (issue 3)
inline constexpr double kCondenseRelTol = 1e-9;      // condensed vs stagewise, same backend math

}  // namespace alphred::qp::testing

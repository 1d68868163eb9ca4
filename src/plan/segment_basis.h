// The quartic segment basis of D (3.5)-(3.6) and the ZMP collocation of D (3.14)-(3.16).
//
// On segment k of length Delta, in local time tau in [0, Delta], each CoM axis d (x, y) is
//   r_d(tau) = sum_{j=0}^{4} a_{d,j} tau^j                       D (3.5)-(3.6)
// (local time keeps the coefficients well scaled; D writes t). With the CoP u_d constant on
// the segment (lambda and the footholds are), the ZMP dynamics D (3.14)
//   r''(tau) = omega^2(tau) (r(tau) - u),   omega^2 = (g + z'') / (z - z_cop),
// enforced at tau_c in {0, Delta/2, Delta} (D (3.16)) read, for a_2..a_4,
//   M [a_2 a_3 a_4]' = omega_c^2 (a_0 + a_1 tau_c - u),
//   M_c = [2 - w_c tau_c^2,  6 tau_c - w_c tau_c^3,  12 tau_c^2 - w_c tau_c^4],  w_c = omega_c^2,
// so a_2..a_4 and the end state (r(Delta), r'(Delta)) are linear in (a_0, a_1, u). Without
// contact (flight) omega^2 = 0 and r'' = 0. Everything here is allocation-free.
#pragma once

#include <array>

#include <Eigen/Core>

namespace alphred::plan {

inline constexpr int kNumCoeffs = 5;
using Basis = Eigen::Matrix<double, kNumCoeffs, 1>;

// [1, tau, tau^2, tau^3, tau^4] and its first and second derivatives.
Basis BasisAt(double tau_s);
Basis BasisRateAt(double tau_s);
Basis BasisAccelAt(double tau_s);

// tau_c of D (3.16).
std::array<double, 3> CollocationTimes(double duration_s);

struct SegmentDynamics {
  // [a_2; a_3; a_4] = K [a_0; a_1; u] (per axis, the same for x and y).
  Eigen::Matrix3d K = Eigen::Matrix3d::Zero();
  // [r(Delta); r'(Delta)] = Phi [a_0; a_1; u].
  Eigen::Matrix<double, 2, 3> Phi = Eigen::Matrix<double, 2, 3>::Zero();
};

// omega2[c] = omega^2 at tau_c (0 for a flight segment).
SegmentDynamics MakeSegmentDynamics(double duration_s, const std::array<double, 3>& omega2);

// G with int_0^Delta r''(tau)^2 dtau = [a_2 a_3 a_4] G [a_2 a_3 a_4]' (the exact integral of
// D (3.8) on one segment; D (3.9) samples it).
Eigen::Matrix3d AccelGram(double duration_s);

}  // namespace alphred::plan

#include "plan/segment_basis.h"

#include <Eigen/LU>

namespace alphred::plan {

Basis BasisAt(double t) {
  Basis b;
  b << 1.0, t, t * t, t * t * t, t * t * t * t;
  return b;
}

Basis BasisRateAt(double t) {
  Basis b;
  b << 0.0, 1.0, 2.0 * t, 3.0 * t * t, 4.0 * t * t * t;
  return b;
}

Basis BasisAccelAt(double t) {
  Basis b;
  b << 0.0, 0.0, 2.0, 6.0 * t, 12.0 * t * t;
  return b;
}

std::array<double, 3> CollocationTimes(double duration_s) {
  return {0.0, 0.5 * duration_s, duration_s};
}

SegmentDynamics MakeSegmentDynamics(double duration_s, const std::array<double, 3>& omega2) {
  const std::array<double, 3> tc = CollocationTimes(duration_s);
  Eigen::Matrix3d M, R;   // M [a2 a3 a4]' = R [a0 a1 u]'
  for (int c = 0; c < 3; ++c) {
    const double t = tc[c], w = omega2[c];
    M(c, 0) = 2.0 - w * t * t;
    M(c, 1) = 6.0 * t - w * t * t * t;
    M(c, 2) = 12.0 * t * t - w * t * t * t * t;
    R(c, 0) = w;
    R(c, 1) = w * t;
    R(c, 2) = -w;
  }
  SegmentDynamics s;
  s.K = M.partialPivLu().solve(R);
  const Basis b = BasisAt(duration_s), bd = BasisRateAt(duration_s);
  // r(Delta) = a0 + a1 Delta + [b2 b3 b4] K [a0 a1 u]', likewise r'(Delta).
  s.Phi.row(0) = b.tail<3>().transpose() * s.K;
  s.Phi.row(1) = bd.tail<3>().transpose() * s.K;
  s.Phi(0, 0) += b[0];
  s.Phi(0, 1) += b[1];
  s.Phi(1, 1) += bd[1];
  return s;
}

Eigen::Matrix3d AccelGram(double d) {
  const double d2 = d * d, d3 = d2 * d, d4 = d3 * d, d5 = d4 * d;
  Eigen::Matrix3d G;
  // r'' = 2 a2 + 6 a3 tau + 12 a4 tau^2: G_ij = int b_i b_j with b = (2, 6 tau, 12 tau^2).
  G << 4.0 * d, 6.0 * d2, 8.0 * d3,
       6.0 * d2, 12.0 * d3, 18.0 * d4,
       8.0 * d3, 18.0 * d4, 28.8 * d5;
  return G;
}

}  // namespace alphred::plan

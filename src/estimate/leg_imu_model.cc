#include "estimate/leg_imu_model.h"

#include <cmath>

#include "core/so3.h"

namespace alphred::estimate {
namespace {

const Vec3 kGravity_W(0.0, 0.0, -kGravity);

}  // namespace

Quat QuatExp(const Vec3& phi) noexcept {
  const double t = phi.norm();
  const double h = 0.5 * t;
  // sin(h)/t = 1/2 (1 - h^2/6 + h^4/120): below 1e-4 rad the series is exact to rounding.
  const double k = t < 1e-4 ? 0.5 * (1.0 - h * h / 6.0) : std::sin(h) / t;
  return Quat(std::cos(h), k * phi.x(), k * phi.y(), k * phi.z());
}

NominalState BoxPlus(const NominalState& x, const ErrorVec& dx) noexcept {
  NominalState y;
  y.r_W_m = x.r_W_m + dx.segment<3>(kR);
  y.v_W_mps = x.v_W_mps + dx.segment<3>(kV);
  y.q_WB = (x.q_WB * QuatExp(dx.segment<3>(kTh))).normalized();
  for (int i = 0; i < kNumLimbs; ++i) y.p_WF_m[i] = x.p_WF_m[i] + dx.segment<3>(FootIndex(i));
  y.b_a_B_mps2 = x.b_a_B_mps2 + dx.segment<3>(kBa);
  y.b_w_B_radps = x.b_w_B_radps + dx.segment<3>(kBw);
  return y;
}

ErrorVec BoxMinus(const NominalState& y, const NominalState& x) noexcept {
  ErrorVec dx;
  dx.segment<3>(kR) = y.r_W_m - x.r_W_m;
  dx.segment<3>(kV) = y.v_W_mps - x.v_W_mps;
  dx.segment<3>(kTh) = Log(x.q_WB.toRotationMatrix().transpose() * y.q_WB.toRotationMatrix());
  for (int i = 0; i < kNumLimbs; ++i) dx.segment<3>(FootIndex(i)) = y.p_WF_m[i] - x.p_WF_m[i];
  dx.segment<3>(kBa) = y.b_a_B_mps2 - x.b_a_B_mps2;
  dx.segment<3>(kBw) = y.b_w_B_radps - x.b_w_B_radps;
  return dx;
}

NominalState Propagate(const NominalState& x, const ProcessInput& u, double dt_s) noexcept {
  NominalState y = x;
  const Vec3 w_B = u.imu.w_B_radps - x.b_w_B_radps;
  const Vec3 a_W = x.q_WB * (u.imu.f_B_mps2 - x.b_a_B_mps2) + kGravity_W;
  y.r_W_m = x.r_W_m + dt_s * x.v_W_mps + 0.5 * dt_s * dt_s * a_W;   // D (2.1)
  y.v_W_mps = x.v_W_mps + dt_s * a_W;                               // D (2.2)
  y.q_WB = (x.q_WB * QuatExp(dt_s * w_B)).normalized();             // D (2.3)
  for (int i = 0; i < kNumLimbs; ++i) {                             // D (2.4), rolling
    if (u.rolling_radius_m[i] == 0.0) continue;
    const Vec3 w_T_W = x.q_WB * (w_B + u.w_FB_B_radps[i]);
    y.p_WF_m[i] += dt_s * u.rolling_radius_m[i] * w_T_W.cross(Vec3::UnitZ());
  }
  return y;                                                         // D (2.5), (2.6)
}

void ProcessJacobian(const NominalState& x, const ProcessInput& u, double dt_s, ErrorCov* F) noexcept {
  const Mat3 R = x.q_WB.toRotationMatrix();
  const Vec3 a_B = u.imu.f_B_mps2 - x.b_a_B_mps2;
  const Vec3 w_B = u.imu.w_B_radps - x.b_w_B_radps;
  const Vec3 phi = dt_s * w_B;
  const Mat3 RHa = R * Hat(a_B);
  F->setIdentity();
  F->block<3, 3>(kR, kV) = dt_s * Mat3::Identity();
  F->block<3, 3>(kR, kTh) = -0.5 * dt_s * dt_s * RHa;
  F->block<3, 3>(kR, kBa) = -0.5 * dt_s * dt_s * R;
  F->block<3, 3>(kV, kTh) = -dt_s * RHa;
  F->block<3, 3>(kV, kBa) = -dt_s * R;
  F->block<3, 3>(kTh, kTh) = Exp(phi).transpose();
  F->block<3, 3>(kTh, kBw) = -dt_s * RightJacobian(phi);
  const Mat3 HzR = Hat(Vec3::UnitZ()) * R;
  for (int i = 0; i < kNumLimbs; ++i) {
    if (u.rolling_radius_m[i] == 0.0) continue;
    const double k = dt_s * u.rolling_radius_m[i];
    F->block<3, 3>(FootIndex(i), kTh) = k * HzR * Hat(w_B + u.w_FB_B_radps[i]);
    F->block<3, 3>(FootIndex(i), kBw) = k * HzR;
  }
}

void ProcessNoiseCovariance(const ProcessNoise& n, double dt_s, ErrorCov* Q) noexcept {
  Q->setZero();
  const Mat3 I = Mat3::Identity();
  const double sa2 = n.accel_mps2 * n.accel_mps2;
  const double dt2 = dt_s * dt_s;
  Q->block<3, 3>(kR, kR) = 0.25 * dt2 * dt2 * sa2 * I;
  Q->block<3, 3>(kR, kV) = 0.5 * dt2 * dt_s * sa2 * I;
  Q->block<3, 3>(kV, kR) = 0.5 * dt2 * dt_s * sa2 * I;
  Q->block<3, 3>(kV, kV) = dt2 * sa2 * I;
  // Jr(phi) Jr(phi)^T = I + O(|phi|^2) with |phi| ~ 1e-2 rad per interval: isotropic.
  Q->block<3, 3>(kTh, kTh) = dt2 * n.gyro_radps * n.gyro_radps * I;
  for (int i = 0; i < kNumLimbs; ++i)
    Q->block<3, 3>(FootIndex(i), FootIndex(i)) = dt_s * n.foot_m_per_sqrt_s[i] * n.foot_m_per_sqrt_s[i] * I;
  Q->block<3, 3>(kBa, kBa) = dt_s * n.accel_bias_mps2_per_sqrt_s * n.accel_bias_mps2_per_sqrt_s * I;
  Q->block<3, 3>(kBw, kBw) = dt_s * n.gyro_bias_radps_per_sqrt_s * n.gyro_bias_radps_per_sqrt_s * I;
}

Vec3 FootMeasurement(const NominalState& x, int foot) noexcept {
  return x.q_WB.conjugate() * (x.p_WF_m[foot] - x.r_W_m);   // D (2.7)
}

void FootMeasurementJacobian(const NominalState& x, int foot, Eigen::Matrix<double, 3, kErrorDim>* H) noexcept {
  const Mat3 Rt = x.q_WB.toRotationMatrix().transpose();
  H->setZero();
  H->block<3, 3>(0, kR) = -Rt;
  H->block<3, 3>(0, kTh) = Hat(FootMeasurement(x, foot));
  H->block<3, 3>(0, FootIndex(foot)) = Rt;
}

Vec3 FootSlipVelocityW(const NominalState& x, const Vec3& w_B_radps, const Vec3& s_B_m, const Vec3& s_dot_B_mps,
                       const Vec3& w_FB_B_radps, double rolling_radius_m) noexcept {
  const Vec3 v_reading_W = x.v_W_mps + x.q_WB * (w_B_radps.cross(s_B_m) + s_dot_B_mps);
  const Vec3 v_rolling_W = rolling_radius_m * (x.q_WB * (w_B_radps + w_FB_B_radps)).cross(Vec3::UnitZ());
  return v_reading_W - v_rolling_W;
}

PairYawRate FeetPairYawRate(const Vec3& up_B, const Vec3& s_i_B_m, const Vec3& s_j_B_m, const Vec3& s_dot_i_B_mps,
                            const Vec3& s_dot_j_B_mps, const Vec3& w_FB_i_B_radps, const Vec3& w_FB_j_B_radps,
                            double rolling_radius_m) noexcept {
  PairYawRate r;
  const Vec3 d = s_j_B_m - s_i_B_m;
  const Vec3 e = (s_dot_j_B_mps - s_dot_i_B_mps) - rolling_radius_m * (w_FB_j_B_radps - w_FB_i_B_radps).cross(up_B);
  const Vec3 n = up_B.cross(d);
  const double L = n.squaredNorm();
  r.span_m = std::sqrt(L);
  if (!(L > 0.0)) return r;
  r.y_radps = -e.dot(n) / L;
  r.m_B = d.cross(n) / L;
  return r;
}

void FootSeedJacobian(const NominalState& x, const Vec3& s_B_m, Eigen::Matrix<double, 3, kErrorDim>* J) noexcept {
  J->setZero();
  J->block<3, 3>(0, kR) = Mat3::Identity();
  J->block<3, 3>(0, kTh) = -x.q_WB.toRotationMatrix() * Hat(s_B_m);
}

}  // namespace alphred::estimate

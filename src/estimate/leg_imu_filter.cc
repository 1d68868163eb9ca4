#include "estimate/leg_imu_filter.h"

#include <algorithm>
#include <cmath>

#include "core/so3.h"

namespace alphred::estimate {

LegImuFilter::LegImuFilter(const RobotModel& params, const FilterConfig& config)
    : kinematics_(params.kinematics()), foot_radius_m_(params.foot_radius_m), config_(config) {}

void LegImuFilter::Update(const EstimatorInput& in) {
  const hal::SensorFrame& s = *in.sensors;
  // A non-finite reading would poison the state for good: hold the estimate for this tick.
  if (!s.imu.accel_B_mps2.allFinite() || !s.imu.gyro_B_radps.allFinite() || !s.q_rad.allFinite() ||
      !s.qd_radps.allFinite())
    return;
  LegReadings legs;
  for (int i = 0; i < kNumLimbs; ++i) {
    const Vec3 q = s.q_rad.segment<3>(3 * i), qd = s.qd_radps.segment<3>(3 * i);
    legs.s_B_m[i] = kinematics_.FootPosition(i, q);
    const Vec3 pitch_axis_B = kinematics_.R_BL(i) * Vec3(-std::sin(q[0]), std::cos(q[0]), 0.0);   // Rz(q1) e_y
    legs.w_FB_B_radps[i] = qd[0] * Vec3::UnitZ() + (qd[1] + qd[2]) * pitch_axis_B;
    legs.s_dot_B_mps[i] = kinematics_.Jacobian(i, q) * qd;
  }
  legs.has_rates = true;
  ImuInput imu;
  imu.f_B_mps2 = s.imu.accel_B_mps2;
  imu.w_B_radps = s.imu.gyro_B_radps;
  if (!initialized_) {
    InitializeAtRest(s.t_s, imu, legs, in.contact_probability);
  } else {
    Step(s.t_s, imu, legs, in.contact_probability);
    if (in.body_parked && config_.still_update) ParkedUpdate();
    if (in.body_still && config_.still_update) StillUpdate(imu.w_B_radps);
  }
}

void LegImuFilter::StillUpdate(const Vec3& gyro_B_radps) {
  const int j = kBw + 2;
  const double var = config_.gyro_noise_radps * config_.gyro_noise_radps +
                     config_.still_yaw_rate_radps * config_.still_yaw_rate_radps;
  const double s = P_(j, j) + var;
  if (!(s > 0.0)) return;
  const double innovation = gyro_B_radps.z() - x_.b_w_B_radps.z();
  // The gate: a reading this far from the bias is the body turning (the sit's settling, a
  // push), which the measurement's "no turn" would put into the bias and take off the heading.
  if (!(innovation * innovation <= config_.still_gate_sigma * config_.still_gate_sigma * s)) return;
  const ErrorVec p_j = P_.col(j);
  x_ = BoxPlus(x_, p_j * (innovation / s));
  // P - P e_j e_j^T P / s, the Joseph form's value for a scalar measurement with K = P e_j / s.
  P_.noalias() -= (p_j / s) * p_j.transpose();
}

void LegImuFilter::FeetYawRateUpdate(const Vec3& gyro_B_radps, const LegReadings& legs,
                                     const std::array<bool, kNumLimbs>& held) {
  const FilterConfig& c = config_;
  if (!legs.has_rates) return;
  const Vec3 up_B = x_.q_WB.conjugate() * Vec3::UnitZ();
  const double rho = c.foot_rolling ? foot_radius_m_ : 0.0;
  auto still = [&](int i) { return held[i] && legs.s_dot_B_mps[i].norm() <= c.feet_still_speed_mps; };
  PairYawRate pair;
  for (int i = 0; i < kNumLimbs; ++i) {
    if (!still(i)) continue;
    for (int j = i + 1; j < kNumLimbs; ++j) {
      if (!still(j)) continue;
      const PairYawRate r = FeetPairYawRate(up_B, legs.s_B_m[i], legs.s_B_m[j], legs.s_dot_B_mps[i],
                                            legs.s_dot_B_mps[j], legs.w_FB_B_radps[i], legs.w_FB_B_radps[j], rho);
      if (r.span_m > pair.span_m) pair = r;
    }
  }
  if (!(pair.span_m >= c.feet_yaw_rate_min_span_m)) return;
  // h = (gyro - b_w) . m_B: H = -m_B^T at b_w.
  const ErrorVec ph = -(P_.middleCols<3>(kBw) * pair.m_B);
  const double var = c.gyro_noise_radps * c.gyro_noise_radps * pair.m_B.squaredNorm() +
                     c.feet_yaw_rate_noise_radps * c.feet_yaw_rate_noise_radps;
  const double s = pair.m_B.dot(P_.block<3, 3>(kBw, kBw) * pair.m_B) + var;
  if (!(s > 0.0)) return;
  const double innovation = pair.y_radps - (gyro_B_radps - x_.b_w_B_radps).dot(pair.m_B);
  // The gate: a pair turning against the gyro is not two feet holding (a slide, a foot rocking).
  if (!(innovation * innovation <= c.feet_yaw_rate_gate_sigma * c.feet_yaw_rate_gate_sigma * s)) return;
  x_ = BoxPlus(x_, ph * (innovation / s));
  P_.noalias() -= (ph / s) * ph.transpose();   // the scalar Joseph form's value, K = P H^T / s
}

void LegImuFilter::ParkedUpdate() {
  const double var = config_.parked_velocity_mps * config_.parked_velocity_mps;
  for (int axis = 0; axis < 3; ++axis) {
    const int j = kV + axis;
    const double s = P_(j, j) + var;
    if (!(s > 0.0)) continue;
    const ErrorVec p_j = P_.col(j);
    x_ = BoxPlus(x_, p_j * ((0.0 - x_.v_W_mps[axis]) / s));
    P_.noalias() -= (p_j / s) * p_j.transpose();
  }
}

bool LegImuFilter::BodyCovariance(BodyCov* P) const {
  if (!initialized_) return false;
  *P = P_.topLeftCorner<9, 9>();   // r, v, th lead the error state
  return true;
}

void LegImuFilter::InitializeAtRest(double t_s, const ImuInput& imu, const LegReadings& legs,
                                    const std::array<double, kNumLimbs>& contact_probability) {
  const LimbArray3& s_B_m = legs.s_B_m;
  const FilterConfig& c = config_;
  const Vec3& f = imu.f_B_mps2;
  // At rest f = R^T (0, 0, g) = g (-sin pitch, sin roll cos pitch, cos roll cos pitch).
  const double roll = std::atan2(f.y(), f.z());
  const double pitch = std::atan2(-f.x(), std::hypot(f.y(), f.z()));
  const Mat3 R = RotationFromRollPitchYaw(roll, pitch, 0.0);
  x_ = NominalState{};
  x_.q_WB = Quat(R);
  int n = 0;
  double z_sum = 0.0;
  for (int i = 0; i < kNumLimbs; ++i) {
    contact_[i] = contact_probability[i] >= c.contact_threshold;
    if (contact_[i]) {
      z_sum += (R * s_B_m[i]).z();
      ++n;
    }
  }
  if (n == 0)   // nothing reports contact: take every foot as resting on the ground
    for (int i = 0; i < kNumLimbs; ++i, ++n) z_sum += (R * s_B_m[i]).z();
  x_.r_W_m = Vec3(0.0, 0.0, c.ground_z_m + foot_radius_m_ - z_sum / n);

  P_.setZero();
  const Mat3 I = Mat3::Identity();
  P_.block<3, 3>(kR, kR) = c.init_position_m * c.init_position_m * I;
  P_.block<3, 3>(kV, kV) = c.init_velocity_mps * c.init_velocity_mps * I;
  // Tilt error from the accelerometer's bias b and noise n: with u = f / |f| (up, in B) the
  // reading is g (u + u x dth) + b + n, so dth = Hat(u) (b + n) / g across u; yaw (along u)
  // is the assumption's.
  const Vec3 u = f.normalized();
  const Mat3 M = Hat(u) / f.norm();
  const double var_b = c.accel_bias_init_mps2 * c.accel_bias_init_mps2;
  const double var_n = c.accel_noise_mps2 * c.accel_noise_mps2;
  P_.block<3, 3>(kTh, kTh) = (var_b + var_n) * M * M.transpose() + c.init_yaw_rad * c.init_yaw_rad * u * u.transpose();
  P_.block<3, 3>(kTh, kBa) = var_b * M;
  P_.block<3, 3>(kBa, kTh) = var_b * M.transpose();
  P_.block<3, 3>(kBa, kBa) = var_b * I;
  P_.block<3, 3>(kBw, kBw) = c.gyro_bias_init_radps * c.gyro_bias_init_radps * I;
  for (int i = 0; i < kNumLimbs; ++i) Reseed(i, s_B_m[i]);

  t_prev_s_ = t_s;
  imu_prev_ = imu;
  legs_prev_ = legs;
  initialized_ = true;
  WriteState(t_s, imu);
}

void LegImuFilter::Initialize(double t_s, const ImuInput& imu, const LegReadings& legs, const NominalState& x,
                              const ErrorCov& P) {
  x_ = x;
  P_ = P;
  contact_.fill(true);
  t_prev_s_ = t_s;
  imu_prev_ = imu;
  legs_prev_ = legs;
  initialized_ = true;
  WriteState(t_s, imu);
}

void LegImuFilter::Step(double t_s, const ImuInput& imu, const LegReadings& legs,
                        const std::array<double, kNumLimbs>& contact_probability) {
  const LimbArray3& s_B_m = legs.s_B_m;
  const FilterConfig& c = config_;
  std::array<bool, kNumLimbs> now{};
  for (int i = 0; i < kNumLimbs; ++i) now[i] = contact_probability[i] >= c.contact_threshold;

  const double dt = t_s - t_prev_s_;
  if (dt > 0.0) {
    // The mean of the readings at both ends integrates to second order (D (2.1)-(2.3) are
    // first order in a held input). Consecutive means share a reading, so over many intervals
    // the white noise adds up as one full reading per interval, not half of one.
    ProcessInput u;
    u.imu.f_B_mps2 = 0.5 * (imu_prev_.f_B_mps2 + imu.f_B_mps2);
    u.imu.w_B_radps = 0.5 * (imu_prev_.w_B_radps + imu.w_B_radps);
    for (int i = 0; i < kNumLimbs; ++i) u.w_FB_B_radps[i] = 0.5 * (legs_prev_.w_FB_B_radps[i] + legs.w_FB_B_radps[i]);
    GateSlippingFeet(u, legs, &now);
    for (int i = 0; i < kNumLimbs; ++i)
      u.rolling_radius_m[i] = c.foot_rolling && now[i] && contact_[i] ? foot_radius_m_ : 0.0;
    ProcessNoise q;
    q.accel_mps2 = std::sqrt(c.accel_noise_mps2 * c.accel_noise_mps2 +
                             c.accel_motion_noise_mps2 * c.accel_motion_noise_mps2);
    q.gyro_radps = std::sqrt(c.gyro_noise_radps * c.gyro_noise_radps +
                             c.gyro_motion_noise_radps * c.gyro_motion_noise_radps);
    // Per-reading random walks to per-second densities.
    q.accel_bias_mps2_per_sqrt_s = c.accel_bias_walk_mps2 * std::sqrt(c.imu_rate_hz);
    q.gyro_bias_radps_per_sqrt_s = c.gyro_bias_walk_radps * std::sqrt(c.imu_rate_hz);
    for (int i = 0; i < kNumLimbs; ++i)
      q.foot_m_per_sqrt_s[i] = now[i] && contact_[i] ? c.foot_stance_walk_m_per_sqrt_s : c.foot_swing_walk_m_per_sqrt_s;
    Predict(u, dt, q);
    P_ = 0.5 * (P_ + P_.transpose());
  }

  std::array<bool, kNumLimbs> held{};
  for (int i = 0; i < kNumLimbs; ++i) held[i] = now[i] && contact_[i];
  FootMeasurements m;
  for (int i = 0; i < kNumLimbs; ++i) {
    if (now[i] && !contact_[i]) {
      Reseed(i, s_B_m[i]);
    } else if (now[i]) {
      m.foot[m.count] = i;
      m.s_B_m[m.count] = s_B_m[i];
      m.var_m2[m.count] = c.kinematics_noise_m * c.kinematics_noise_m / std::min(contact_probability[i], 1.0);
      ++m.count;
    }
    contact_[i] = now[i];
  }
  if (c.flat_ground) {
    m.ground = true;
    m.height_m = c.ground_z_m + foot_radius_m_;
    m.height_var_m2 = c.ground_height_noise_m * c.ground_height_noise_m;
  }
  if (m.count > 0) {
    Correct(m);
    P_ = 0.5 * (P_ + P_.transpose());
  }
  if (c.feet_yaw_rate_update) FeetYawRateUpdate(imu.w_B_radps, legs, held);
  t_prev_s_ = t_s;
  imu_prev_ = imu;
  legs_prev_ = legs;
  WriteState(t_s, imu);
}

void LegImuFilter::GateSlippingFeet(const ProcessInput& u, const LegReadings& legs, std::array<bool, kNumLimbs>* now) {
  const FilterConfig& c = config_;
  if (!(c.slip_gate_sigma > 0.0) || !legs.has_rates || !legs_prev_.has_rates) return;
  // Per axis (world x, y): the velocity's variance and the reading's rate noise.
  const Mat2 S = P_.block<2, 2>(kV, kV) + c.slip_speed_noise_mps * c.slip_speed_noise_mps * Mat2::Identity();
  const Mat2 S_inv = S.inverse();   // 2x2, S positive definite (noise^2 I + a covariance block)
  const Vec3 w_B = u.imu.w_B_radps - x_.b_w_B_radps;
  const double gate2 = c.slip_gate_sigma * c.slip_gate_sigma;
  std::array<bool, kNumLimbs> slipping{};
  int held = 0, slips = 0;
  for (int i = 0; i < kNumLimbs; ++i) {
    if (!((*now)[i] && contact_[i])) continue;
    ++held;
    const Vec3 s_mid = 0.5 * (legs.s_B_m[i] + legs_prev_.s_B_m[i]);
    const Vec3 s_dot = 0.5 * (legs.s_dot_B_mps[i] + legs_prev_.s_dot_B_mps[i]);
    const double rho = c.foot_rolling ? foot_radius_m_ : 0.0;
    const Vec2 v_slip = FootSlipVelocityW(x_, w_B, s_mid, s_dot, u.w_FB_B_radps[i], rho).head<2>();
    slipping[i] = !(v_slip.dot(S_inv * v_slip) <= gate2);
    slips += slipping[i];
  }
  // Every held foot moving alike is the body's velocity estimate off (an impulse), not slip.
  if (slips == 0 || slips == held) return;
  for (int i = 0; i < kNumLimbs; ++i)
    if (slipping[i]) (*now)[i] = false;
}

bool LegImuFilter::ReanchorHeight(double feet_z_W_m) {
  if (!initialized_ || !std::isfinite(feet_z_W_m)) return false;
  int n = 0;
  double z_sum = 0.0;
  for (int i = 0; i < kNumLimbs; ++i) {
    if (!contact_[i]) continue;
    z_sum += x_.p_WF_m[i].z();
    ++n;
  }
  if (n == 0) return false;
  const double dz = feet_z_W_m - z_sum / n;
  x_.r_W_m.z() += dz;
  for (Vec3& p : x_.p_WF_m) p.z() += dz;
  state_.p_WB_m = x_.r_W_m;
  return true;
}

void LegImuFilter::Reseed(int foot, const Vec3& s_B_m) {
  // p_i = r + R s: a new landmark. Its cross-covariance is J P (J is zero on the old p_i, whose
  // correlations are dropped), its own covariance J P J^T + R_s.
  Eigen::Matrix<double, 3, kErrorDim> J;
  FootSeedJacobian(x_, s_B_m, &J);
  const int k = FootIndex(foot);
  Eigen::Matrix<double, 3, kErrorDim> JP = J * P_;
  const double var = config_.kinematics_noise_m * config_.kinematics_noise_m;
  JP.block<3, 3>(0, k) = JP * J.transpose() + var * Mat3::Identity();
  P_.block<3, kErrorDim>(k, 0) = JP;
  P_.block<kErrorDim, 3>(0, k) = JP.transpose();
  x_.p_WF_m[foot] = x_.r_W_m + x_.q_WB * s_B_m;
}

void LegImuFilter::WriteState(double t_s, const ImuInput& imu) {
  state_.t_s = t_s;
  state_.p_WB_m = x_.r_W_m;
  state_.q_WB = x_.q_WB;
  state_.v_WB_mps = x_.v_W_mps;
  state_.w_B_radps = imu.w_B_radps - x_.b_w_B_radps;
  state_.valid = initialized_;
}

}  // namespace alphred::estimate

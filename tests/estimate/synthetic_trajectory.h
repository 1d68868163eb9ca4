// A known trajectory for the filter tests: closed-form body motion with the feet fixed on the
// ground, and what an IMU and leg kinematics would read of it (exact, plus white noise and
// constant biases). World z up, g = 9.81 m/s^2, body at the IMU.
#pragma once

#include <cmath>
#include <random>

#include "core/so3.h"
#include "estimate/leg_imu_model.h"

namespace alphred::test {

struct Motion {
  // r(t) = r0 + (A_x (1 - cos w_x t), A_y sin w_y t, A_z sin w_z t); Euler angles (ZYX)
  // roll = a_r sin(w_r t), pitch = a_p sin(w_p t + 1), yaw = a_y sin(w_yaw t).
  Vec3 r0_W_m = Vec3(0.0, 0.0, 0.40);
  Vec3 amp_m = Vec3(0.03, 0.02, 0.01);
  Vec3 omega_radps = Vec3(5.0, 7.0, 9.0);
  Vec3 att_amp_rad = Vec3(0.10, 0.08, 0.15);
  Vec3 att_omega_radps = Vec3(4.0, 5.0, 3.0);
};

struct Sample {
  estimate::NominalState truth;   // biases included
  Vec3 a_W_mps2;                  // true acceleration
  Vec3 w_B_radps;                 // true angular velocity
};

inline Sample Evaluate(const Motion& m, double t, const Vec3& b_a, const Vec3& b_w, const LimbArray3& feet_W) {
  Sample s;
  const Vec3& A = m.amp_m;
  const Vec3& w = m.omega_radps;
  s.truth.r_W_m = m.r0_W_m + Vec3(A.x() * (1 - std::cos(w.x() * t)), A.y() * std::sin(w.y() * t), A.z() * std::sin(w.z() * t));
  s.truth.v_W_mps = Vec3(A.x() * w.x() * std::sin(w.x() * t), A.y() * w.y() * std::cos(w.y() * t), A.z() * w.z() * std::cos(w.z() * t));
  s.a_W_mps2 = Vec3(A.x() * w.x() * w.x() * std::cos(w.x() * t), -A.y() * w.y() * w.y() * std::sin(w.y() * t),
                    -A.z() * w.z() * w.z() * std::sin(w.z() * t));
  const Vec3& a = m.att_amp_rad;
  const Vec3& f = m.att_omega_radps;
  const double roll = a.x() * std::sin(f.x() * t), droll = a.x() * f.x() * std::cos(f.x() * t);
  const double pitch = a.y() * std::sin(f.y() * t + 1.0), dpitch = a.y() * f.y() * std::cos(f.y() * t + 1.0);
  const double yaw = a.z() * std::sin(f.z() * t), dyaw = a.z() * f.z() * std::cos(f.z() * t);
  const Mat3 R = RotationFromRollPitchYaw(roll, pitch, yaw);
  s.truth.q_WB = Quat(R);
  // R = Rz Ry Rx: w_B = Rx^T Ry^T (0, 0, yaw') + Rx^T (0, pitch', 0) + (roll', 0, 0).
  const Mat3 Rx = RotationFromRollPitchYaw(roll, 0, 0), Ry = RotationFromRollPitchYaw(0, pitch, 0);
  s.w_B_radps = Rx.transpose() * Ry.transpose() * Vec3(0, 0, dyaw) + Rx.transpose() * Vec3(0, dpitch, 0) + Vec3(droll, 0, 0);
  s.truth.p_WF_m = feet_W;
  s.truth.b_a_B_mps2 = b_a;
  s.truth.b_w_B_radps = b_w;
  return s;
}

struct Noise {
  double accel_mps2 = 0.03;
  double gyro_radps = 0.003;
  double kinematics_m = 0.003;
};

// IMU and leg readings of a sample with noise from rng.
inline void Read(const Sample& s, const Noise& n, std::mt19937& rng, estimate::ImuInput* imu, LimbArray3* s_B) {
  std::normal_distribution<double> N(0.0, 1.0);
  const Mat3 R = s.truth.q_WB.toRotationMatrix();
  for (int k = 0; k < 3; ++k) {
    imu->f_B_mps2[k] = (R.transpose() * (s.a_W_mps2 + Vec3(0, 0, kGravity)))[k] + s.truth.b_a_B_mps2[k] + n.accel_mps2 * N(rng);
    imu->w_B_radps[k] = s.w_B_radps[k] + s.truth.b_w_B_radps[k] + n.gyro_radps * N(rng);
  }
  for (int i = 0; i < kNumLimbs; ++i) {
    (*s_B)[i] = R.transpose() * (s.truth.p_WF_m[i] - s.truth.r_W_m);
    for (int k = 0; k < 3; ++k) (*s_B)[i][k] += n.kinematics_m * N(rng);
  }
}

inline LimbArray3 SquareFeet() {
  return {Vec3(0.35, 0.35, 0.02), Vec3(-0.35, 0.35, 0.02), Vec3(-0.35, -0.35, 0.02), Vec3(0.35, -0.35, 0.02)};
}

}  // namespace alphred::test

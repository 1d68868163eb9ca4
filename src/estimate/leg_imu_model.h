// The process and measurement model shared by the EKF and the UKF (D 2.3.1, after Bloesch et
// al. 2013, "State estimation for legged robots: consistent fusion of leg kinematics and IMU").
//
// Nominal state x (world W: z up, gravity g_W = (0, 0, -9.81) m/s^2; body B at the IMU):
//   r = p_WB_m, v = v_WB_mps, q = q_WB, p_i = p_WF_m[i] (foot-sphere centres, 4 feet),
//   b_a (accelerometer bias, B, m/s^2), b_w (gyro bias, B, rad/s).
// Error state dx (kErrorDim = 27), x = x_hat [+] dx:
//   r = r_hat + dr, v = v_hat + dv, R_WB = R_hat Exp(dth) (dth in B, rad), p_i = p_hat_i + dp_i,
//   b_a = b_a_hat + dba, b_w = b_w_hat + dbw.
//
// Process over one estimator interval dt (s) with IMU input u = (f_B specific force, w_B
// angular rate), D (2.1)-(2.6) with R = R_WB (D writes R for world-to-body, hence its R^T):
//   a_W = R (f - b_a) + g_W
//   r+ = r + dt v + dt^2/2 a_W                          D (2.1)
//   v+ = v + dt a_W                                     D (2.2)
//   q+ = q (x) exp(dt (w - b_w))                        D (2.3), body-frame increment
//   p_i+ = p_i + dt rho_i (R (w - b_w + w_i)) x e_z     D (2.4), with rolling
//   b_a+ = b_a,  b_w+ = b_w                             D (2.5), (2.6)
// D (2.4) holds the foot still. The foot here is a sphere of radius rho on the tibia, and its
// centre (what kinematics measures) rolls: with the tibia turning at w_T = R (w_B + w_i) (w_i
// its rate relative to the body, from the encoders) on flat ground, v_centre = w_T x rho e_z,
// 2 cm/s at 0.4 m/s of trot, a bias of that size in the velocity if ignored. rho_i = 0 (no
// rolling) for a foot not in contact.
// Measurement of foot i, D (2.7): s_i = R^T (p_i - r) (body frame, m), which the leg's forward
// kinematics on the encoders reads.
//
// Everything here is fixed-size: no allocation, no exceptions.
#pragma once

#include <array>

#include "core/types.h"

namespace alphred::estimate {

inline constexpr int kErrorDim = 27;
// Offsets into the error state.
inline constexpr int kR = 0, kV = 3, kTh = 6, kFeet = 9, kBa = 21, kBw = 24;
inline constexpr int FootIndex(int i) { return kFeet + 3 * i; }
// Per foot: s_i (3 rows) and, on flat ground, its height (1 row).
inline constexpr int kMaxMeasDim = 4 * kNumLimbs;

using ErrorVec = Eigen::Matrix<double, kErrorDim, 1>;
using ErrorCov = Eigen::Matrix<double, kErrorDim, kErrorDim>;

struct NominalState {
  Vec3 r_W_m = Vec3::Zero();
  Vec3 v_W_mps = Vec3::Zero();
  Quat q_WB = Quat::Identity();
  LimbArray3 p_WF_m = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  Vec3 b_a_B_mps2 = Vec3::Zero();
  Vec3 b_w_B_radps = Vec3::Zero();
};

struct ImuInput {
  Vec3 f_B_mps2 = Vec3::Zero();    // specific force (reads +9.81 z at rest, level)
  Vec3 w_B_radps = Vec3::Zero();
};

// The input of one prediction: the IMU, and for each foot its angular velocity relative to the
// body (B, rad/s) and its rolling radius (m, 0: the foot does not roll).
struct ProcessInput {
  ImuInput imu;
  LimbArray3 w_FB_B_radps = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  std::array<double, kNumLimbs> rolling_radius_m{};
};

// Discrete process-noise figures (standard deviations), see FilterNoise in filter_config.h.
struct ProcessNoise {
  double accel_mps2 = 0.0;        // white noise on the interval's f (per interval)
  double gyro_radps = 0.0;        // white noise on the interval's w (per interval)
  double accel_bias_mps2_per_sqrt_s = 0.0;
  double gyro_bias_radps_per_sqrt_s = 0.0;
  std::array<double, kNumLimbs> foot_m_per_sqrt_s{};   // foot random walk, per foot
};

// The unit quaternion exp(phi) = (cos(|phi|/2), sin(|phi|/2) phi/|phi|) of the rotation vector
// phi (rad), with its Taylor series for small |phi|; QuatExp(phi) represents Exp(phi).
Quat QuatExp(const Vec3& phi) noexcept;

// x [+] dx and its inverse y [-] x = dx with x [+] dx = y (the orientation part is
// Log(R_x^T R_y), |dth| <= pi).
NominalState BoxPlus(const NominalState& x, const ErrorVec& dx) noexcept;
ErrorVec BoxMinus(const NominalState& y, const NominalState& x) noexcept;

// The process function D (2.1)-(2.6) above.
NominalState Propagate(const NominalState& x, const ProcessInput& u, double dt_s) noexcept;

// F = d (Propagate(x [+] dx) [-] Propagate(x)) / d dx at dx = 0 (27x27):
//   dr+ = dr + dt dv - dt^2/2 R (Hat(a_B) dth + dba),   a_B = f - b_a
//   dv+ = dv - dt R (Hat(a_B) dth + dba)
//   dth+ = Exp(dt w_B)^T dth - dt Jr(dt w_B) dbw,        w_B = w - b_w
//   dp_i+ = dp_i + dt rho_i Hat(e_z) R (Hat(w_B + w_i) dth + dbw)
void ProcessJacobian(const NominalState& x, const ProcessInput& u, double dt_s, ErrorCov* F) noexcept;

// Discrete process-noise covariance Q in error coordinates over dt: white accelerometer and
// gyro noise n on the held input enter as dv = -dt R n_a, dr = -dt^2/2 R n_a, dth = -dt Jr n_w
// (isotropic, so R drops out), bias and foot random walks as dt sigma^2.
void ProcessNoiseCovariance(const ProcessNoise& noise, double dt_s, ErrorCov* Q) noexcept;

// D (2.7): s_i = R^T (p_i - r), body frame, m.
Vec3 FootMeasurement(const NominalState& x, int foot) noexcept;

// H_i = d s_i(x [+] dx) / d dx at 0 (3x27): -R^T at r, Hat(s_i) at th, R^T at p_i.
void FootMeasurementJacobian(const NominalState& x, int foot, Eigen::Matrix<double, 3, kErrorDim>* H) noexcept;

// Flat-ground pseudo-measurement (after the MIT Cheetah estimator, Bledt et al. 2018): a foot
// in contact has its sphere centre at h_i = e_z^T p_i = ground + foot radius. Linear in the
// state: the Jacobian is e_z^T at p_i.
inline double FootHeight(const NominalState& x, int foot) noexcept { return x.p_WF_m[foot].z(); }

// The velocity over the ground of a foot-sphere centre that the legs read, W (m/s): the centre
// is r + R s (D (2.7) solved for p_i), so d/dt = v + R (w_B x s + s_dot) with w_B = w - b_w the
// body rate and s_dot the reading's rate (B); less what the sphere's rolling moves it, D (2.4)
// as above: rho (R (w_B + w_FB)) x e_z. Zero for a foot that holds; a foot that slides while
// taken as in contact reads its slide (the filter's slip gate, leg_imu_filter.h).
Vec3 FootSlipVelocityW(const NominalState& x, const Vec3& w_B_radps, const Vec3& s_B_m, const Vec3& s_dot_B_mps,
                       const Vec3& w_FB_B_radps, double rolling_radius_m) noexcept;

// What two held feet say of the body's turn about the vertical. Feet i and j that hold keep
// R d constant (d = s_j - s_i, B), so d/dt (R d) = 0 less the spheres' rolling, D (2.4)
// differenced (the body's own rate cancels in it): w_B x d + e = 0 with
// e = d_dot - rho (w_FB_j - w_FB_i) x u_B, u_B = R^T e_z (up, in B). Its component along
// n = u_B x d (across the pair, horizontal) is, with (w x d).n = w.(d x n):
//   y = -(e . n) / L = w_B . m_B,   m_B = (d x n) / L,   L = |n|^2 (the pair's horizontal span^2),
// so y is the rate about the vertical the legs read (m_B = u_B for a pair at equal height), and
// h(x) = (w - b_w) . m_B is linear in the gyro bias (Jacobian -m_B^T at b_w). Rates are the
// readings' (s_dot = J(q) qd, w_FB from the encoders).
struct PairYawRate {
  double y_radps = 0.0;
  Vec3 m_B = Vec3::Zero();
  double span_m = 0.0;   // sqrt(L)
};
PairYawRate FeetPairYawRate(const Vec3& up_B, const Vec3& s_i_B_m, const Vec3& s_j_B_m, const Vec3& s_dot_i_B_mps,
                            const Vec3& s_dot_j_B_mps, const Vec3& w_FB_i_B_radps, const Vec3& w_FB_j_B_radps,
                            double rolling_radius_m) noexcept;

// The error-state Jacobian of re-seeding foot i from a body-frame reading s: p_i = r + R s,
// dp_i = dr - R Hat(s) dth (3x27, zero elsewhere).
void FootSeedJacobian(const NominalState& x, const Vec3& s_B_m, Eigen::Matrix<double, 3, kErrorDim>* J) noexcept;

}  // namespace alphred::estimate

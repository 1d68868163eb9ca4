// What the EKF and the UKF share (D 2.3.1, Bloesch et al. 2013): the state and its error
// covariance, the standing-start initialisation, the contact bookkeeping (feet in contact
// measured, feet in the air floating, touchdown re-seeding), the forward kinematics on the
// encoders, and the BodyState output. A derived filter supplies the two steps that differ:
// Predict (the IMU prediction, D (2.1)-(2.6)) and Correct (the leg-kinematics update, D (2.7)),
// both on the model of leg_imu_model.h.
//
// Contacts (p_i = EstimatorInput::contact_probability, foot in contact for p_i >= 0.5):
//  - in contact now and at the previous tick: the foot's process noise is the stance random
//    walk, and s_i is measured with variance kinematics_noise^2 / p_i per axis;
//  - not in contact: the foot's process noise is inflated (swing walk) and it is not measured,
//    so it floats and does not pull the body;
//  - in contact but sliding (the slip gate, GateSlippingFeet): as not in contact;
//  - two held feet still in the body: their readings' rates measure the gyro's bias
//    (FeetYawRateUpdate);
//  - touchdown (in contact now, not before): the foot is re-seeded from the reading,
//    p_i = r + R s_i, with the covariance of a new landmark (P_ii = J P J^T + R_s, P_ix = J P
//    with J = FootSeedJacobian): no information is gained or lost, and from the next tick on
//    the foot holds the body.
// Initialisation (first Update): the robot stands still, or lies, at the world origin x-y at
// yaw 0 (as the simulator starts it). Roll and pitch from the accelerometer, yaw 0; height
// such that the feet in contact (all feet if none is) rest their sphere centres foot_radius
// above z = 0; velocity and biases zero. The roll / pitch error is the accelerometer's bias
// and noise over g, so its covariance and its correlation with b_a are set from them.
#pragma once

#include <array>

#include <Eigen/Cholesky>

#include "estimate/filter_config.h"
#include "estimate/leg_imu_model.h"
#include "estimate/state_estimator.h"
#include "model/leg_kinematics.h"
#include "model/robot_model.h"

namespace alphred::estimate {

// Feet measured at one tick: foot[k] with reading s[k] (B, m) and per-axis variance var[k]
// (m^2); with ground, also the flat-ground height of each (FootHeight = height_m, variance
// height_var_m2). Rows: 3 per foot, then one per foot with ground.
struct FootMeasurements {
  int count = 0;
  std::array<int, kNumLimbs> foot{};
  std::array<Vec3, kNumLimbs> s_B_m{};
  std::array<double, kNumLimbs> var_m2{};
  bool ground = false;
  double height_m = 0.0;
  double height_var_m2 = 0.0;
  int rows() const { return (ground ? 4 : 3) * count; }
};

// What the legs' encoders say at one tick: each foot-sphere centre in B (forward kinematics,
// m) and the tibia's angular velocity relative to the body, in B (rad/s):
// w_FB = qd1 e_z + (qd2 + qd3) R_BL Rz(q1) e_y (leg_kinematics.h's joint axes).
// With rates (has_rates), also each foot-sphere centre's rate in B, s_dot = J(q) qd (m/s), which
// the slip gate reads; readings without them are not gated.
struct LegReadings {
  LimbArray3 s_B_m = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  LimbArray3 w_FB_B_radps = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  LimbArray3 s_dot_B_mps = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  bool has_rates = false;
};

class LegImuFilter : public StateEstimator {
 public:
  LegImuFilter(const RobotModel& params, const FilterConfig& config);
  LegImuFilter(RobotModel&&, const FilterConfig&) = delete;   // keeps a reference to the model

  // StateEstimator: forward kinematics on the encoders, then Step (or the initialisation on
  // the first call); a tick with a non-finite reading is skipped. Never allocates, never
  // throws.
  void Update(const EstimatorInput& in) override;
  const BodyState& state() const override { return state_; }
  bool BodyCovariance(BodyCov* P) const override;
  bool ReanchorHeight(double feet_z_W_m) override;

  // The filter on readings directly (tests, replay): s_B_m are the feet in the body frame
  // (what forward kinematics gives), contact_probability as in EstimatorInput.
  void InitializeAtRest(double t_s, const ImuInput& imu, const LegReadings& legs,
                        const std::array<double, kNumLimbs>& contact_probability);
  // Start from a given estimate and covariance (contact flags: all feet in contact).
  void Initialize(double t_s, const ImuInput& imu, const LegReadings& legs, const NominalState& x,
                  const ErrorCov& P);
  // One tick: predict over t_s - t_prev with the mean of the previous and this reading (IMU
  // and tibia rates), update the contacts, re-seed touchdowns, correct with the feet in
  // contact.
  void Step(double t_s, const ImuInput& imu, const LegReadings& legs,
            const std::array<double, kNumLimbs>& contact_probability);

  bool initialized() const { return initialized_; }
  const NominalState& x() const { return x_; }
  const ErrorCov& P() const { return P_; }
  bool in_contact(int foot) const { return contact_[foot]; }
  const FilterConfig& config() const { return config_; }

 protected:
  // x_, P_ <- the prediction over dt_s with input u and process noise q.
  virtual void Predict(const ProcessInput& u, double dt_s, const ProcessNoise& q) = 0;
  // x_, P_ <- the update with the measurements m (count >= 1).
  virtual void Correct(const FootMeasurements& m) = 0;

  NominalState x_;
  ErrorCov P_ = ErrorCov::Identity();

 private:
  void Reseed(int foot, const Vec3& s_B_m);
  // The slip gate (FilterConfig::slip_gate_sigma): a foot held since the previous tick whose
  // reading moves over the ground (FootSlipVelocityW at the prior, on the interval's mean
  // rates) beyond the gate is taken out of contact in *now (not
  // measured, floating; re-seeded when it holds again), unless every held foot gates.
  void GateSlippingFeet(const ProcessInput& u, const LegReadings& legs, std::array<bool, kNumLimbs>* now);
  // The body still: the gyro's z reading measures the yaw-rate bias, h(x) = b_w.z (body z; the
  // body on its casters is level within ~0.02 rad), a scalar linear update for the EKF and the UKF.
  void StillUpdate(const Vec3& gyro_B_radps);
  // Held feet read the turn (FilterConfig::feet_yaw_rate_update): of the feet held since the
  // previous tick (held) whose readings are still in the body, the widest pair's FeetPairYawRate
  // is the rate the gyro should read, h(x) = (gyro - b_w) . m_B, a scalar linear update on b_w
  // (EKF and UKF alike), innovation-gated.
  void FeetYawRateUpdate(const Vec3& gyro_B_radps, const LegReadings& legs, const std::array<bool, kNumLimbs>& held);
  // Parked on the casters: h(x) = v_W (each axis a scalar linear update), measured as zero.
  void ParkedUpdate();
  void WriteState(double t_s, const ImuInput& imu);

  const LegKinematics& kinematics_;   // the model's
  double foot_radius_m_;
  FilterConfig config_;
  bool initialized_ = false;
  double t_prev_s_ = 0.0;
  ImuInput imu_prev_;
  LegReadings legs_prev_;
  std::array<bool, kNumLimbs> contact_{};
  BodyState state_;
};

}  // namespace alphred::estimate

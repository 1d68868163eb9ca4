// State estimators share one interface: fed every estimator tick with what the HAL gives.
#pragma once

#include <array>

#include "estimate/body_state.h"
#include "hal/robot_io.h"

namespace alphred {

// What an estimator sees each tick. The contact probabilities come from the controller's
// contact estimator (D 6.1's future work); a controller without one passes the switches
// (1 or 0).
struct EstimatorInput {
  const hal::SensorFrame* sensors = nullptr;
  const hal::GroundTruth* truth = nullptr;            // null on a real robot
  std::array<double, kNumLimbs> contact_probability{};
  // The behaviour holds the body still (SupportState::body_still: lying stopped on its casters):
  // its angular velocity is zero, so the gyro reads its own bias (a filter's zero-rate update).
  bool body_still = false;
  // The behaviour holds the body parked on its casters (SupportState::body_parked): its velocity
  // is zero within FilterConfig::parked_velocity_mps, also with no foot on the ground (the pads
  // holding a box lift the pair, the faced limb folds: nothing else bounds the velocity then).
  bool body_parked = false;
};

// Covariance of the body estimate's error (r, v, th): dr = r - r_hat (W, m), dv = v - v_hat
// (W, m/s), dth = Log(R_hat^T R) (B, rad), in that order.
using BodyCov = Eigen::Matrix<double, 9, 9>;

class StateEstimator {
 public:
  virtual ~StateEstimator() = default;
  virtual const char* name() const = 0;
  // Called at the estimator rate (D 2.3: 400 Hz). Never allocates, never throws.
  virtual void Update(const EstimatorInput& in) = 0;
  virtual const BodyState& state() const = 0;
  // A filter writes its body covariance and returns true; an estimator without one (ground
  // truth) returns false.
  virtual bool BodyCovariance(BodyCov* /*P*/) const { return false; }
  // The feet in contact stand where the caller knows their sphere centres are, at world height
  // feet_z_W_m (e.g. the ground they left before a phase in which no foot anchored the
  // filter, as on the belly casters): a filter whose height only leg kinematics anchors
  // (absolute position is unobservable for it, and it drifts while no foot holds it) moves
  // its body and every foot along z so that the mean height of the feet in contact is
  // feet_z_W_m, and returns true. The covariance and everything relative stay: the shift is
  // along the unobserved direction. false: nothing done (no filter, no foot in contact, a
  // non-finite height). Never allocates.
  virtual bool ReanchorHeight(double /*feet_z_W_m*/) { return false; }
};

// The normalised estimation error squared of the body estimate against the truth (p, q, v):
// e^T P^-1 e with e as in BodyCov. Chi-square with 9 degrees of freedom for a consistent
// filter. Returns NaN when P is not positive definite.
double BodyNees(const BodyState& estimate, const BodyCov& P, const Vec3& p_WB_m, const Quat& q_WB,
                const Vec3& v_WB_mps) noexcept;

// Passes the simulator's ground truth through (simulation only; refuses to run without it).
class GroundTruthEstimator final : public StateEstimator {
 public:
  const char* name() const override { return "ground_truth"; }
  void Update(const EstimatorInput& in) override;
  const BodyState& state() const override { return state_; }

 private:
  BodyState state_;
};

}  // namespace alphred

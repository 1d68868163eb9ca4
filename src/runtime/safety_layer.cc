#include "runtime/safety_layer.h"

#include <algorithm>
#include <cmath>

namespace alphred {
namespace {

bool Finite(const hal::JointCommand& c) {
  bool ok = c.tau_ff_nm.allFinite() && c.q_des_rad.allFinite() && c.qd_des_radps.allFinite() &&
            c.kp_nm_per_rad.allFinite() && c.kd_nms_per_rad.allFinite() && c.motor_torque_limit_nm.allFinite();
  for (double w : c.wing_des_rad) ok = ok && std::isfinite(w);
  for (double a : c.tool_des_rad) ok = ok && std::isfinite(a);
  return ok;
}

}  // namespace

const char* ToString(HalTripKind k) {
  switch (k) {
    case HalTripKind::kEstop: return "estop_damping";
    case HalTripKind::kCommandTimeout: return "command_timeout";
    case HalTripKind::kNonFiniteCommand: return "non_finite_command";
    case HalTripKind::kTilt: return "tilt";
    case HalTripKind::kEstimatorHeartbeat: return "estimator_heartbeat";
    case HalTripKind::kControllerHeartbeat: return "controller_heartbeat";
    case HalTripKind::kMpcHeartbeat: return "mpc_heartbeat";
    case HalTripKind::kEstimateStale: return "estimate_stale";
  }
  return "?";
}

const char* ToString(HalSafetyState s) {
  switch (s) {
    case HalSafetyState::kNominal: return "nominal";
    case HalSafetyState::kEstop: return "estop";
    case HalSafetyState::kDamping: return "damping";
    case HalSafetyState::kSitting: return "sitting";
    case HalSafetyState::kSat: return "sat";
  }
  return "?";
}

bool SafetyLayer::Watch::Stale(std::uint64_t v, double t, double timeout_s) {
  if (!seen || v != value) {
    if (v == 0) return false;   // not started yet: watched from its first beat on
    seen = true;
    value = v;
    changed_s = t;
    return false;
  }
  return t - changed_s > timeout_s;
}

HalSafetyState SafetyLayer::state() const {
  if (latched_) {
    if (sit_start_s_ < 0.0) return HalSafetyState::kDamping;
    return inner_.sensors().t_s >= sit_start_s_ + sit_duration_s_ ? HalSafetyState::kSat : HalSafetyState::kSitting;
  }
  return estop_ ? HalSafetyState::kEstop : HalSafetyState::kNominal;
}

void SafetyLayer::Trip(HalTripKind kind) {
  if (trip_count_ < kMaxTrips) trips_[trip_count_] = HalTrip{inner_.sensors().t_s, kind};
  ++trip_count_;
}

void SafetyLayer::Latch(HalTripKind kind) {
  if (latched_) return;   // the first cause is the one named; the rest follow from it
  Trip(kind);
  latched_ = true;
  latched_s_ = inner_.sensors().t_s;
}

void SafetyLayer::EngageEstop(bool latched) {
  if (latched && !estop_) Trip(HalTripKind::kEstop);
  estop_ = latched;
}

void SafetyLayer::Reset() {
  latched_ = false;
  latched_s_ = sit_start_s_ = -1.0;
  estimator_ = controller_ = Watch{};   // watched again from their next beat
  any_command_ = false;
}

void SafetyLayer::Pass(const hal::JointCommand& c) {
  passed_ = c;
  inner_.Write(c);
}

void SafetyLayer::WriteSafe() {
  const hal::SensorFrame& s = inner_.sensors();
  safe_.mode = hal::CommandMode::kPositionPd;
  safe_.tau_ff_nm.setZero();
  safe_.kd_nms_per_rad.setConstant(config_.damping_kd);
  for (double& w : safe_.wing_des_rad) w = 0.0;
  // A trip must not drop what the robot carries: the magnet and the tools keep the last good
  // command's setting (a non-finite command never becomes one, Write()).
  safe_.magnet_on = good_magnet_on_;
  safe_.tool_des_rad = good_tool_des_rad_;
  safe_.motor_torque_limit_nm = hal::JointCommand{}.motor_torque_limit_nm;
  const bool sit = latched_ && config_.safe_sit && !estop_;
  if (sit && sit_start_s_ < 0.0 && s.t_s >= latched_s_ + config_.damping_s) {
    sit_start_s_ = s.t_s;
    sit_from_q_rad_ = s.q_rad;
    const double span = (config_.sit_q_rad - sit_from_q_rad_).cwiseAbs().maxCoeff();
    // smoothstep's peak speed is 1.5 x its mean: span / T * 1.5 <= sit_speed
    sit_duration_s_ = std::max(config_.sit_min_s, 1.5 * span / config_.sit_speed_radps);
  }
  if (!sit || sit_start_s_ < 0.0) {   // damping
    safe_.q_des_rad = s.q_rad;
    safe_.qd_des_radps.setZero();
    safe_.kp_nm_per_rad.setZero();
  } else {                            // the sit: smoothstep from where the joints were to the sit pose
    const double u = std::clamp((s.t_s - sit_start_s_) / sit_duration_s_, 0.0, 1.0);
    const double a = u * u * (3.0 - 2.0 * u);
    const double da = u < 1.0 ? 6.0 * u * (1.0 - u) / sit_duration_s_ : 0.0;
    const JointVector span = config_.sit_q_rad - sit_from_q_rad_;
    safe_.q_des_rad = sit_from_q_rad_ + a * span;
    safe_.qd_des_radps = da * span;
    safe_.kp_nm_per_rad.setConstant(config_.sit_kp);
  }
  Pass(safe_);
}

void SafetyLayer::Write(const hal::JointCommand& command) {
  last_command_s_ = inner_.sensors().t_s;
  any_command_ = true;
  if (!Finite(command)) {
    ++non_finite_;
    Latch(HalTripKind::kNonFiniteCommand);
  } else {
    good_magnet_on_ = command.magnet_on;
    good_tool_des_rad_ = command.tool_des_rad;
  }
  if (damping()) WriteSafe();
  else Pass(command);
}

void SafetyLayer::CheckHeartbeats(double t) {
  if (!beats_) return;
  if (estimator_.Stale(beats_->estimator, t, config_.estimator_timeout_s)) Latch(HalTripKind::kEstimatorHeartbeat);
  else if (controller_.Stale(beats_->controller, t, config_.controller_timeout_s)) Latch(HalTripKind::kControllerHeartbeat);
  else if (beats_->mpc_waiting_since_s >= 0.0 && t - beats_->mpc_waiting_since_s > config_.mpc_timeout_s)
    Latch(HalTripKind::kMpcHeartbeat);
}

void SafetyLayer::Step() {
  const double t = inner_.sensors().t_s;
  if (!latched_) CheckHeartbeats(t);
  if (!latched_ && any_command_ && t - last_command_s_ > config_.command_timeout_s) Latch(HalTripKind::kCommandTimeout);
  if (!latched_ && estimate_ && estimate_->valid && t - estimate_->t_s > config_.estimate_age_s)
    Latch(HalTripKind::kEstimateStale);
  if (!latched_ && estimate_ && estimate_->valid) {
    const Mat3 R = estimate_->q_WB.toRotationMatrix();
    // |roll|, |pitch| > max  <=>  the body z axis leans past the cone; ZYX angles as the log's
    const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
    const double roll = std::atan2(R(2, 1), R(2, 2));
    if (std::abs(roll) > config_.max_tilt_rad || std::abs(pitch) > config_.max_tilt_rad) Latch(HalTripKind::kTilt);
  }
  if (damping()) WriteSafe();   // every tick: q_des follows the measured q, or the sit's path
  inner_.Step();
}

}  // namespace alphred

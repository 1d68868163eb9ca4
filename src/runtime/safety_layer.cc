#include "runtime/safety_layer.h"

#include <algorithm>
#include <cmath>

namespace alphred {
namespace {

bool Finite(const hal::JointCommand& c) {
  return c.tau_ff_nm.allFinite() && c.q_des_rad.allFinite() && c.qd_des_radps.allFinite() && c.kp_nm_per_rad.allFinite() &&
         c.kd_nms_per_rad.allFinite();
}

}  // namespace

const char* ToString(HalTripKind k) {
  switch (k) {
    case HalTripKind::kEstop: return "estop_damping";
    case HalTripKind::kCommandTimeout: return "command_timeout";
    case HalTripKind::kNonFiniteCommand: return "non_finite_command";
    case HalTripKind::kTilt: return "tilt";
  }
  return "?";
}

void SafetyLayer::Trip(HalTripKind kind) {
  if (trip_count_ < kMaxTrips) trips_[trip_count_] = HalTrip{inner_.sensors().t_s, kind};
  ++trip_count_;
}

void SafetyLayer::EngageEstop(bool latched) {
  if (latched && !estop_) Trip(HalTripKind::kEstop);
  estop_ = latched;
}

void SafetyLayer::WriteDamping() {
  damping_.mode = hal::CommandMode::kPositionPd;
  damping_.tau_ff_nm.setZero();
  damping_.q_des_rad = inner_.sensors().q_rad;
  damping_.qd_des_radps.setZero();
  damping_.kp_nm_per_rad.setZero();
  damping_.kd_nms_per_rad.setConstant(config_.damping_kd);
  for (double& w : damping_.wing_des_rad) w = 0.0;
  inner_.Write(damping_);
}

void SafetyLayer::Write(const hal::JointCommand& command) {
  last_command_s_ = inner_.sensors().t_s;
  any_command_ = true;
  if (!Finite(command)) {
    ++non_finite_;
    if (!latched_) Trip(HalTripKind::kNonFiniteCommand);
    latched_ = true;
  }
  if (damping()) WriteDamping();
  else inner_.Write(command);
}

void SafetyLayer::Step() {
  const double t = inner_.sensors().t_s;
  if (!latched_) {
    if (any_command_ && t - last_command_s_ > config_.command_timeout_s) {
      Trip(HalTripKind::kCommandTimeout);
      latched_ = true;
    } else if (estimate_ && estimate_->valid) {
      const Mat3 R = estimate_->q_WB.toRotationMatrix();
      // |roll|, |pitch| > max  <=>  the body z axis leans past the cone; ZYX angles as the log's
      const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
      const double roll = std::atan2(R(2, 1), R(2, 2));
      if (std::abs(roll) > config_.max_tilt_rad || std::abs(pitch) > config_.max_tilt_rad) {
        Trip(HalTripKind::kTilt);
        latched_ = true;
      }
    }
  }
  if (damping()) WriteDamping();   // every tick: q_des follows the measured q
  inner_.Step();
}

}  // namespace alphred

#include "teleop/teleop_safety.h"

#include <algorithm>
#include <cmath>

#include "gait/gait_schedule.h"

namespace alphred::teleop {
namespace {

double Clamp(float v, double limit) {
  if (!std::isfinite(v)) return 0.0;
  return std::clamp(static_cast<double>(v), -limit, limit);
}

}  // namespace

const char* ToString(TripKind k) {
  switch (k) {
    case TripKind::kTeleopLate: return "teleop_late";
    case TripKind::kTeleopTimeout: return "teleop_timeout";
    case TripKind::kDeadmanReleased: return "deadman_released";
    case TripKind::kEstop: return "estop";
    case TripKind::kEstopReset: return "estop_reset";
    case TripKind::kOperatorLost: return "operator_lost";
  }
  return "?";
}

void TeleopSafety::Trip(double t_s, TripKind kind) {
  if (trip_count_ < kMaxTrips) trips_[trip_count_] = SafetyTrip{t_s, kind, state_};
  ++trip_count_;
}

const ControlCommand& TeleopSafety::Update(double now_s, double t_s, const TeleopInput& in) {
  command_.mode.requested = false;
  command_.gait.requested = false;
  command_.task.kind = TaskKind::kNone;
  const TeleopFrame& f = in.frame;
  const bool fresh = in.connection != 0 && in.has_frame &&
                     (!seen_frame_ || in.connection != last_connection_ || f.sequence != last_sequence_);
  if (fresh) {
    seen_frame_ = true;
    last_connection_ = in.connection;
    last_sequence_ = f.sequence;
    if (f.estop()) {
      if (!estop_) {
        estop_ = true;
        Trip(t_s, TripKind::kEstop);
      }
    } else if (estop_ && f.reset() && !f.deadman()) {
      estop_ = false;
      Trip(t_s, TripKind::kEstopReset);
    }
  }

  TeleopState next = TeleopState::kActive;
  const double age_s = now_s - in.rx_s;
  if (estop_) next = TeleopState::kEstop;
  else if (in.connection == 0 || !in.has_frame) next = TeleopState::kNoClient;
  else if (!(age_s <= limits_.stop_after_s)) next = TeleopState::kTimedOut;   // NaN ages stop too
  else if (!f.deadman()) next = TeleopState::kStopped;
  else if (age_s > limits_.late_s()) next = TeleopState::kRamping;

  if (next != state_) {
    if (next == TeleopState::kRamping) Trip(t_s, TripKind::kTeleopLate);
    else if (next == TeleopState::kTimedOut) Trip(t_s, TripKind::kTeleopTimeout);
    else if (next == TeleopState::kStopped) Trip(t_s, TripKind::kDeadmanReleased);
    else if (next == TeleopState::kNoClient && state_ != TeleopState::kEstop) Trip(t_s, TripKind::kOperatorLost);
    state_ = next;
  }

  double scale = 0.0;
  if (state_ == TeleopState::kActive) scale = 1.0;
  else if (state_ == TeleopState::kRamping)
    scale = std::clamp((limits_.stop_after_s - age_s) / (limits_.stop_after_s - limits_.late_s()), 0.0, 1.0);
  command_.velocity.vx_mps = scale * Clamp(f.vx_mps, limits_.vx_max_mps);
  command_.velocity.vy_mps = scale * Clamp(f.vy_mps, limits_.vy_max_mps);
  command_.velocity.yaw_rate_radps = scale * Clamp(f.yaw_rate_radps, limits_.yaw_rate_max_radps);

  if (fresh && state_ == TeleopState::kActive) {
    if (f.gait != 0 && f.gait != last_gait_) {
      command_.gait.requested = true;
      command_.gait.gait = static_cast<GaitType>(f.gait - 1);
      command_.gait.stance_s = gait_timing_.stance_s;
      command_.gait.swing_s = gait_timing_.swing_s;
      ++requests_;
    }
    if (f.mode != 0 && f.mode != last_mode_) {
      command_.mode.requested = true;
      command_.mode.mode = static_cast<LocomotionMode>(f.mode - 1);
      ++requests_;
    }
    if (f.task != 0 && f.task != last_task_) {
      command_.task = TaskRequest{};
      command_.task.kind = static_cast<TaskKind>(f.task);
      ++requests_;
    }
    last_gait_ = f.gait != 0 ? f.gait : last_gait_;
    last_mode_ = f.mode != 0 ? f.mode : last_mode_;
    last_task_ = f.task;
    if (f.planner != 0) last_planner_ = f.planner;
  }
  return command_;
}

}  // namespace alphred::teleop

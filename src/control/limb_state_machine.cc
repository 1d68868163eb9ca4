#include "control/limb_state_machine.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace alphred {
namespace {

// Debounce comparisons tolerate the rounding of t = k dt.
constexpr double kTimeEps = 1e-9;

}  // namespace

const char* ToString(LimbState state) {
  switch (state) {
    case LimbState::kStance: return "stance";
    case LimbState::kSwing: return "swing";
    case LimbState::kTouchdown: return "touchdown";
    case LimbState::kEarlyTouchdown: return "early_touchdown";
    case LimbState::kLateTouchdown: return "late_touchdown";
    case LimbState::kLiftoff: return "liftoff";
    case LimbState::kEarlyLiftoff: return "early_liftoff";
  }
  FailCheck("valid LimbState", __FILE__, __LINE__, std::to_string(static_cast<int>(state)));
}

const char* ShortName(LimbState state) {
  switch (state) {
    case LimbState::kStance: return "ST";
    case LimbState::kSwing: return "SW";
    case LimbState::kTouchdown: return "TD";
    case LimbState::kEarlyTouchdown: return "ETD";
    case LimbState::kLateTouchdown: return "LTD";
    case LimbState::kLiftoff: return "LO";
    case LimbState::kEarlyLiftoff: return "ELO";
  }
  FailCheck("valid LimbState", __FILE__, __LINE__, std::to_string(static_cast<int>(state)));
}

LimbStateMachine::LimbStateMachine(const LimbStateMachineConfig& config) : config_(config) {
  swing_.step_height_m = config_.step_height_m;
}

void LimbStateMachine::Reset(LimbState state, double t_s, const Vec3& p_WF_m, double swing_duration_s) {
  LimbInput in;
  in.t_s = t_s;
  in.p_WF_m = p_WF_m;
  in.foothold_W_m = p_WF_m;
  in.time_to_touchdown_s = swing_duration_s;
  in.desired_contact = state != LimbState::kLiftoff && state != LimbState::kSwing;
  in.contact = in.desired_contact;
  last_contact_ = in.contact;
  reading_since_s_ = t_s;
  // Every state's latched quantities start at this foot position.
  out_.p_touchdown_W_m = p_WF_m;
  swing_.p_initial_m = swing_.p_final_m = p_WF_m;
  swing_.duration_s = std::max(swing_duration_s, config_.min_swing_s);
  swing_start_s_ = t_s;
  Enter(state, in);
  had_contact_ = false;   // a reset stance has not yet seen its switch
  t_landed_s_ = t_s;
  FillTarget(in);
}

void LimbStateMachine::Enter(LimbState next, const LimbInput& in) {
  const LimbState previous = out_.state;
  out_.state = next;
  t_enter_s_ = in.t_s;
  p_enter_W_m_ = in.p_WF_m;
  switch (next) {
    case LimbState::kLiftoff: {
      swing_start_s_ = in.t_s;
      swing_.p_initial_m = in.p_WF_m;
      swing_.p_final_m = in.foothold_W_m;
      const double T = in.time_to_touchdown_s;
      swing_.duration_s = std::isfinite(T) ? std::max(T, config_.min_swing_s) : config_.min_swing_s;
      break;
    }
    case LimbState::kTouchdown:
      out_.p_touchdown_W_m = in.p_WF_m;
      break;
    case LimbState::kStance:
    case LimbState::kEarlyTouchdown:
      had_contact_ = in.contact;
      // ETD -> ST is the same contact: its landing time stays.
      if (previous != LimbState::kEarlyTouchdown) t_landed_s_ = in.t_s;
      break;
    default:
      break;
  }
  out_.stance_owned = next == LimbState::kStance || next == LimbState::kEarlyTouchdown;
  out_.low_impedance = next == LimbState::kTouchdown;
}

bool LimbStateMachine::SpeedTrips(const LimbInput& in) const {
  const double ref = std::max(in.desired_speed_mps, config_.early_liftoff_min_speed_mps);
  return in.v_WF_mps.norm() > config_.early_liftoff_speed_ratio * ref;
}

bool LimbStateMachine::Dropping(const LimbInput& in) const {
  return in.v_WF_mps.z() < -config_.drop_speed_mps;
}

LimbState LimbStateMachine::Next(const LimbInput& in) {
  const bool des = in.desired_contact;
  const bool sw = in.contact;
  const double steady_s = in.t_s - reading_since_s_ + kTimeEps;
  const bool lost = !sw && steady_s >= config_.contact_loss_debounce_s;
  // A lost contact that was never established (see the header): reach down again.
  const bool bounced = !had_contact_ || in.t_s - t_landed_s_ + kTimeEps < config_.bounce_window_s;
  switch (out_.state) {
    case LimbState::kStance:
      if (!des) return LimbState::kLiftoff;                 // s2, s4
      // s3 is an early liftoff only if the foot was on the ground in this stance; a stance
      // that never saw its switch (a robot started or set down in the air) reaches down.
      if (lost) return bounced || Dropping(in) ? LimbState::kLateTouchdown : LimbState::kEarlyLiftoff;
      if (SpeedTrips(in)) {   // slip
        if (Dropping(in)) return LimbState::kLateTouchdown;
        if (in.slip_liftoff_allowed) return LimbState::kEarlyLiftoff;
      }
      return LimbState::kStance;
    case LimbState::kEarlyTouchdown:
      if (des && sw) return LimbState::kStance;             // s1
      if (des && lost) return bounced ? LimbState::kLateTouchdown : LimbState::kEarlyLiftoff;   // s3
      if (!des && lost) return LimbState::kSwing;           // s4
      return LimbState::kEarlyTouchdown;
    case LimbState::kLiftoff:
      if (des) return sw ? LimbState::kTouchdown : LimbState::kLateTouchdown;   // s1 / s3
      if (out_.swing_phase + kTimeEps >= config_.early_touchdown_min_phase) return LimbState::kSwing;
      return LimbState::kLiftoff;                           // s2: push through, s4
    case LimbState::kSwing:
      if (sw) return LimbState::kTouchdown;                 // s1, s2
      if (des) return LimbState::kLateTouchdown;            // s3
      return LimbState::kSwing;                             // s4
    case LimbState::kTouchdown:
      if (steady_s < config_.touchdown_debounce_s) return LimbState::kTouchdown;
      if (!sw) return LimbState::kSwing;
      return des ? LimbState::kStance : LimbState::kEarlyTouchdown;
    case LimbState::kLateTouchdown:
      if (!des) return LimbState::kLiftoff;                 // s2, s4
      if (sw) return LimbState::kTouchdown;                 // s1
      return LimbState::kLateTouchdown;                     // s3
    case LimbState::kEarlyLiftoff:
      return des ? LimbState::kEarlyLiftoff : LimbState::kLiftoff;
  }
  return out_.state;
}

const LimbOutput& LimbStateMachine::Update(const LimbInput& in) {
  if (in.contact != last_contact_) {
    last_contact_ = in.contact;
    reading_since_s_ = in.t_s;
  }
  if (in.contact && (out_.state == LimbState::kStance || out_.state == LimbState::kEarlyTouchdown))
    had_contact_ = true;
  if (out_.state == LimbState::kLiftoff || out_.state == LimbState::kSwing) {
    out_.swing_phase = std::clamp((in.t_s - swing_start_s_) / swing_.duration_s, 0.0, 1.0);
  }
  const LimbState next = Next(in);
  if (next != out_.state) Enter(next, in);
  FillTarget(in);
  return out_;
}

void LimbStateMachine::FillTarget(const LimbInput& in) {
  SwingSample& t = out_.target_W;
  t.v_mps.setZero();
  t.a_mps2.setZero();
  switch (out_.state) {
    case LimbState::kLiftoff:
    case LimbState::kSwing:
      swing_.p_final_m = in.foothold_W_m;
      out_.swing_phase = std::clamp((in.t_s - swing_start_s_) / swing_.duration_s, 0.0, 1.0);
      t = swing_.Evaluate(in.t_s - swing_start_s_);
      break;
    case LimbState::kTouchdown:
    case LimbState::kStance:
    case LimbState::kEarlyTouchdown:
      // D 4.3.5: hold 1.5 cm into the ground below the touchdown point.
      t.p_m = out_.p_touchdown_W_m - Vec3(0.0, 0.0, config_.hold_depth_m);
      break;
    case LimbState::kLateTouchdown: {
      const double travel = config_.late_touchdown_speed_mps * (in.t_s - t_enter_s_);
      const bool descending = travel < config_.late_touchdown_max_depth_m;
      t.p_m = p_enter_W_m_ - Vec3(0.0, 0.0, std::min(travel, config_.late_touchdown_max_depth_m));
      if (descending) t.v_mps.z() = -config_.late_touchdown_speed_mps;
      break;
    }
    case LimbState::kEarlyLiftoff:
      t.p_m = p_enter_W_m_;
      break;
  }
}

}  // namespace alphred

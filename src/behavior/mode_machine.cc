#include "behavior/mode_machine.h"

#include <algorithm>
#include <cmath>

#include "behavior/dynamic_mode.h"
#include "core/check.h"

namespace alphred {
namespace {

int ModeIndex(MachineState s) { return static_cast<int>(s) - 1; }   // LocomotionMode's order, lying before it

}  // namespace

const char* ToString(MachineState s) {
  switch (s) {
    case MachineState::kLying: return "lying";
    case MachineState::kOmni: return "omni";
    case MachineState::kDynamic: return "dynamic";
    case MachineState::kCaster: return "caster";
    case MachineState::kTripod: return "tripod";
    case MachineState::kBiped: return "biped";
    case MachineState::kPronk: return "pronk";
  }
  return "omni";
}

MachineState StateOf(LocomotionMode m) { return static_cast<MachineState>(static_cast<int>(m) + 1); }

ModeMachine::ModeMachine(ModeSet modes, Behavior* behavior, const ControllerContext& context,
                         const ModeMachineStart& start, const ModeMachineConfig& config)
    : modes_(std::move(modes)), behavior_(behavior), config_(config), state_(start.state) {
  ALPHRED_CHECK(modes_.omni != nullptr, "the mode machine needs omni's controller");
  ALPHRED_CHECK(behavior_ != nullptr, "the mode machine needs the behaviour layer");
  const std::size_t capacity = std::clamp<std::size_t>(start.capacity, 4, kMaxModeRecords);
  timeline_.assign(capacity, ModeInterval{});
  transitions_.assign(capacity, TransitionRecord{});
  modes_.omni->Configure(context);
  if (modes_.rise) modes_.rise->Configure(context);
  for (auto& m : modes_.modes)
    if (m) m->Configure(context);
  if (state_ != MachineState::kLying && state_ != MachineState::kOmni)
    ALPHRED_CHECK(Mode(state_) != nullptr, "the start mode is in this build (mode_factory.h checks)");
  current_ = modes_.omni.get();
  dynamic_ = dynamic_cast<const DynamicMode*>(modes_.modes[static_cast<int>(LocomotionMode::kDynamic)].get());
}

const Controller& ModeMachine::commanding() const {
  if (dynamic_ != nullptr && current_ == dynamic_) return dynamic_->commanding();
  return *current_;
}

ModeBehavior* ModeMachine::Mode(MachineState s) const {
  const int i = ModeIndex(s);
  return i >= 1 && i < kNumLocomotionModes ? modes_.modes[i].get() : nullptr;
}

void ModeMachine::Enter(MachineState s, double t_s) {
  if (timeline_count_ > 0) timeline_[timeline_count_ - 1].t_exit_s = t_s;
  state_ = s;
  if (s == MachineState::kOmni) t_omni_s_ = t_s;
  if (timeline_count_ >= static_cast<int>(timeline_.size())) {
    ++dropped_;
    return;
  }
  timeline_[timeline_count_++] = ModeInterval{s, t_s, std::numeric_limits<double>::quiet_NaN()};
}

int ModeMachine::Open(MachineState from, MachineState to, double t_s) {
  if (transition_count_ >= static_cast<int>(transitions_.size())) {
    ++dropped_;
    open_ = -1;
    return -1;
  }
  TransitionRecord& r = transitions_[transition_count_];
  r = TransitionRecord{};
  r.from = from;
  r.to = to;
  r.t_start_s = t_s;
  open_ = transition_count_++;
  return open_;
}

void ModeMachine::Close(bool ok, const char* reason, double t_s) {
  if (open_ < 0) return;
  TransitionRecord& r = transitions_[open_];
  r.t_end_s = t_s;
  r.ok = ok;
  r.reason = reason;
  open_ = -1;
}

void ModeMachine::Refuse(MachineState to, double t_start_s, double t_s, const char* reason) {
  if (Open(state_, to, t_start_s) < 0) return;
  Close(false, reason, t_s);
}

void ModeMachine::StopGait(double t_s) {
  const GaitSchedule& s = behavior_->schedule();
  if (s.gait() == GaitType::kStand) return;
  resume_ = GaitRequest{true, s.gait(), s.stance_s(), s.swing_s()};   // for a refusal in omni
  behavior_->RestartGait(GaitType::kStand, 0.0, 0.0, t_s);
}

bool ModeMachine::AtRest(const ControlInput& in) const {
  return in.state->v_WB_mps.norm() < config_.rest_speed_mps && in.state->w_B_radps.norm() < config_.rest_yaw_rate_radps;
}

void ModeMachine::ActivateHub(const ControlInput& in) {
  current_ = modes_.omni.get();
  if (!current_->active()) current_->Activate(in);
}

bool ModeMachine::CanLeaveOmni(const MachineInput& in, const char** why) const {
  const ControlInput& c = in.control;
  if (!in.estimator_settled) {
    *why = "the state estimator is not settled";
    return false;
  }
  for (int i = 0; i < kNumLimbs; ++i) {
    if (!c.contacts->contact[i]) {
      *why = "not all four feet are on the ground";
      return false;
    }
  }
  if (!AtRest(c)) {
    *why = "the body is not at rest";
    return false;
  }
  if (c.t_s - t_omni_s_ < config_.settle_s) {
    *why = "settling in omni";
    return false;
  }
  return true;
}

void ModeMachine::TakeRequests(const MachineInput& in) {
  const ControlCommand& cmd = in.control.command;
  const double t = in.control.t_s;
  if (cmd.mode.requested) {
    const MachineState target = StateOf(cmd.mode.mode);
    if (safe_) {
      Refuse(target, t, t, "in a safe stand after a failed transition");
      return;
    }
    if (target != MachineState::kOmni && Mode(target) == nullptr) {   // the loader refuses these
      Refuse(target, t, t, "mode not available in this build");
      return;
    }
    has_goal_ = target != state_ || open_ >= 0 || rising_;
    goal_ = target;
    t_goal_s_ = t;
    gait_pending_ = cmd.gait.requested;
    gait_ = cmd.gait;
    if (!has_goal_ && gait_pending_) {   // already there: the gait changes now
      const bool on_schedule = state_ == MachineState::kOmni || (mode_ && modes_.on_schedule[ModeIndex(state_)]);
      if (on_schedule) behavior_->RestartGait(gait_.gait, gait_.stance_s, gait_.swing_s, t + config_.gait_lead_s);
      gait_pending_ = false;
    }
    if (has_goal_) StopGait(t);
    return;
  }
  if (cmd.gait.requested) {
    if (has_goal_ || open_ >= 0 || rising_) {   // for the mode on the way
      gait_pending_ = true;
      gait_ = cmd.gait;
      return;
    }
    const bool on_schedule = state_ == MachineState::kOmni ||
                             (mode_ && modes_.on_schedule[ModeIndex(state_)] && mode_->progress().phase == ModePhase::kActive);
    if (on_schedule) behavior_->RestartGait(cmd.gait.gait, cmd.gait.stance_s, cmd.gait.swing_s, t + config_.gait_lead_s);
  }
}

ControlStatus ModeMachine::Update(const MachineInput& in, hal::JointCommand& out) {
  const double t = in.control.t_s;
  ControlInput c = in.control;
  if (!activated_) {   // the start state takes the robot over
    activated_ = true;
    Enter(state_, t);
    if (state_ == MachineState::kLying) {
      rising_ = true;
      t_rise_s_ = t;
      Open(MachineState::kLying, MachineState::kOmni, t);
      if (ModeBehavior* caster = Mode(MachineState::kCaster)) {   // lying is sitting on the casters
        caster->ActivateInMode(c);
        caster->RequestExit();
        mode_ = caster;
        current_ = caster;
      } else {
        current_ = modes_.rise ? modes_.rise.get() : modes_.omni.get();
        current_->Activate(c);
      }
    } else if (state_ == MachineState::kOmni) {
      ActivateHub(c);
    } else {
      mode_ = Mode(state_);
      mode_->ActivateInMode(c);
      current_ = mode_;
    }
  }
  TakeRequests(in);

  if (mode_ != nullptr) {
    const ModeProgress p = mode_->progress();
    if (p.legs_anchor_height && !anchoring_) {
      ++height_anchor_requests_;
      height_anchor_z_W_m_ = p.anchor_feet_z_W_m;
    }
    anchoring_ = p.legs_anchor_height;
    if (open_ >= 0 && std::isfinite(p.support_margin_m)) {
      double& m = transitions_[open_].min_support_margin_m;
      if (std::isnan(m) || p.support_margin_m < m) m = p.support_margin_m;
    }
    switch (p.phase) {
      case ModePhase::kActive:
        if (open_ >= 0 && transitions_[open_].to == state_) {   // the entry is complete
          Close(true, "", t);
          if (goal_ == state_) has_goal_ = false;
          if (gait_pending_ && modes_.on_schedule[ModeIndex(state_)]) {
            behavior_->RestartGait(gait_.gait, gait_.stance_s, gait_.swing_s, t + config_.gait_lead_s);
            gait_pending_ = false;
          }
        }
        if (has_goal_ && goal_ != state_ && !safe_ && open_ < 0) {   // leave for omni
          StopGait(t);
          mode_->RequestExit();
          Open(state_, MachineState::kOmni, t);
        }
        break;
      case ModePhase::kDone:
        if (!safe_) {
          Close(true, "", t);
          mode_->Deactivate();
          mode_ = nullptr;
          rising_ = false;
          ActivateHub(c);
          Enter(MachineState::kOmni, t);
          t_goal_s_ = t;   // a goal beyond omni waits from here
          if (goal_ == MachineState::kOmni) has_goal_ = false;
        }
        break;
      case ModePhase::kFailed:
        if (!safe_) {
          if (open_ < 0) Open(state_, MachineState::kOmni, t);   // a failure while performing
          Close(false, p.reason, t);
          has_goal_ = false;
          gait_pending_ = false;
          rising_ = false;
          if (last_status_ == ControlStatus::kSafeStand) {
            safe_ = true;   // the mode holds its own safe stand
          } else {          // the mode is back in omni's stance
            mode_->Deactivate();
            mode_ = nullptr;
            ActivateHub(c);
            Enter(MachineState::kOmni, t);
          }
        }
        break;
      case ModePhase::kEntering:
      case ModePhase::kExiting: break;
    }
  } else if (rising_) {   // the stand-up from the casters
    bool down = true;
    for (int i = 0; i < kNumLimbs; ++i) down = down && c.contacts->contact[i];
    if (t - t_rise_s_ >= config_.rise_time_s + config_.rise_settle_s && down && AtRest(c)) {
      Close(true, "", t);
      rising_ = false;
      if (current_ != modes_.omni.get()) current_->Deactivate();   // the hub itself rose: it carries on
      ActivateHub(c);
      Enter(MachineState::kOmni, t);
      t_goal_s_ = t;
      if (goal_ == MachineState::kOmni) has_goal_ = false;
    }
  } else if (has_goal_) {   // in omni, on the way to the goal
    if (goal_ == MachineState::kOmni) {
      has_goal_ = false;
    } else {
      ModeBehavior* target = Mode(goal_);
      const char* why = "";
      if (CanLeaveOmni(in, &why) && target->CanEnter(c, &why)) {
        modes_.omni->Deactivate();
        resume_.requested = false;
        Open(MachineState::kOmni, goal_, t);
        target->Activate(c);
        mode_ = target;
        current_ = target;
        Enter(goal_, t);
      } else if (t - t_goal_s_ > config_.request_timeout_s) {
        Refuse(goal_, t_goal_s_, t, why);
        has_goal_ = false;
        gait_pending_ = false;
        // Refused in omni: the gait it was walking before the request comes back.
        if (resume_.requested) behavior_->RestartGait(resume_.gait, resume_.stance_s, resume_.swing_s, t + config_.gait_lead_s);
        resume_.requested = false;
      }
    }
    if (!has_goal_ && gait_pending_ && mode_ == nullptr) {   // arrived in omni with a gait for it
      behavior_->RestartGait(gait_.gait, gait_.stance_s, gait_.swing_s, t + config_.gait_lead_s);
      gait_pending_ = false;
    }
  }

  if (mode_ == nullptr) anchoring_ = false;

  // On the way somewhere the user's velocity waits: transitions are made at rest.
  if (has_goal_ || open_ >= 0 || rising_) c.command.velocity = VelocityCommand{};
  // On the hub, the user's velocity within what omni's stance can do: a refused request
  // leaves the robot standing in omni, and a stand cannot travel (omni_velocity_limit.h).
  if (mode_ == nullptr && !rising_) {
    const bool stepping = behavior_->schedule().gait() != GaitType::kStand;
    c.command.velocity = LimitToOmni(c.command.velocity, stepping, config_.omni_limit);
  }
  if (!current_->active()) current_->Activate(c);
  last_status_ = current_->Update(c, out);
  return last_status_;
}

void ModeMachine::Expect(double t_s, ContactExpectation* out) const {
  if (mode_ != nullptr && !(modes_.on_schedule[ModeIndex(state_)] && mode_->progress().phase == ModePhase::kActive)) {
    mode_->Expect(t_s, out);
    return;
  }
  behavior_->Expect(t_s, out);
}

void ModeMachine::Report(double t_end_s, std::vector<ModeInterval>* timeline,
                         std::vector<TransitionRecord>* transitions) const {
  timeline->assign(timeline_.begin(), timeline_.begin() + timeline_count_);
  if (!timeline->empty() && std::isnan(timeline->back().t_exit_s)) timeline->back().t_exit_s = t_end_s;
  transitions->assign(transitions_.begin(), transitions_.begin() + transition_count_);
  for (TransitionRecord& r : *transitions) {
    if (!std::isnan(r.t_end_s)) continue;
    r.t_end_s = t_end_s;
    r.ok = false;
    r.reason = "not completed by the end of the run";
  }
  if (has_goal_ && open_ < 0 && mode_ == nullptr && !rising_) {
    TransitionRecord r;
    r.from = state_;
    r.to = goal_;
    r.t_start_s = t_goal_s_;
    r.t_end_s = t_end_s;
    r.reason = "the run ended before its preconditions held";
    transitions->push_back(r);
  }
}

}  // namespace alphred

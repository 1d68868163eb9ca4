// TeleopTimelineSource: an operator in lockstep, for the teleop faults of `alphred run` and
// the tests (faults: drop stream: teleop | kill process: teleop; runtime/faults.h). The
// scenario's `commands:` are sent as a client would send them, one frame every 25 ms of
// simulated time with the deadman held, through the same TeleopSafety rules that `serve`
// applies to a real operator, aged on the simulated clock, so the rules act deterministically:
//   drop stream: teleop   no frame arrives for the fault's duration (late: ramp; 0.5 s: stop);
//   kill process: teleop  the client dies: its connection closes (operator lost: stop now).
// The timeline's mode / gait / task requests pass while the operator is active (as a frame's
// would). Poll allocates nothing.
#pragma once

#include "runtime/command_source.h"
#include "runtime/faults.h"
#include "runtime/scenario.h"
#include "teleop/teleop_safety.h"

namespace alphred::teleop {

class TeleopTimelineSource final : public CommandSource {
 public:
  explicit TeleopTimelineSource(const Scenario& s, const TeleopLimits& limits = {})
      : timeline_(s.commands, s.tasks),
        faults_(s.faults, 0.0),
        safety_(limits, TeleopGaitTiming{s.gait.stance_s, s.gait.swing_s}) {}

  const ControlCommand& Poll(double t_s) override {
    const ControlCommand& wanted = timeline_.Poll(t_s);
    if (faults_.Killed(FaultProcess::kTeleop, t_s)) {
      input_.connection = 0;   // the client's socket closed with it
    } else if (t_s >= next_send_s_ - 1e-12) {
      next_send_s_ += safety_.limits().period_s;
      if (!faults_.Stopped(FaultProcess::kTeleop, t_s) && !faults_.Dropped(FaultStream::kTeleop, t_s)) {
        TeleopFrame& f = input_.frame;
        ++f.sequence;
        f.vx_mps = static_cast<float>(wanted.velocity.vx_mps);
        f.vy_mps = static_cast<float>(wanted.velocity.vy_mps);
        f.yaw_rate_radps = static_cast<float>(wanted.velocity.yaw_rate_radps);
        f.flags = kFlagDeadman;
        input_.rx_s = t_s;
        input_.connection = 1;
        input_.has_frame = true;
      }
    }
    command_ = safety_.Update(t_s, t_s, input_);
    if (safety_.state() == TeleopState::kActive) {
      command_.mode = wanted.mode;
      command_.gait = wanted.gait;
      command_.task = wanted.task;
    }
    return command_;
  }
  const TeleopSafety& safety() const { return safety_; }

 private:
  ScenarioTimeline timeline_;
  FaultSchedule faults_;
  TeleopSafety safety_;
  TeleopInput input_;
  double next_send_s_ = 0.0;
  ControlCommand command_;
};

}  // namespace alphred::teleop

// TeleopCommandSource: the stack's CommandSource (runtime/command_source.h) when an operator
// drives it: the server's latest input through TeleopSafety, aged by the wall clock (not the
// stack's time, which may lag it). Poll allocates nothing and makes no system call.
#pragma once

#include "runtime/command_source.h"
#include "runtime/faults.h"
#include "teleop/monotonic_clock.h"
#include "teleop/teleop_safety.h"
#include "teleop/teleop_server.h"

namespace alphred::teleop {

class TeleopCommandSource final : public CommandSource {
 public:
  using Clock = double (*)();
  TeleopCommandSource(const TeleopInputReader& server, const TeleopLimits& limits, const TeleopGaitTiming& gait_timing = {},
                      Clock clock = &MonotonicSeconds)
      : server_(server), safety_(limits, gait_timing), clock_(clock) {}
  // The scenario's teleop faults (runtime/faults.h), on the stack's clock t_s: while frames
  // are dropped the previous input is kept (and ages); a killed teleop loop reads as no
  // operator. nullptr: none. `faults` must outlive the source.
  void InjectFaults(const FaultSchedule* faults) { faults_ = faults; }

  const ControlCommand& Poll(double t_s) override {
    if (faults_ && faults_->Killed(FaultProcess::kTeleop, t_s)) {
      input_.connection = 0;
    } else if (!faults_ || !(faults_->Stopped(FaultProcess::kTeleop, t_s) || faults_->Dropped(FaultStream::kTeleop, t_s))) {
      // kBusy (the server overwrote it 64 times in a row) or kEmpty: keep the previous input.
      server_.ReadInput(&input_);
    }
    return safety_.Update(clock_(), t_s, input_);
  }
  const TeleopSafety& safety() const { return safety_; }

 private:
  const TeleopInputReader& server_;
  TeleopSafety safety_;
  Clock clock_;
  const FaultSchedule* faults_ = nullptr;
  TeleopInput input_;
};

}  // namespace alphred::teleop

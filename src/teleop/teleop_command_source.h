// TeleopCommandSource: the stack's CommandSource (runtime/command_source.h) when an operator
// drives it: the server's latest input through TeleopSafety, aged by the wall clock (not the
// stack's time, which may lag it). Poll allocates nothing and makes no system call.
#pragma once

#include "runtime/command_source.h"
#include "teleop/monotonic_clock.h"
#include "teleop/teleop_safety.h"
#include "teleop/teleop_server.h"

namespace alphred::teleop {

class TeleopCommandSource final : public CommandSource {
 public:
  using Clock = double (*)();
  TeleopCommandSource(const TeleopServer& server, const TeleopLimits& limits, const TeleopGaitTiming& gait_timing = {},
                      Clock clock = &MonotonicSeconds)
      : server_(server), safety_(limits, gait_timing), clock_(clock) {}

  const ControlCommand& Poll(double t_s) override {
    // kBusy (the server overwrote it 64 times in a row) or kEmpty: keep the previous input.
    server_.input().Read(&input_);
    return safety_.Update(clock_(), t_s, input_);
  }
  const TeleopSafety& safety() const { return safety_; }

 private:
  const TeleopServer& server_;
  TeleopSafety safety_;
  Clock clock_;
  TeleopInput input_;
};

}  // namespace alphred::teleop

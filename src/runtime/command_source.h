// Where the stack's user commands come from: the scenario timeline here, teleop over TCP in
// the runtime issue. Poll(t) returns the command in force at simulated (or wall) time t;
// times passed are non-decreasing. No allocation, no throw.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "control/control_command.h"
#include "runtime/scenario.h"

namespace alphred {

class CommandSource {
 public:
  virtual ~CommandSource() = default;
  virtual const ControlCommand& Poll(double t_s) = 0;
};

// The scenario's `commands:`: piecewise constant, each entry held from its t until the next
// (an entry is due once t reaches its time within 1e-12 s). A mode or gait request is an
// edge: `requested` on the one Poll that makes its entry due, false after. The `tasks:` ride
// along: the latest due task is held in the command (TaskRequest::index tells a new one),
// and each is held at least kTaskHoldS before the next due one replaces it, so that a
// consumer running slower than the timeline (the 700 Hz controller on the 1 kHz clock) sees
// every task.
class ScenarioTimeline final : public CommandSource {
 public:
  static constexpr double kTaskHoldS = 0.01;

  explicit ScenarioTimeline(std::vector<Command> commands, std::vector<ScenarioTask> tasks = {})
      : commands_(std::move(commands)), tasks_(std::move(tasks)) {}
  const ControlCommand& Poll(double t_s) override {
    current_.mode.requested = false;
    current_.gait.requested = false;
    while (next_ < commands_.size() && commands_[next_].t_s <= t_s + 1e-12) {
      const Command& c = commands_[next_++];
      current_.velocity = {c.vx_mps, c.vy_mps, c.yaw_rate_radps};
      if (c.has_mode) current_.mode = ModeRequest{true, c.mode};
      if (c.has_gait)
        current_.gait = GaitRequest{true, c.gait.name, c.gait.stance_s, c.gait.swing_s};
    }
    if (next_task_ < tasks_.size() && tasks_[next_task_].t_s <= t_s + 1e-12 &&
        (next_task_ == 0 || t_s >= task_since_s_ + kTaskHoldS - 1e-12)) {
      current_.task = tasks_[next_task_++].request;
      task_since_s_ = t_s;
    }
    return current_;
  }

 private:
  std::vector<Command> commands_;
  std::vector<ScenarioTask> tasks_;
  std::size_t next_ = 0, next_task_ = 0;
  double task_since_s_ = 0.0;
  ControlCommand current_;
};

}  // namespace alphred

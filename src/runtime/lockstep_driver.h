// LockstepDriver: runs the stack's units on one simulated clock, the HAL's tick (1 ms), each
// loop at its own rate (DESIGN.md "Rates"; runtime/rate_divider.h), deterministically: the
// same scenario and seed give the same log, bit for bit. One Tick():
//   commands (every tick) -> estimator -> planner -> controller (the MPC unit solves when the
//   controller posts its request) -> HAL write -> observer's log -> HAL step -> observer's score.
// A unit that is due runs to completion in zero simulated time; one that a fault has killed or
// stalls (runtime/faults.h) does not run, and so publishes nothing and no heartbeat. The real-time runtime (the
// runtime issue) runs the same units on threads or processes against the wall clock.
#pragma once

#include "runtime/rate_divider.h"
#include "runtime/stack.h"

namespace alphred {

struct LockstepRates {
  double estimator_hz = 400.0;
  double planner_hz = 700.0;
  double controller_hz = 700.0;
  double log_hz = 200.0;
};

// What a driver's caller does between the units (log, score); defaults do nothing.
class TickObserver {
 public:
  virtual ~TickObserver() = default;
  virtual void OnEstimated() {}          // after each estimator update
  virtual void OnLogDue() {}             // the command is at the HAL, before the step
  virtual void OnStepped() {}            // after the HAL step
};

class LockstepDriver {
 public:
  LockstepDriver(Stack& stack, double tick_s, const LockstepRates& rates);

  void Tick(TickObserver* observer);
  long tick() const { return tick_; }

 private:
  Stack& stack_;
  RateDivider estimator_div_, planner_div_, controller_div_, log_div_;
  long tick_ = 0;
};

}  // namespace alphred

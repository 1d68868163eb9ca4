// LoopHeartbeats: every loop's counter, bumped each time the loop publishes its output, which
// the HAL-side safety layer (runtime/safety_layer.h) watches: a counter that stops changing for
// longer than the loop's documented timeout is a dead or stalled loop (docs/runtime.md
// "Heartbeats"). Plain numbers, written by the stack's units and read by the HAL loop; across
// processes a message like any other (ipc/shm_topic.h).
#pragma once

#include <cstdint>

namespace alphred {

struct LoopHeartbeats {
  std::uint64_t estimator = 0;    // estimates of a new sensor frame published
  std::uint64_t controller = 0;   // control cycles (joint commands published)
  std::uint64_t planner = 0;      // planning cycles (watched by the plan, not the HAL: its safe stop)
  // The MPC answers requests: it is late when a request has waited since mpc_waiting_since_s
  // (the HAL time the request was first seen unanswered) with no solution; -1: nothing waits.
  std::uint64_t mpc_solutions = 0;
  double mpc_waiting_since_s = -1.0;
};

}  // namespace alphred

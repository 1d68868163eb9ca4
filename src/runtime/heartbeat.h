// LoopHeartbeats: every loop's counter, bumped each time the loop publishes its output, which
// the HAL-side safety layer (runtime/safety_layer.h) watches: a counter that stops changing for
// longer than the loop's documented timeout is a dead or stalled loop (docs/runtime.md
// "Heartbeats"). Written by the stack's units and read by the HAL loop; a loop in its own
// process publishes its counter in shared memory (HeartbeatMessage, ipc/shm_topic.h) and the
// stack reads it from there (HeartbeatSource), so a killed or stopped process stops its beat.
#pragma once

#include <cstdint>

namespace alphred {

struct LoopHeartbeats {
  std::uint64_t estimator = 0;    // estimates published (the sensor frames' age: SafetyLayer's estimate_stale)
  std::uint64_t controller = 0;   // control cycles (joint commands published)
  std::uint64_t planner = 0;      // planning cycles (watched by the plan, not the HAL: its safe stop)
  // The MPC answers requests: it is late when a request has waited since mpc_waiting_since_s
  // (the HAL time the request was first seen unanswered) with no solution; -1: nothing waits.
  std::uint64_t mpc_solutions = 0;
  double mpc_waiting_since_s = -1.0;
};

// A process's heartbeat topic ("<loop>_heartbeat"): its counter, written by its own loop.
struct HeartbeatMessage {
  std::uint64_t count = 0;
  // The loop's heap allocations since its start-up, as a test's probe counts them in that
  // process (process_link::LoopAllocations); -1: not counted (production).
  std::int64_t loop_allocations = -1;
};
inline constexpr std::uint32_t kHeartbeatLayout = 2;

// Where the stack reads the counter of a loop that runs in another process.
class HeartbeatSource {
 public:
  virtual ~HeartbeatSource() = default;
  virtual std::uint64_t beats() const = 0;   // no allocation, no system call
};

}  // namespace alphred

// ProcessMpc: the MPC unit (control/mpc_unit.h) in its own process, over shared memory
// (ipc/shm_topic.h), in lockstep with the controller (`runtime: {processes: true}`,
// docs/runtime.md). The process is a fork of the fully built stack, so its MpcUnit starts in
// exactly the parent's state; from then on:
//   parent  the controller posts a request -> ProcessMpc::RequestPosted writes it to the
//           topic "mpc_request" and waits for "mpc_solution" with the same sequence number,
//           then delivers it to the controller's mailbox (MpcUnit::Deliver);
//   child   waits for a new request, solves it (MpcUnit::Solve), writes the solution.
// The same inputs reach the same solver in the same order, so the run is the single-process
// run byte for byte: the proof that the transport loses and reorders nothing.
//
// Waiting spins, then sleeps 20 us between polls (runtime/process_link.h); a child that died or did not answer within
// answer_timeout_s ends the run with an error (std::runtime_error) rather than a hang. A child
// killed on purpose (Kill(), a fault) is reaped at once, and nothing is asked of it after.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <memory>
#include <string>

#include "control/mpc_messages.h"
#include "control/mpc_unit.h"
#include "ipc/shm_topic.h"
#include "runtime/heartbeat.h"
#include "runtime/process_link.h"
#include "runtime/process_proxy.h"

namespace alphred {

// The request with its mailbox sequence number (the solution's request_sequence).
struct MpcRequestMessage {
  std::uint64_t sequence = 0;   // UINT64_MAX: stop (the parent is done)
  MpcRequest request;
};

}  // namespace alphred

// MpcInput / MpcResult are fixed-size structs of numbers, enums and Eigen fixed-size
// matrices (plain arrays of doubles): their bytes are their value.
template <>
struct alphred::ipc::ShmCopyable<alphred::MpcRequestMessage> : std::true_type {};
template <>
struct alphred::ipc::ShmCopyable<alphred::MpcSolution> : std::true_type {};

namespace alphred {

inline constexpr std::uint32_t kMpcRequestLayout = 2;    // bump with MpcRequest / MpcInput
inline constexpr std::uint32_t kMpcSolutionLayout = 1;   // bump with MpcSolution / MpcResult

class ProcessMpc final : public MpcTrigger {
 public:
  // Forks the MPC process from `unit` (call once the stack is built, before any thread starts)
  // and routes the unit's requests to it. IpcError / std::runtime_error on failure.
  explicit ProcessMpc(MpcUnit& unit, double answer_timeout_s = 10.0);
  ~ProcessMpc() override;   // stops and reaps the process
  ProcessMpc(const ProcessMpc&) = delete;
  ProcessMpc& operator=(const ProcessMpc&) = delete;

  void RequestPosted() override;
  // Free-running: delivers the child's latest solution if it is new (each control cycle).
  void Poll() override;
  // Its process, for the faults (process_link::Child: Kill = SIGKILL and reap, `kill`;
  // Pause = SIGSTOP / SIGCONT, `stall`) and what summary.json reports of them (pid,
  // killed_pid, killed_s). The stack's gate sends no request while it is killed or stalled
  // (they stay unanswered).
  process_link::Child& process() { return proxy_.child(); }
  const process_link::Child& process() const { return proxy_.child(); }
  // The child's loop's allocations after its start-up, with its last solve (topic
  // "mpc_heartbeat"; -1: not counted, process_link::SetChildAllocationProbe).
  std::int64_t loop_allocations() const { return proxy_.loop_allocations(); }
  // Free-running: the child's own loop timing (topic "mpc_loop"); false otherwise.
  bool loop_stats(LoopTimingStats* s) const { return proxy_.loop_stats(s); }

 private:
  [[noreturn]] static void ChildMain(MpcUnit& unit, const std::string& session);
  void DeliverOnce(const MpcSolution& solution, double stamp_s);

  MpcUnit& unit_;
  process_link::ChildProxy<MpcRequestMessage, MpcSolution> proxy_;
  std::uint64_t delivered_ = 0;   // the request the last delivered solution answered
};

}  // namespace alphred

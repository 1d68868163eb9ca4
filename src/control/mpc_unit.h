// MpcUnit: the convex MPC of D 4.3 as a schedulable unit. It owns the solver, reads the
// latest MpcRequest, solves it once, and publishes the MpcSolution (control/mpc_messages.h).
// Step() allocates nothing with our backends and never throws.
#pragma once

#include <cstdint>
#include <memory>

#include "control/mpc_messages.h"
#include "core/timing_buffer.h"
#include "mpc/mpc_config.h"
#include "mpc/mpc_solver.h"

namespace alphred {

class MpcUnit final : public MpcTrigger {
 public:
  // `expected_solves` sizes the timing buffer. Validates the config (ConfigError).
  MpcUnit(const mpc::MpcConfig& config, double expected_solves, const Mailbox<MpcRequest>* request,
          Mailbox<MpcSolution>* solution);

  // Solves the latest request if it has not been solved yet; false when there was none.
  bool Step();
  void RequestPosted() override {
    if (remote_) remote_->RequestPosted();
    else Step();
  }
  void Poll() override {
    if (remote_) remote_->Poll();
  }

  // The MPC in another process (runtime/process_mpc.h). With a remote set, a posted request
  // goes to it instead of being solved here; it answers through Deliver(), which publishes
  // the solution as Step() would have. In the other process, the same unit (a fork of this
  // one) solves with Solve().
  void set_remote(MpcTrigger* remote) { remote_ = remote; }
  const Mailbox<MpcRequest>& request() const { return *request_; }
  void Deliver(const MpcSolution& solution, double stamp_s);
  // Solves `request` (the request_sequence-th) as Step() does; returns the solution published.
  const MpcSolution& Solve(const MpcRequest& request, std::uint64_t request_sequence);

  const TimingBuffer& timings() const { return timings_; }
  const mpc::Mpc& mpc() const { return *mpc_; }

 private:
  std::unique_ptr<mpc::Mpc> mpc_;
  const Mailbox<MpcRequest>* request_;
  Mailbox<MpcSolution>* solution_;
  TimingBuffer timings_;
  std::uint64_t solved_sequence_ = 0;
  MpcTrigger* remote_ = nullptr;
};

}  // namespace alphred

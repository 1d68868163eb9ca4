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
  void RequestPosted() override { Step(); }

  const TimingBuffer& timings() const { return timings_; }
  const mpc::Mpc& mpc() const { return *mpc_; }

 private:
  std::unique_ptr<mpc::Mpc> mpc_;
  const Mailbox<MpcRequest>* request_;
  Mailbox<MpcSolution>* solution_;
  TimingBuffer timings_;
  std::uint64_t solved_sequence_ = 0;
};

}  // namespace alphred

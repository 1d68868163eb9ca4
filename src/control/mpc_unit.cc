#include "control/mpc_unit.h"

namespace alphred {

MpcUnit::MpcUnit(const mpc::MpcConfig& config, double expected_solves, const Mailbox<MpcRequest>* request,
                 Mailbox<MpcSolution>* solution)
    : mpc_(std::make_unique<mpc::Mpc>(config)), request_(request), solution_(solution) {
  timings_.Reserve(static_cast<std::size_t>(expected_solves) + 2);
}

bool MpcUnit::Step() {
  const std::uint64_t seq = request_->sequence();
  if (seq == 0 || seq == solved_sequence_) return false;
  const MpcRequest& r = request_->Latest();
  if (r.reset_safety) mpc_->ResetSafety();
  MpcSolution& out = solution_->Loan();
  mpc_->Solve(r.input, &out.result);
  out.t_request_s = r.t_s;
  out.request_sequence = seq;
  solution_->Publish(r.t_s);
  timings_.Record(out.result.formulate_us + out.result.solve_us);
  solved_sequence_ = seq;
  return true;
}

}  // namespace alphred

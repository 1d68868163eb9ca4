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
  Solve(request_->Latest(), seq);
  return true;
}

const MpcSolution& MpcUnit::Solve(const MpcRequest& r, std::uint64_t seq) {
  if (r.reset_safety) mpc_->ResetSafety();
  MpcSolution& out = solution_->Loan();
  mpc_->Solve(r.input, &out.result);
  out.t_request_s = r.t_s;
  out.request_sequence = seq;
  solution_->Publish(r.t_s);
  timings_.Record(out.result.formulate_us + out.result.solve_us);
  solved_sequence_ = seq;
  return out;
}

void MpcUnit::Deliver(const MpcSolution& solution, double stamp_s) {
  solution_->Write(solution, stamp_s);
  timings_.Record(solution.result.formulate_us + solution.result.solve_us);
  solved_sequence_ = solution.request_sequence;
}

}  // namespace alphred

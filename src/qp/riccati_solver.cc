#include "qp/riccati_solver.h"

#include <array>
#include <cmath>


#include "core/check.h"
#include "qp/mehrotra_ipm.h"
#include "qp/pre_touch.h"
#include "qp/stagewise_system.h"

namespace alphred::qp {


using internal::CountActive;
using internal::StagewiseSystem;

struct RiccatiQpSolver::Workspace {
  StagewiseSystem<kMaxNx> mpc_system;          // nx = 13, the MPC's state
  StagewiseSystem<Eigen::Dynamic> any_system;  // every other nx
  internal::IpmState ipm;
};

namespace {

template <class System>
QpResult SolveWith(System& sys, const StagewiseQp& qp, const QpSolverOptions& options,
                   internal::IpmState& ipm, StagewiseSolution& sol) {
  QpResult result;
  if (!sys.Setup(qp)) {
    result.status = QpStatus::kInfeasible;
    return result;
  }
  sys.ResetWork();
  const internal::IpmOutcome out = internal::SolveIpm(sys, options, ipm);
  result.work = sys.work();
  result.status = out.status;
  result.iterations = out.iterations;
  result.primal_residual = out.primal;
  result.dual_residual = out.dual;
  result.complementarity = out.complementarity;
  if (out.status == QpStatus::kNumericalFailure) return result;
  sys.Extract(ipm.u, ipm.lam, sol);
  result.objective = sys.Objective(sol);
  result.num_active = CountActive(ipm.lam);
  if (!std::isfinite(result.objective)) {
    result = QpResult{};
    result.status = QpStatus::kNumericalFailure;
    result.work = sys.work();
  }
  return result;
}

}  // namespace

RiccatiQpSolver::RiccatiQpSolver(const QpSolverOptions& options)
    : options_(options), ws_(std::make_unique<Workspace>()) {
  PreTouch(ws_.get(), sizeof(Workspace));
}

RiccatiQpSolver::~RiccatiQpSolver() = default;

QpResult RiccatiQpSolver::Solve(const StagewiseQp& qp, StagewiseSolution& sol) {
  sol.Resize(qp);
  const QpResult result =
      qp.nx == kMaxNx ? SolveWith(ws_->mpc_system, qp, options_, ws_->ipm, sol)
                      : SolveWith(ws_->any_system, qp, options_, ws_->ipm, sol);
  if (result.status == QpStatus::kNumericalFailure) {
    sol.Resize(qp);   // no partial or non-finite values reach the caller
    ws_->ipm.m_prev = -1;
  }
  return result;
}

}  // namespace alphred::qp

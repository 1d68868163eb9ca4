// The common interface of the MPC's QP backends (issue 3 item 6) and their factory.
// Our own solvers rather than OSQP / qpOASES / HPIPM: Debian 12 packages none of them, and ours
// exploit the MPC's stage structure with fixed-capacity workspaces and no allocation in a
// solve, which the control cycle's allocation test holds them to; IPOPT is the reference.
#pragma once

#include <memory>

#include "qp/qp_types.h"
#include "qp/stagewise_qp.h"

namespace alphred::qp {

// Solves the stagewise problem of stagewise_qp.h. Backends are built once (allocating their
// workspace) and reused every MPC cycle; our backends (kRiccati, kDense) never allocate in
// Solve(). Solve() never throws on numerical trouble and never leaves NaN in `sol`: any
// non-finite outcome is QpStatus::kNumericalFailure with `sol` zeroed. It checks sizes with
// ALPHRED_CHECK (a size mismatch is a programming error).
class StagewiseQpSolver {
 public:
  virtual ~StagewiseQpSolver() = default;
  virtual QpBackendKind kind() const = 0;
  // `sol` is resized to the problem; on kConverged it holds x, u and all multipliers.
  virtual QpResult Solve(const StagewiseQp& qp, StagewiseSolution& sol) = 0;
};

std::unique_ptr<StagewiseQpSolver> MakeStagewiseQpSolver(QpBackendKind kind,
                                                         const QpSolverOptions& options = {});

}  // namespace alphred::qp

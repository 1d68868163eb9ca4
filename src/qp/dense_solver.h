// kDense: primal-dual interior-point method (Mehrotra predictor-corrector) on the dense QP of
// dense_qp.h, with a Cholesky factorization of H + G' W G per iteration (O(n^3 / 3)), after
// checking the unconstrained minimizer -H^{-1} g first (most MPC problems, issue 3).
#pragma once

#include <memory>

#include "qp/dense_qp.h"
#include "qp/qp_solver.h"

namespace alphred::qp {

class DenseQpSolver {
 public:
  // Allocates the workspace for n <= kMaxDenseVars, mA <= kMaxDenseRows (~3 MB).
  explicit DenseQpSolver(const QpSolverOptions& options = {});
  ~DenseQpSolver();
  DenseQpSolver(const DenseQpSolver&) = delete;
  DenseQpSolver& operator=(const DenseQpSolver&) = delete;

  // No allocation. objective includes qp.constant.
  QpResult Solve(const DenseQp& qp, DenseSolution& sol);

 private:
  struct Workspace;
  QpSolverOptions options_;
  std::unique_ptr<Workspace> ws_;
};

// The stagewise interface on top of Condense() + DenseQpSolver + ExpandDenseSolution().
class CondensingQpSolver final : public StagewiseQpSolver {
 public:
  explicit CondensingQpSolver(const QpSolverOptions& options = {});
  ~CondensingQpSolver() override;

  QpBackendKind kind() const override { return QpBackendKind::kDense; }
  QpResult Solve(const StagewiseQp& qp, StagewiseSolution& sol) override;

 private:
  DenseQpSolver dense_solver_;
  std::unique_ptr<DenseQp> dense_;
  std::unique_ptr<DenseSolution> dense_sol_;
};

}  // namespace alphred::qp

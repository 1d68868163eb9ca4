// kRiccati: primal-dual interior-point method (Mehrotra predictor-corrector) on the
// stagewise problem whose Newton step is a Riccati recursion over the stages (as HPIPM does).
//
// Only inputs are constrained, so the dynamics are eliminated implicitly: x = x(u) by
// simulation, the gradient by the adjoint recursion
//   pi_{N-1} = Q_N x_N + q_N,  pi_k = Q_{k+1} x_{k+1} + q_{k+1} + A_{k+1}' pi_{k+1},
//   dF/du_k = R_k u_k + r_k + B_k' pi_k,
// and the Newton system (hess F + G' W G) du = -rhs by the backward recursion
//   P_N = Q_N,  H_uu = R_k + G_k' W_k G_k + B_k' P_{k+1} B_k,  H_ux = B_k' P_{k+1} A_k,
//   K_k = -H_uu^{-1} H_ux,  P_k = Q_k + A_k' P_{k+1} A_k + H_ux' K_k,
// O(N (nx^3 + nx^2 nu)) per iteration. When A_k = I + N_k with N_k sparse (at most nx^2/4
// entries; the MPC's A_d has 14), every product with A_k uses N_k's entries only:
//   P A = P + P N,  A' P A = (W' + W' N)' with W = P A,  B' P A = (P B)' + (P B)' N,
// which leaves O(N nx^2 nu) per iteration. Stages with an identical A share one analysis. Before iterating it takes the unconstrained minimizer
// (one recursion with W = 0): when it satisfies every constraint it is the solution, which
// is the case for most MPC problems (no active friction constraint).
#pragma once

#include <memory>

#include "qp/qp_solver.h"

namespace alphred::qp {

class RiccatiQpSolver final : public StagewiseQpSolver {
 public:
  // Allocates the workspace for the capacities of qp_types.h (~0.5 MB).
  explicit RiccatiQpSolver(const QpSolverOptions& options = {});
  ~RiccatiQpSolver() override;

  QpBackendKind kind() const override { return QpBackendKind::kRiccati; }
  QpResult Solve(const StagewiseQp& qp, StagewiseSolution& sol) override;

 private:
  struct Workspace;
  QpSolverOptions options_;
  std::unique_ptr<Workspace> ws_;
};

}  // namespace alphred::qp

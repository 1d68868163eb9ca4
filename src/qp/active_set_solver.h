// kActiveSet: a primal-dual active-set method on the stagewise problem (issue 17), with the
// Riccati interior point (riccati_solver.h) as its fallback.
//
// Given a working set W of constraint rows (each row is one stage's: u_k bounds or D_k
// rows), the equality-constrained QP "rows of W hold with equality" is solved exactly by one
// Riccati recursion in null-space coordinates: per stage, with C_k the working rows and
// C_k' = [Y_k Z_k] [T_k; 0] (Householder QR),
//   u_k = Y_k T_k^{-T} c_k + Z_k v_k,
// which leaves an unconstrained stagewise problem in v (B_k Z_k, Z_k' R_k Z_k, ...), the
// same recursion as the interior point's Newton step. Multipliers follow from stationarity:
//   T_k lam_k = -Y_k' (R_k u_k + r_k + B_k' pi_k).
// Then W is updated as the primal-dual active-set method does (Hintermueller, Ito, Kunisch
// 2002): rows of W with lam < 0 leave, violated rows outside W enter (a row that would make
// C_k rank deficient is skipped). An unchanged W is the solution: feasible, lam >= 0,
// complementary by construction, stationary to rounding.
//
// W starts from the previous solve's final working set stage by stage (where the stage has
// the same rows; the MPC's stage dt is several control cycles, so stage k of this cycle is
// closest to stage k of the last one), else empty (the unconstrained minimizer, as the
// interior point's shortcut). If W does not settle within a few changes, the interior point
// solves the problem and its active rows (lam > slack) start the method again, which turns
// its approximate answer into the exact one on that set.
//
// Error bound reported in QpResult::error_bound (inf-norm of u - u*, input units): with
// e = grad F(u) + G' lam the stationarity residual, lam >= 0, exact complementarity and
// sigma <= lambda_min(R) <= the strong-convexity modulus of F,
//   sigma |u - u*|^2 <= e'(u - u*) + lam*'(G u - h)_+,
// so |u - u*|_2 <= |e|_2 / sigma + sqrt(|lam|_1 viol / sigma), with lam* estimated by lam.
// A solution is only kConverged when this bound is at most options.solution_tolerance.
#pragma once

#include <memory>

#include "qp/qp_solver.h"

namespace alphred::qp {

class ActiveSetQpSolver final : public StagewiseQpSolver {
 public:
  // Allocates the workspace for the capacities of qp_types.h (~1.5 MB).
  explicit ActiveSetQpSolver(const QpSolverOptions& options = {});
  ~ActiveSetQpSolver() override;

  QpBackendKind kind() const override { return QpBackendKind::kActiveSet; }
  QpResult Solve(const StagewiseQp& qp, StagewiseSolution& sol) override;

 private:
  struct Workspace;
  QpSolverOptions options_;
  std::unique_ptr<Workspace> ws_;
};

}  // namespace alphred::qp

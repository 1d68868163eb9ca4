// Sizes, modes and the result record shared by every QP backend of the MPC (D 4.3.4).
//
// The stagewise ("direct", D (4.56)-(4.62)) problem over a horizon of N <= kMaxHorizon steps:
//   min  sum_{k=0}^{N-1} ( 1/2 x_{k+1}' Q_{k+1} x_{k+1} + q_{k+1}' x_{k+1}
//                        + 1/2 u_k' R_k u_k + r_k' u_k )
//   s.t. x_{k+1} = A_k x_k + B_k u_k + b_k   (D (4.62)),   x_0 given,
//        lbu_k <= u_k <= ubu_k,   D_k u_k <= d_k   (friction pyramid D (4.36), f_z bounds),
// with nx <= kMaxNx states, nu_k <= kMaxNu inputs (3 forces per stance foot; 0 when every
// foot swings) and ng_k <= kMaxNg general rows per stage. The dense ("indirect", D (4.47)-
// (4.55)) problem stacks z = [u_0; ...; u_{N-1}], n <= kMaxDenseVars.
#pragma once

#include <limits>
#include <string>
#include <string_view>

namespace alphred::qp {

inline constexpr int kMaxHorizon = 20;
inline constexpr int kMaxNx = 13;   // MPC state [Theta, p, omega, v, g], D 4.3
inline constexpr int kMaxNu = 12;   // 4 feet x 3 force components
inline constexpr int kMaxNg = 24;   // 4 feet x (4 pyramid rows + 2 f_z rows)
inline constexpr int kMaxDenseVars = kMaxNu * kMaxHorizon;   // 240
inline constexpr int kMaxDenseRows = kMaxNg * kMaxHorizon;   // 480

inline constexpr double kInf = std::numeric_limits<double>::infinity();

enum class QpStatus { kConverged, kMaxIterations, kInfeasible, kNumericalFailure };
std::string_view ToString(QpStatus status);

// kRiccati: our interior-point method with a Riccati Newton step on the stagewise problem.
// kDense: condenses (D (4.47)-(4.55)) and runs our dense interior-point method.
// kIpopt: IPOPT on the sparse direct form, the reference.
// kActiveSet: a primal-dual active-set method on the stagewise problem, warm-started from the
// previous working set, each working set solved exactly by one Riccati recursion; kRiccati
// is its fallback (active_set_solver.h).
enum class QpBackendKind { kRiccati, kDense, kIpopt, kActiveSet };
std::string_view ToString(QpBackendKind kind);
// Accepts "riccati", "dense", "ipopt", "active_set"; throws alphred::ConfigError(file = "qp", key =
// "backend") naming the bad value otherwise.
QpBackendKind ParseQpBackendKind(std::string_view text);

struct QpSolverOptions {
  // Interior-point iterations; Mehrotra's method needs 5-12 on MPC-like QPs (qp_bench).
  int max_iterations = 60;
  // Absolute tolerance on the primal residual (constraint violation, same units as the
  // constraint rows: N for forces); the dual residual and the complementarity gap are
  // relative to the gradient's size. 1e-9 leaves the objective within ~1e-10 relative.
  double tolerance = 1e-9;
  // Check the unconstrained minimizer (one Riccati pass / one Cholesky) first: it is the
  // solution of ~80 % of the MPC's QPs, where no friction constraint is active (issue 3).
  bool try_unconstrained_first = true;
  // Start the interior-point iterations from the previous solve's slacks and multipliers
  // when the row count is unchanged. Off by default: on qp_bench's problem sequences it
  // costs ~0.5 iterations more than the cold start (which starts on the central path);
  // worth re-measuring on recorded MPC sequences.
  bool warm_start = false;
  // kActiveSet: start from the previous solve's working set (stage by stage where the rows
  // are the same). Off: every solve starts from the unconstrained minimizer.
  bool warm_start_active_set = true;
  // kActiveSet: largest accepted bound on |u - u*|_2 (input units, N for forces) of
  // QpResult::error_bound; a solution whose bound exceeds it is not kConverged.
  double solution_tolerance = 1e-4;
  // kActiveSet: solve a working-set change against the factorization of an earlier working set
  // of the same solve (a Schur complement: one Riccati solve per changed row) when that costs
  // fewer flops than refactorizing the changed stages and every stage below them. Off: every
  // change refactorizes (the method before issue 17's eleventh session, for comparisons).
  bool schur_working_set_steps = true;
};

// Work of one solve that does not depend on the machine's load (issue 17): what the stagewise
// backends (kRiccati, kActiveSet) did, counted as they do it; zero from the others. flops is
// an estimate from the sizes of the products each step makes (a multiply-add counts 2, nx
// and nu the stage's sizes, A's off-identity entries nnz when A is sparse):
//   stage factorization  2 nx^2 nu (P B) + 2 nx nu^2 (B' P B) + nu^3 / 3 (Cholesky)
//                        + 4 nx nnz (A' P A) + nx nu^2 (L^{-T}) + 2 nx^2 nu (Lbar' Lbar) + 3 nx^2
//   stage solve          8 nx nu + 2 nu^2 + 4 nnz (backward and forward sweep)
//   stage rollout        4 nx nu + 2 nx^2 + 2 nu^2 + 4 nnz + 2 nx (x, pi and the gradient)
//   stage rebuild        the working rows' QR and null-space products (active_set_solver.cc)
//   Schur column         one stage solve per stage (+ one or two Hessian products, each a
//                        stage rollout per stage, for rows that leave) and the small dense system
struct QpWork {
  int factorized_stages = 0;   // stage steps of Riccati factorizations
  int solved_stages = 0;       // stage steps of Riccati solves (backward + forward sweep)
  int rollout_stages = 0;      // stage steps of state rollouts with adjoints (gradients)
  int rebuilt_stages = 0;      // kActiveSet: stages whose working rows' null space was rebuilt
  int schur_columns = 0;       // kActiveSet: working-set changes solved against kept factors
  double flops = 0.0;          // estimated floating-point operations of the above
};

struct QpResult {
  QpStatus status = QpStatus::kNumericalFailure;
  int iterations = 0;             // interior-point iterations (0: unconstrained shortcut)
  double objective = 0.0;         // the full objective, constants included
  double primal_residual = 0.0;   // max of dynamics and constraint violation (inf-norm)
  double dual_residual = 0.0;     // inf-norm of the Lagrangian's gradient
  double complementarity = 0.0;   // max_i |lambda_i * slack_i|
  int num_active = 0;             // constraint rows with a multiplier above 1e-6·max
  // kActiveSet: equality-constrained (working-set) solves, and the bound on |u - u*|_2 of
  // active_set_solver.h (inf: no bound available, e.g. from the other backends).
  int active_set_iterations = 0;
  bool ipm_fallback = false;      // kActiveSet: the interior point ran (the working set did not settle)
  double error_bound = kInf;
  QpWork work;                    // kRiccati, kActiveSet (zero from the others)
};

}  // namespace alphred::qp

// ZMP CoM QP (D 3.2, `planner: zmp_qp`): with every foothold fixed, the CoM x-y trajectory
// and the foot loads that minimize D (3.8) + D (3.10) subject to D (3.12)-(3.19).
//
// Formulation (docs/planning.md). D (3.4)'s variables are the quartic coefficients and the
// loads per segment. The collocated ZMP dynamics D (3.16) fix a_2..a_4 of each segment
// given (a_0, a_1, u) (segment_basis.h) and continuity D (3.13) makes (a_0, a_1) the end
// state of the previous segment, so the CoM is an affine function of the loads alone:
// x_{k+1} = Phi_k x_k + gamma_k u_k per axis, u_k = sum_j lambda_kj p_kj (D (3.7)). We
// solve in the loads:
//   - D (3.19) eliminated: on a segment with m stance feet s_1..s_m, lambda_{s_i} = y_i for
//     i < m and lambda_{s_m} = 1 - sum_i y_i; swing feet carry lambda = 0 (D (3.18));
//   - D (3.12)'s initial state is x_0; its final rows x_N = x_f are eliminated by a null
//     space (Householder QR of the n x 4 transposed row block, Q = [Q_1 Z]): y = y_p + Z w;
//   - rows on w: 0 <= lambda <= C_j (D (3.18)) for every stance foot of a segment with >= 2,
//     and the kinematic box D (3.17) for the stance feet at every interior segment boundary.
// This dense QP goes to our Mehrotra interior-point solver (qp/dense_solver.h). The
// stagewise (Riccati) solver does not fit: it has no terminal equality rows and no state
// constraints (the box), and the problem is small (n = sum_k (m_k - 1), ~25-75 variables
// for an 8-step plan), so condensing costs little.
//
// The constructor sizes every workspace (~4 MB with the dense solver's); Solve() then
// allocates nothing (tests/plan/plan_alloc_test.cc) and never throws on bad data: it returns
// a status.
#pragma once

#include <memory>

#include "plan/com_plan.h"
#include "plan/plan_problem.h"
#include "plan/plan_result.h"
#include "qp/qp_types.h"

namespace alphred::plan {

class ZmpQpPlanner {
 public:
  explicit ZmpQpPlanner(const qp::QpSolverOptions& options = {});
  ~ZmpQpPlanner();
  ZmpQpPlanner(const ZmpQpPlanner&) = delete;
  ZmpQpPlanner& operator=(const ZmpQpPlanner&) = delete;

  // `problem` must pass ValidatePlanProblem(). On kSolved `plan` holds the trajectory; on
  // failure it is left as it was.
  PlanResult Solve(const PlanProblem& problem, ComPlan* plan);

  // The timeline of the last Solve().
  const SupportTimeline& timeline() const;

 private:
  struct Workspace;
  qp::QpSolverOptions options_;
  std::unique_ptr<Workspace> ws_;
};

}  // namespace alphred::plan

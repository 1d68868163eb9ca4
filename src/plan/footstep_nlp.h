// CoM + footstep NLP (D 3.4, `planner: nlp`) on IPOPT 3.11 with the exact sparse first and
// second derivatives of footstep_nlp_problem.h. The IPOPT application is created and
// configured once (no option file is read: a stray ipopt.opt in the working folder must not
// change the planner); each Solve() builds a small TNLP adapter and allocates (IPOPT does):
// run it on the planning thread, never in the control cycle.
#pragma once

#include <memory>

#include "plan/com_plan.h"
#include "plan/footstep_nlp_problem.h"
#include "plan/plan_problem.h"
#include "plan/plan_result.h"

namespace alphred::plan {

struct NlpOptions {
  double tolerance = 1e-8;     // IPOPT tol (scaled KKT error)
  double constraint_tolerance = 1e-9;   // IPOPT constr_viol_tol (m, m/s^2, load fractions)
  int max_iterations = 200;
  // Barrier parameter to start from with a warm start: small, so the interior point method
  // does not push the previous solution back into the interior (the adaptive update raises
  // it again if the guess is poor). On the stitched trot of `alphred bench plan` 1e-8 takes
  // 2 iterations, 1e-5 3. Cold starts use IPOPT's 0.1.
  double warm_mu_init = 1e-8;
  // IPOPT's adaptive barrier update (more linear solves per iteration, fewer iterations
  // from far away) or the monotone Fiacco-McCormick one.
  bool adaptive_mu = true;
  bool gradient_scaling = true;   // IPOPT's nlp_scaling_method gradient-based, else none
  int print_level = 0;         // IPOPT's (0: silent, 5: per-iteration log and timing)
};

class FootstepNlpPlanner {
 public:
  explicit FootstepNlpPlanner(const NlpOptions& options = {});
  ~FootstepNlpPlanner();
  FootstepNlpPlanner(const FootstepNlpPlanner&) = delete;
  FootstepNlpPlanner& operator=(const FootstepNlpPlanner&) = delete;

  // `problem` must pass ValidatePlanProblem(). `warm_start`: a previous plan already in this
  // problem's frame and time (TransformPlan), or nullptr for a cold start. On kSolved `plan`
  // holds the trajectory and the optimized footholds; otherwise it is left as it was.
  PlanResult Solve(const PlanProblem& problem, const ComPlan* warm_start, ComPlan* plan);

  const FootstepNlpProblem& last_problem() const { return *nlp_; }

 private:
  struct Ipopt;
  NlpOptions options_;
  std::unique_ptr<FootstepNlpProblem> nlp_;
  std::unique_ptr<Ipopt> ipopt_;
};

}  // namespace alphred::plan

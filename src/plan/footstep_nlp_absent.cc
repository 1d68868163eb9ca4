// The NLP planner in a build without IPOPT (-DALPHRED_WITH_IPOPT=OFF): it cannot be made,
// and says so by name (the scenario loader rejects `planner: nlp` before it gets here).
#include <string>

#include "core/check.h"
#include "core/config_error.h"
#include "plan/footstep_nlp.h"
#include "qp/ipopt_solver.h"

namespace alphred::plan {

struct FootstepNlpPlanner::Ipopt {};

FootstepNlpPlanner::FootstepNlpPlanner(const NlpOptions& options) : options_(options) {
  throw ConfigError("plan", "planner", std::string("'nlp' ") + qp::kNoIpoptMessage);
}

FootstepNlpPlanner::~FootstepNlpPlanner() = default;

PlanResult FootstepNlpPlanner::Solve(const PlanProblem&, const ComPlan*, ComPlan*) {
  // No object exists to call this on: the constructor has thrown.
  FailCheck("FootstepNlpPlanner constructed without IPOPT", __FILE__, __LINE__, "");
}

}  // namespace alphred::plan

// What a planner's Solve() returns (STYLE 4: a status, the caller picks the fallback, e.g.
// the current plan's safe stop, D 3.4.3.2).
#pragma once

namespace alphred::plan {

enum class PlanStatus {
  kSolved,
  kBadTimeline,      // BuildSupportTimeline failed (too many segments, impossible height)
  kTooLarge,         // beyond the solver's fixed capacity
  kInfeasible,       // no plan satisfies the constraints (or too few degrees of freedom)
  kSolverFailure,    // iteration limit or numerical trouble
};
const char* ToString(PlanStatus status);

struct PlanResult {
  PlanStatus status = PlanStatus::kSolverFailure;
  int iterations = 0;       // interior-point iterations
  double objective = 0.0;   // PlanObjective() of the returned plan
  int num_variables = 0;    // as the solver saw them
  int num_constraints = 0;
};

}  // namespace alphred::plan

// Shared problems and checks of the plan tests.
#pragma once

#include "plan/com_plan.h"
#include "plan/gait_problem.h"
#include "plan/plan_problem.h"

namespace alphred::plan::testing {

// Tolerances (one place, STYLE 14).
inline constexpr double kConstraintTol = 1e-8;   // m, m/s, m/s^2, load fractions

// ALPHRED-2 trotting (0.25 s stance and swing) from rest at the origin, 2 steps per foot
// (8 steps), commanded forward at vx.
GaitPlanSpec TrotSpec(double vx_mps);
// The same for any gait and timing.
GaitPlanSpec GaitSpec(GaitType gait, double stance_s, double swing_s, double vx_mps, int steps_per_foot);

struct PlanChecks {
  double max_dynamics_residual = 0.0;    // |r'' - omega^2 (r - u)| at every tau_c, m/s^2
  double max_continuity_error = 0.0;     // position and velocity jumps between segments
  double max_boundary_error = 0.0;       // D (3.12)
  double max_load_sum_error = 0.0;       // |sum lambda - 1| (supported segments)
  double max_load_bound_violation = 0.0; // max(-lambda, lambda - C_j)
  double max_box_violation = 0.0;        // D (3.17) at interior segment boundaries
  Vec2 max_box_offset_m = Vec2::Zero();  // max |p_j - r - v_j| per axis there
};
// Recomputes every constraint from the plan alone (its coefficients, loads, footholds and
// height), not from the planner's internals.
PlanChecks CheckPlan(const PlanProblem& problem, const ComPlan& plan);
// Every constraint of CheckPlan within kConstraintTol (gtest EXPECTs).
void ExpectFeasible(const PlanProblem& problem, const ComPlan& plan);

// max |r''| over a 1 ms sampling of the plan (x-y), m/s^2.
double PeakAccel(const ComPlan& plan);

}  // namespace alphred::plan::testing

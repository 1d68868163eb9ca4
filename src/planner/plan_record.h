// One plan of the trajectory planner (planner: zmp_qp | nlp) as it was made, kept for plots
// (D Fig. 3.8-3.10: nominal, vision-adjusted and optimized footholds over the elevation map,
// with the CoM and CoP paths) and for summary.json. Filled by the runtime's planning loop;
// written and drawn by `alphred run` / `alphred plot`. Allocates (the map cells): planning
// side only, never in the control cycle.
#pragma once

#include <array>
#include <vector>

#include "core/types.h"
#include "plan/com_plan.h"
#include "record/plan_file.h"   // PlanMapCell

namespace alphred {

struct PlanRecord {
  int index = 0;                    // 0, 1, 2, ... in the order the plans were made
  double t_request_s = 0.0;         // simulated time the planner started on it
  double t_ready_s = 0.0;           // ... when its solve would have finished (compute time counted)
  double t_start_s = 0.0;           // when the robot began to execute it (its stitch time)
  double solve_ms = 0.0;            // wall-clock time of footstep planning + vision + solve
  int iterations = 0;
  bool used = false;                // false: failed or late; the robot kept the previous plan's safe stop
  const char* status = "ok";        // the solver's or planner's status, static string
  // Plan frame P in the world: origin and yaw (D 3.4.3.2's local inertial frame).
  Vec3 origin_W_m = Vec3::Zero();
  double yaw_W_rad = 0.0;
  plan::ComPlan plan;               // CoM, loads, footholds (optimized) and targets, in P
  // Per foot, its two steps (D (3.24)): the footstep planner's nominal footholds, the vision
  // adjuster's (world frame) and the adjuster's alpha in [0, 1] (D (3.30)).
  std::array<std::array<Vec3, 2>, kNumLimbs> nominal_W_m{};
  std::array<std::array<Vec3, 2>, kNumLimbs> adjusted_W_m{};
  std::array<std::array<double, 2>, kNumLimbs> alpha{};
  std::vector<PlanMapCell> map;     // known elevation-map cells around the robot at plan time
};

}  // namespace alphred

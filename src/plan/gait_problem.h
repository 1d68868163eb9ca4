// A plan problem from a gait schedule (D 3.1, D 3.4.1): the next `steps_per_foot` steps of
// every foot with their times from the schedule and nominal footholds, and a final rest on
// the nominal trajectory (D 3.4.3.2). Footholds are the nominal ones of D (3.25): the foot
// lands where its nominal offset v_j sits around the nominal CoM path
// r_nom(t) = nominal_origin + v_cmd t at mid-stance,
//   p_j = r_nom(t_touchdown + T_stance / 2) + v_j,   z = 0
// (callers put the terrain height in z and the vision adjuster's target and alpha in the
// steps). The plan ends `settle_s` after the last touchdown at r_f = r_nom(T), v_f = 0.
#pragma once

#include <array>

#include "gait/gait_schedule.h"
#include "plan/com_plan.h"
#include "plan/plan_frame.h"
#include "plan/plan_problem.h"

namespace alphred::plan {

struct GaitPlanSpec {
  GaitType gait = GaitType::kTrot;
  LimbRoles roles;              // the robot model's: which limb takes which phase offset
  double stance_s = 0.25, swing_s = 0.25;
  double t0_s = 0.0;            // schedule time at the plan's start (t = 0)
  int steps_per_foot = 2;       // D (3.24): 2
  double settle_s = -1.0;       // after the last touchdown; < 0: stance_s
  Vec2 r0_P_m = Vec2::Zero(), v0_P_mps = Vec2::Zero();   // CoM state at t = 0
  // The nominal trajectory r_nom(t) = nominal_origin + v_cmd t (D 3.4.3.2's blue line).
  Vec2 nominal_origin_P_m = Vec2::Zero();
  Vec2 v_cmd_P_mps = Vec2::Zero();
  std::array<Vec3, kNumLimbs> p0_P_m{};         // current footholds
  std::array<Vec2, kNumLimbs> v_nominal_P_m{};  // D (3.17)'s v_j
  double com_height_m = 0.4;
  double segment_s = 0.05;
  Vec2 kinematic_half_box_m = Vec2(0.15, 0.12);
  PlanWeights weights;
};

// Throws ConfigError (file "plan") on a bad spec or a problem ValidatePlanProblem rejects.
PlanProblem MakeGaitPlanProblem(const GaitPlanSpec& spec);

// The plan ends at rest over its final footholds (D 3.4.3.2), which must each lie in the
// kinematic box D (3.17) around the final CoM. Once the vision has moved footholds (one held
// back at an edge, say), the nominal rest point r_f can leave a final foothold's box, and then
// no CoM path exists: this moves r_f, per axis, to the nearest point of the boxes'
// intersection shrunk by `margin_m` (the final foothold of foot j is its last step, or p0
// without steps). Returns false and leaves r_f when the intersection is empty (the footholds
// themselves are out of reach of one another: the plan fails and the robot stops safely).
bool FitRestPointToFinalFootholds(PlanProblem* problem, double margin_m);

// The plan after `prev` (solved from `spec`) stitched at t_s1 = prev.FirstStepsDone_s()
// (D 3.4.3.2): the new frame N sits at the nominal trajectory's point r0 + v_cmd t_s1 with
// the heading turned by `dyaw_rad` (0: the same heading; a turn command's yaw over t_s1); `next` is `spec` at schedule time t0 + t_s1 with the CoM state and the
// footholds of `prev` there, and `prev_in_N` is `prev` moved into N and time (the NLP's
// warm start). The nominal path of the next plan starts at N's origin.
void NextGaitSpec(const GaitPlanSpec& spec, const ComPlan& prev, GaitPlanSpec* next, ComPlan* prev_in_N,
                  double dyaw_rad = 0.0);

// D (3.17)'s nominal offsets v_j of a mode pose: its feet's x-y about the body centre.
std::array<Vec2, kNumLimbs> NominalOffsets(const ModePose& pose);

}  // namespace alphred::plan

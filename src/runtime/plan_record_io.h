// One PlanRecord as a JSON file in the world frame W (`alphred run` writes DIR/plans/plan_NNN.json,
// `alphred plot` draws them; docs/log_format.md describes the file). What is written is what a
// plot or an offline check needs, not the optimizer's coefficients: the CoM and CoP paths
// sampled from ComPlan::Sample() every kPlanPathStep_s, and per foot the nominal,
// vision-adjusted and optimized footholds of its two steps (D (3.24)) with alpha (D (3.30)).
//
// Frames: the plan lives in its local inertial frame P (D 3.4.3.2) placed in W by the origin
// o_W and the yaw psi of the record, so for a point p_P of the plan
//   p_W = o_W + R_z(psi) p_P.
// Times in the paths and steps are plan time (0 at the plan's start); simulated time is
// t_start_s + t. Planning side only: everything here allocates and may throw.
#pragma once

#include <string>
#include <vector>

#include "record/plan_file.h"
#include "planner/plan_record.h"

namespace alphred {

// The record in W: paths from record.plan.Sample(t), optimized footholds from record.plan.feet,
// nominal / adjusted / alpha from the record (steps: min(plan steps, 2) per foot).
PlanRecordW ToWorld(const PlanRecord& record);

// `alphred run`'s plans/ folder: plans_dir/PlanFileName(index) for every record, each written
// atomically; plans_dir is created only when there are records. plan_*.json files an earlier
// run left there are removed first (and the folder too if that empties it), so the folder
// matches this run. Returns the records in W
// (for the pictures); on a failure sets `error` (the file that could not be written) and
// goes on with the others.
std::vector<PlanRecordW> WritePlanRecords(const std::vector<PlanRecord>& records, const std::string& plans_dir,
                                          std::string* error);

}  // namespace alphred

// A plan of the trajectory planner as a file: plain data in the world frame W, and its JSON
// (`alphred run` writes DIR/plans/plan_NNN.json, `alphred plot` draws them, run.mcap carries
// them; docs/log_format.md describes the file). What is written is what a plot or an offline
// check needs, not the optimizer's coefficients: the CoM and CoP paths sampled every
// kPlanPathStep_s, and per foot the nominal, vision-adjusted and optimized footholds of its
// two steps (D (3.24)) with alpha (D (3.30)). The runtime converts its PlanRecord (which holds
// the planner's ComPlan) into this (runtime/plan_record_io.h); readers of the files (render,
// record, tools) need nothing of the planner. Times in the paths and steps are plan time (0
// at the plan's start); simulated time is t_start_s + t. Allocates and may throw.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/types.h"

namespace alphred {

struct PlanMapCell {
  float x_W_m = 0.0f, y_W_m = 0.0f;   // cell centre, world frame
  float height_m = 0.0f;
  float sigma_m = 0.0f;
};

inline constexpr double kPlanPathStep_s = 0.02;   // CoM / CoP sampling of the file

inline bool operator==(const PlanMapCell& a, const PlanMapCell& b) {
  return a.x_W_m == b.x_W_m && a.y_W_m == b.y_W_m && a.height_m == b.height_m && a.sigma_m == b.sigma_m;
}

struct PlanPathPoint {
  double t_s = 0.0;             // plan time
  Vec3 p_W_m = Vec3::Zero();
  bool operator==(const PlanPathPoint&) const = default;
};

struct PlanStepW {
  double liftoff_s = 0.0, touchdown_s = 0.0;   // plan time
  Vec3 nominal_W_m = Vec3::Zero();     // the footstep planner's (D (3.25))
  Vec3 adjusted_W_m = Vec3::Zero();    // the vision adjuster's: the NLP's target p* (D (3.30))
  Vec3 optimized_W_m = Vec3::Zero();   // where the plan puts the foot
  double alpha = 1.0;                  // the adjuster's score, in [0, 1]
  bool operator==(const PlanStepW&) const = default;
};

struct PlanFootW {
  Vec3 p0_W_m = Vec3::Zero();          // where the foot stands at the plan's start
  std::vector<PlanStepW> steps;        // at most 2 (the record's)
  bool operator==(const PlanFootW&) const = default;
};

// The file's content: a PlanRecord seen from W.
struct PlanRecordW {
  int index = 0;
  double t_request_s = 0.0, t_ready_s = 0.0, t_start_s = 0.0;   // simulated time
  double solve_ms = 0.0;
  int iterations = 0;
  bool used = false;
  std::string status = "ok";
  Vec3 origin_W_m = Vec3::Zero();   // frame P in W
  double yaw_W_rad = 0.0;
  double duration_s = 0.0;          // plan horizon T
  std::vector<PlanPathPoint> com_W;   // t = 0, dt, ..., and T
  std::vector<PlanPathPoint> cop_W;   // same times; z: the CoP height of the segment
  std::array<PlanFootW, kNumLimbs> feet{};
  std::vector<PlanMapCell> map;

  bool operator==(const PlanRecordW&) const = default;
};

// "plan_007.json" for index 7 (three digits at least).
std::string PlanFileName(int index);

// Removes dir/plan_*<extension> (e.g. ".json", ".png"), and dir itself if it is left empty.
void RemovePlanFiles(const std::string& dir, const std::string& extension);

// The JSON text. Numbers are written in the shortest form that reads back the same (doubles
// as doubles, the map's floats as floats); non-finite numbers are written as null and read
// back as NaN (JSON has no infinity).
std::string PlanRecordJson(const PlanRecordW& plan);

// Writes PlanRecordJson(plan) to `path` atomically (temporary file, then rename).
bool WritePlanRecordJson(const std::string& path, const PlanRecordW& plan);

// Reads a file written by WritePlanRecordJson. Strict: a missing or unknown field, a wrong
// type or a list of the wrong length throws ConfigError(path, "<field path>", problem),
// e.g. "plans/plan_003.json: feet[2].steps[0].alpha: expected a number".
PlanRecordW ReadPlanRecordJson(const std::string& path);

}  // namespace alphred

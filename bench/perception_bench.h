// Timing of the perception pipeline on recorded inputs (not a test: times are measured, never
// asserted; `alphred bench perception` and `alphred bench plan` call it): the elevation-map
// update of one depth frame, and the vision adjustment of the 8 footholds of a plan (2 steps
// per foot, D 3.4), replayed in recording order `repeats` times on a fresh map each pass.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "estimate/body_state.h"
#include "hal/depth_image.h"
#include "model/robot_model.h"
#include "perception/elevation_map.h"
#include "perception/foothold_adjuster.h"

namespace alphred::perception {

inline constexpr int kBenchFootholds = 8;

// One recorded planning instant: a depth frame, the body pose it was seen from, and the
// nominal footholds a plan would adjust after fusing it.
struct RecordedPerceptionInput {
  std::unique_ptr<hal::DepthImage> frame;
  BodyState body;
  std::array<FootholdRequest, kBenchFootholds> footholds{};
};

struct TimingStats {
  double median_us = 0.0;
  double p99_us = 0.0;
  int samples = 0;
};

// Median and p99 of `us` (0 without samples).
TimingStats Summarize(std::vector<double> us);

struct PerceptionBenchResult {
  TimingStats map_update;      // one frame fused (recentre included)
  TimingStats adjust;          // 8 footholds
  double points_per_frame = 0.0;     // valid returns per frame, mean
  double moved_fraction = 0.0;       // adjusted footholds that moved
  double no_safe_fraction = 0.0;     // ... for which no safe cell was found (kNoSafeCell)
  double unseen_fraction = 0.0;      // ... on ground not seen yet (kUnseen)
  double mean_alpha = 0.0;
};

PerceptionBenchResult RunPerceptionBench(const std::vector<RecordedPerceptionInput>& inputs,
                                         const ElevationMapConfig& map_config,
                                         const FootholdAdjusterConfig& adjuster_config, int repeats);

// The 8 nominal footholds used by the benchmark when no planner supplies them: for each leg,
// the mode's nominal foot position (ModePose::foot_pos_B_m, x-y, yaw-rotated) carried ahead
// by the body's velocity over one and two gait periods `period_s`, on the plane z = r_foot;
// the hip at the same displacement, at the body's height; reach `reach_m`.
std::array<FootholdRequest, kBenchFootholds> NominalFootholds(const RobotModel& robot, const ModePose& pose,
                                                              const BodyState& body, double period_s,
                                                              double reach_m);

}  // namespace alphred::perception

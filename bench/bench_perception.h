// `alphred bench perception`: runs a scenario with the depth camera (default
// scenarios/perception_trot.yaml) closed loop, records every depth frame with the true body
// pose and the 8 nominal footholds of a plan at that instant, and replays them to the
// elevation map and the vision footstep adjuster (perception/perception_bench.h); also times
// the simulated camera's ray casts per frame.
#pragma once

#include <string>
#include <vector>

#include "core/json.h"
#include "bench/perception_bench.h"

namespace alphred::app {

struct BenchPerceptionOptions {
  std::string scenario;   // default: <repo>/scenarios/perception_trot.yaml
  int repeats = 5;        // replays of the recording
  bool quiet = false;
};

// The recording both `bench perception` and `bench plan` replay.
struct PerceptionRecording {
  std::vector<perception::RecordedPerceptionInput> inputs;
  perception::ElevationMapConfig map_config;          // the camera's noise figure
  perception::FootholdAdjusterConfig adjuster_config;  // from the robot
  std::vector<double> camera_us;                       // the ray casts of each frame
  int width_px = 0, height_px = 0;
  double rate_hz = 0.0;
};

// Runs `scenario` (which must have a camera: block; ConfigError otherwise) and records it.
PerceptionRecording RecordPerception(const std::string& scenario);

int BenchPerception(const BenchPerceptionOptions& options, Json* cases);

}  // namespace alphred::app

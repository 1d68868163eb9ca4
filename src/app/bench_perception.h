// `alphred bench perception`: runs a scenario with the depth camera (default
// scenarios/perception_trot.yaml) closed loop, records every depth frame with the true body
// pose and the 8 nominal footholds of a plan at that instant, and replays them to the
// elevation map and the vision footstep adjuster (perception/perception_bench.h); also times
// the simulated camera's ray casts per frame.
#pragma once

#include <string>

#include "core/json_writer.h"

namespace alphred::app {

struct BenchPerceptionOptions {
  std::string scenario;   // default: <repo>/scenarios/perception_trot.yaml
  int repeats = 5;        // replays of the recording
  bool quiet = false;
};

int BenchPerception(const BenchPerceptionOptions& options, JsonWriter* json);

}  // namespace alphred::app

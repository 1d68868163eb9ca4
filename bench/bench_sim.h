// `alphred bench sim`: physics plus the HAL at 1 kHz on the standing scenario, no controller
// (the HAL's motor-level PD holds the nominal pose), single-threaded.
#pragma once

#include <string>

#include "core/json.h"

namespace alphred::app {

struct BenchSimOptions {
  std::string scenario;          // default: <repo>/scenarios/stand.yaml
  double sim_seconds = 10.0;     // per repetition
  int repetitions = 5;
};

// Appends its cases to `cases` (a JSON array) and a table to stdout unless quiet.
// Returns 0, or 2 for a bad scenario.
int BenchSim(const BenchSimOptions& options, Json* cases, bool quiet);

}  // namespace alphred::app

// summary.json (DESIGN.md "Public contracts"): written whole or not at all.
#pragma once

#include <string>

#include "runtime/simulation.h"

namespace alphred::app {

// interrupted: the run was stopped by SIGINT / SIGTERM before its end (issue 15 item 6).
std::string SummaryJson(const Simulation& sim, double wall_time_s, bool interrupted = false);

}  // namespace alphred::app

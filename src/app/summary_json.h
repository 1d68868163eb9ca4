// summary.json (DESIGN.md "Public contracts"): written whole or not at all.
#pragma once

#include <string>

#include "runtime/simulation.h"

namespace alphred::app {

std::string SummaryJson(const Simulation& sim, double wall_time_s);

}  // namespace alphred::app

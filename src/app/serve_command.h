// `alphred serve SCENARIO.yaml [--realtime] [--teleop [ADDR:]PORT] [--out DIR] [--duration S]`
#pragma once

#include "app/cli.h"

namespace alphred::app {

// Exit status: 0 success, 1 run failure (fell, simulation failed, cannot write), 2 bad input
// (scenario, options, a teleop port that cannot be bound), 128 + signal when interrupted.
CommandRunner SetUpServeCommand(Arguments& sub);

}  // namespace alphred::app

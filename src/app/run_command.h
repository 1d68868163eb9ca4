// `alphred run SCENARIO.yaml [--out DIR] [--video] [--plots] [--quiet]`
#pragma once

#include "app/cli.h"

namespace alphred::app {

// Exit status: 0 success, 1 run failure (the robot fell, or the simulator failed), 2 bad input.
CommandRunner SetUpRunCommand(Arguments& sub);

}  // namespace alphred::app

// `alphred run SCENARIO.yaml [--out DIR] [--video] [--plots] [--quiet]`
#pragma once

namespace alphred::app {

// Exit status: 0 success, 1 run failure (the robot fell, or the simulator failed), 2 bad input.
int RunCommand(int argc, char** argv);

}  // namespace alphred::app

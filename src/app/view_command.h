// `alphred view SCENARIO.yaml`: the scenario in an interactive MuJoCo window, in real time.
#pragma once

namespace alphred::app {
int ViewCommand(int argc, char** argv);
}  // namespace alphred::app

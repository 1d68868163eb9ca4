// `alphred view SCENARIO.yaml`: the scenario in an interactive MuJoCo window, in real time.
#pragma once

#include "app/cli.h"

namespace alphred::app {
CommandRunner SetUpViewCommand(Arguments& sub);
}  // namespace alphred::app

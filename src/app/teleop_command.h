// `alphred teleop HOST:PORT [--keyboard | --gamepad DEV]`: the operator's client (docs/teleop.md).
#pragma once

#include "app/cli.h"

namespace alphred::app {

// Exit status: 0 the operator quit; 1 the connection could not be made or the device failed;
// 2 bad input.
CommandRunner SetUpTeleopCommand(Arguments& sub);

}  // namespace alphred::app

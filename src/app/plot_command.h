// `alphred plot DIR|LOG.csv [--out DIR]`
#pragma once

#include "app/cli.h"

namespace alphred::app {
CommandRunner SetUpPlotCommand(Arguments& sub);
}  // namespace alphred::app

// `alphred plot DIR|LOG.csv [--out DIR]`
#pragma once

#include "app/cli.h"

namespace alphred::app {
CommandRunner SetUpPlotCommand(CLI::App& sub);
}  // namespace alphred::app

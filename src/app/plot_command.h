// `alphred plot DIR|LOG.csv [--out DIR]`
#pragma once

namespace alphred::app {
int PlotCommand(int argc, char** argv);
}  // namespace alphred::app

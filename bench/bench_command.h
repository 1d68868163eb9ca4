// `alphred bench PART [--json] [--scenario FILE] [--samples N]`: benchmarks on recorded or
// fixed inputs (DESIGN.md), each part a subcommand (sim, mpc, plan, perception). Each case
// reports median and p99 per measured quantity, in microseconds.
#pragma once

#include "app/cli.h"

namespace alphred::app {
CommandRunner SetUpBenchCommand(Arguments& bench);
}  // namespace alphred::app

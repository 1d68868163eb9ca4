// `alphred sweep SWEEP.yaml [--executor local|slurm] [--jobs N] [--dry-run] [--out DIR]`
// (DESIGN.md "alphred sweep", docs/sweeps.md).
#pragma once

#include "app/cli.h"

namespace alphred::app {

// Exit status: 0 the sweep ran (falls and crashed runs are results, reported in the tables),
// 1 it could not finish (Slurm timeout or submission failure, results or plots not written),
// 2 bad input (the message names the file, the key and the problem; nothing is written).
CommandRunner SetUpSweepCommand(Arguments& sub);

}  // namespace alphred::app

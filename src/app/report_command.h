// `alphred report`: runs a fixed list of scenarios with both locomotion controllers and writes
// a results table (docs/results.md), the comparison of issue 4 (D 4.2.2, D 6.1).
#pragma once

#include "app/cli.h"

namespace alphred::app {
CommandRunner SetUpReportCommand(Arguments& sub);
}  // namespace alphred::app

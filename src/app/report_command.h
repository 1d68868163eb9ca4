// `alphred report`: runs a fixed list of scenarios with both locomotion controllers and writes
// a results table (docs/results.md), the comparison of issue 4 (D 4.2.2, D 6.1).
#pragma once

namespace alphred::app {
int ReportCommand(int argc, char** argv);
}  // namespace alphred::app

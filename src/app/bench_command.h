// `alphred bench PART [--json]`: benchmarks on recorded or fixed inputs (DESIGN.md). Each
// case reports median and p99 per measured quantity, in microseconds.
#pragma once

namespace alphred::app {
int BenchCommand(int argc, char** argv);
}  // namespace alphred::app

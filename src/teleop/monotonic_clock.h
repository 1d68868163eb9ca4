// The teleop loop's clock: CLOCK_MONOTONIC in seconds (a vDSO call on Linux, no system call).
// The server stamps frames with it and TeleopCommandSource ages them with it.
#pragma once

#include <time.h>

namespace alphred::teleop {

inline double MonotonicSeconds() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace alphred::teleop

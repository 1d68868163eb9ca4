// Wall-clock durations of a loop's calls, in a buffer sized once for the whole run, with
// median / p99 / max for summaries.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "core/order_stats.h"

namespace alphred {

struct TimingBuffer {
  std::vector<float> us;   // sized at configuration; Record() never grows it
  std::size_t count = 0;   // calls recorded (may exceed us.size(): the excess is not kept)

  void Reserve(std::size_t n) { us.assign(n, 0.0f); }
  void Record(double v) {
    if (count < us.size()) us[count] = static_cast<float>(v);
    ++count;
  }
  // Median, p99 and max in microseconds of the kept samples (0 without samples). Allocates.
  void Stats(double* median, double* p99, double* max) const {
    const std::size_t n = std::min(count, us.size());
    const OrderStats s = OrderStatsOf(std::vector<float>(us.begin(), us.begin() + static_cast<long>(n)));
    *median = s.median;
    *p99 = s.p99;
    *max = s.max;
  }
};

}  // namespace alphred

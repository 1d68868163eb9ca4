// Order statistics of a set of samples (timings, torques) for benchmarks, summaries and
// reports: the nearest-rank percentile, and the median / p99 / max every timing table quotes.
// They sort a copy: they allocate, never for the control cycle.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace alphred {

// Nearest-rank percentile: the smallest sample with at least a fraction q of the samples at
// or below it (q in (0, 1]); 0 without samples.
template <typename T>
double Percentile(std::vector<T> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double rank = std::ceil(q * static_cast<double>(v.size()));
  const std::size_t i = rank < 1.0 ? 0 : std::min(v.size() - 1, static_cast<std::size_t>(rank) - 1);
  return static_cast<double>(v[i]);
}

struct OrderStats {
  double median = 0.0;   // the upper median, v[n / 2] of the sorted samples
  double p99 = 0.0;      // nearest rank
  double max = 0.0;
  std::size_t samples = 0;
};

template <typename T>
OrderStats OrderStatsOf(std::vector<T> v) {
  OrderStats s;
  s.samples = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  s.median = static_cast<double>(v[n / 2]);
  s.p99 = static_cast<double>(v[std::min(n - 1, static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(n))) - 1)]);
  s.max = static_cast<double>(v.back());
  return s;
}

}  // namespace alphred

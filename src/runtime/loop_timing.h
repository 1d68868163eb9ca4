// LoopTiming: how well one loop kept its schedule against the wall clock (summary.json
// `loops`, DESIGN.md): the runs, the achieved rate, deadline misses and the period error.
//   period error  |(wall time between two consecutive runs) - (the scheduled interval)|, us;
//                 the scheduled interval is the simulated time between them for the units of
//                 the paced stack, the nominal period for a free-running loop (teleop).
//   deadline miss a run that started later than its scheduled wall time + one nominal period.
// A fixed histogram (1 us bins up to kBins us, the rest in one bin with the exact max kept)
// gives p50 / p99 / max over any run length without growing: Record() allocates nothing.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace alphred {

struct LoopTimingStats {
  double rate_hz = 0.0;           // runs / wall seconds between the first and the last run
  double nominal_rate_hz = 0.0;
  std::uint64_t runs = 0;
  std::uint64_t deadline_misses = 0;
  double p50_us = 0.0, p99_us = 0.0, max_us = 0.0;   // period error
};

class LoopTiming {
 public:
  static constexpr int kBins = 50000;   // 50 ms at 1 us
  explicit LoopTiming(double nominal_rate_hz = 1.0) : nominal_hz_(nominal_rate_hz), bins_(kBins + 1, 0) {}

  // A run began at wall time wall_s, scheduled at scheduled_wall_s (its release); the loop's
  // own scheduled interval since its previous run is interval_s (<= 0: the nominal period).
  void Record(double wall_s, double scheduled_wall_s, double interval_s = 0.0) {
    if (runs_ == 0) first_s_ = wall_s;
    if (runs_ > 0) {
      const double expect = interval_s > 0.0 ? interval_s : 1.0 / nominal_hz_;
      const double err_us = std::abs((wall_s - last_s_) - expect) * 1e6;
      const int bin = std::isfinite(err_us) ? static_cast<int>(std::min<double>(err_us, kBins)) : kBins;
      ++bins_[bin];
      max_us_ = std::max(max_us_, err_us);
      ++errors_;
    }
    if (wall_s > scheduled_wall_s + 1.0 / nominal_hz_) ++misses_;
    last_s_ = wall_s;
    ++runs_;
  }

  LoopTimingStats Stats() const {
    LoopTimingStats s;
    s.nominal_rate_hz = nominal_hz_;
    s.runs = runs_;
    s.deadline_misses = misses_;
    s.rate_hz = runs_ > 1 && last_s_ > first_s_ ? static_cast<double>(runs_ - 1) / (last_s_ - first_s_) : 0.0;
    s.p50_us = Quantile(0.5);
    s.p99_us = Quantile(0.99);
    s.max_us = max_us_;
    return s;
  }

 private:
  // Nearest rank over the histogram, at the upper edge of its bin (the overflow bin: the max).
  double Quantile(double q) const {
    if (errors_ == 0) return 0.0;
    const auto rank = static_cast<std::uint64_t>(std::max(1.0, std::ceil(q * static_cast<double>(errors_))));
    std::uint64_t seen = 0;
    for (int i = 0; i < kBins; ++i) {
      seen += bins_[static_cast<std::size_t>(i)];
      if (seen >= rank) return std::min<double>(i + 1, max_us_);
    }
    return max_us_;
  }

  double nominal_hz_;
  std::vector<std::uint32_t> bins_;
  std::uint64_t runs_ = 0, misses_ = 0, errors_ = 0;
  double first_s_ = 0.0, last_s_ = 0.0, max_us_ = 0.0;
};

}  // namespace alphred

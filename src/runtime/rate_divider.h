// Runs a loop of rate_hz on a clock of period tick_s, in lockstep: the loop is due on tick k
// when floor(k * rate * tick) increases (tick 0 always). A 700 Hz loop on the 1 kHz HAL clock
// thus runs 700 times per simulated second, at 1 or 2 ms intervals, identically every run.
#pragma once

#include <cmath>

namespace alphred {

class RateDivider {
 public:
  RateDivider(double rate_hz, double tick_s) : ratio_(rate_hz * tick_s) {}
  bool Due(long tick) const {
    if (tick == 0) return true;
    return Count(tick) != Count(tick - 1);
  }
  // Runs at most once per tick: a rate above the clock's runs at the clock's.
  double ratio() const { return ratio_ > 1.0 ? 1.0 : ratio_; }

 private:
  long Count(long tick) const {
    return static_cast<long>(std::floor(static_cast<double>(tick) * ratio() + 1e-9));
  }
  double ratio_;
};

}  // namespace alphred

#include "sim/contact_switch.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace alphred::sim {
namespace {

int Ticks(double s, double tick_s) { return static_cast<int>(std::lround(s / tick_s)); }

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::runtime_error("sensors: " + what);
}

}  // namespace

ContactSwitch::ContactSwitch(const hal::SensorConfig& c, double tick_s, std::uint32_t seed, std::uint32_t stream) {
  const double max_delay_s = (kMaxDelayTicks - 1) * tick_s;
  Require(c.contact_delay_s >= 0 && c.contact_delay_s <= max_delay_s,
          "contact_delay_s must be within [0, " + std::to_string(max_delay_s) + "] s");
  Require(c.contact_touchdown_delay_s >= 0 && c.contact_touchdown_delay_s <= 1.0,
          "contact_touchdown_delay_s must be within [0, 1] s");
  Require(c.contact_false_swing_fraction >= 0 && c.contact_false_swing_fraction <= 1,
          "contact_false_swing_fraction must be within [0, 1]");
  Require(c.contact_false_pulse_s >= 0 && c.contact_false_pulse_s <= 1.0, "contact_false_pulse_s must be within [0, 1] s");
  const auto [lo, hi] = c.contact_false_pulse_start_s;
  Require(lo >= 0 && hi >= lo && hi <= 10.0, "contact_false_pulse_start_s must be [lo, hi] with 0 <= lo <= hi <= 10 s");
  delay_ticks_ = Ticks(c.contact_delay_s, tick_s);
  touchdown_ticks_ = Ticks(c.contact_touchdown_delay_s, tick_s);
  fraction_ = c.contact_false_swing_fraction;
  pulse_ticks_ = Ticks(c.contact_false_pulse_s, tick_s);
  start_lo_ticks_ = Ticks(lo, tick_s);
  start_hi_ticks_ = Ticks(hi, tick_s);
  // Its own stream per foot: faults never shift the IMU noise of the same seed.
  std::seed_seq seq{seed, 0xC0A7AC7u, stream};
  rng_.seed(seq);
}

void ContactSwitch::Reset(bool closed) {
  history_.fill(closed);
  closed_for_ = closed ? touchdown_ticks_ + 1 : 0;
  fault_free_ = reading_ = closed;
  pulse_start_ = pulse_end_ = -1;
  pulse_active_ = false;
}

bool ContactSwitch::Step(bool raw_closed) {
  ++tick_;
  history_[tick_ % kMaxDelayTicks] = raw_closed;
  const bool delayed = history_[(tick_ - delay_ticks_ + 1000L * kMaxDelayTicks) % kMaxDelayTicks];
  closed_for_ = delayed ? closed_for_ + 1 : 0;
  const bool fault_free = delayed && closed_for_ > touchdown_ticks_;
  if (fault_free_ && !fault_free) {   // a swing starts
    ++swings_;
    if (fraction_ > 0.0) {
      const bool pulse = std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < fraction_;
      const int start = std::uniform_int_distribution<int>(start_lo_ticks_, start_hi_ticks_)(rng_);
      // Starts at least one tick into the swing: a pulse on the opening edge itself would
      // only look like a late opening.
      if (pulse && pulse_ticks_ > 0) pulse_start_ = tick_ + std::max(start, 1);
    }
  }
  if (fault_free && !fault_free_) pulse_start_ = -1;   // the swing ended before its pulse
  fault_free_ = fault_free;
  if (pulse_start_ >= 0 && tick_ >= pulse_start_) {
    pulse_active_ = true;
    pulse_end_ = tick_ + pulse_ticks_;
    pulse_start_ = -1;
    ++false_pulses_;
  }
  if (pulse_active_ && tick_ >= pulse_end_) pulse_active_ = false;
  reading_ = fault_free || pulse_active_;
  return reading_;
}

}  // namespace alphred::sim

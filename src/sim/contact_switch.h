// ContactSwitch: one foot switch of the simulated HAL (D 4.3.5), fed the true contact state
// each HAL tick and returning what the robot's switch would report.
//
// Reading r(k) for raw closure c(k) = (touch force > contact_threshold_n) at tick k:
//   d(k) = c(k - n_d)                              n_d = contact_delay_s / tick: ADC and bus
//   r0(k) = d(k) and d was high for the last n_t + 1 ticks   n_t = contact_touchdown_delay_s / tick
//   r(k) = r0(k) or (k in a false pulse)
// r0 is the fault-free reading: it closes n_d + n_t ticks after the foot is loaded and opens
// n_d ticks after it is unloaded. A swing is an interval where r0 is open; at each opening
// edge the switch draws, from its own seeded stream, whether this swing gets a false pulse
// (probability contact_false_swing_fraction) and when it starts (uniform in
// contact_false_pulse_start_s after the edge); the pulse lasts contact_false_pulse_s and is
// dropped if r0 closes before it starts. Pulses happen in swings and nowhere else.
//
// Step() allocates nothing and throws nothing.
#pragma once

#include <array>
#include <cstdint>
#include <random>

#include "hal/sensor_config.h"

namespace alphred::sim {

class ContactSwitch {
 public:
  static constexpr int kMaxDelayTicks = 200;

  // Throws std::runtime_error naming the field when a value is out of range (the scenario
  // loader has checked them by key before). `stream` separates the feet's random streams.
  ContactSwitch(const hal::SensorConfig& config, double tick_s, std::uint32_t seed, std::uint32_t stream);

  // Sets the whole history to `closed` (a robot that has stood, or hung, for a while).
  void Reset(bool closed);
  // One HAL tick with the raw closure now; returns the reading.
  bool Step(bool raw_closed);

  bool reading() const { return reading_; }
  bool in_false_pulse() const { return pulse_active_; }
  int swings() const { return swings_; }               // opening edges of r0 so far
  int false_pulses() const { return false_pulses_; }   // pulses that started so far

 private:
  std::array<bool, kMaxDelayTicks> history_{};
  long tick_ = 0;
  int delay_ticks_ = 0;
  int touchdown_ticks_ = 0;
  int closed_for_ = 0;        // consecutive ticks d has been high
  bool fault_free_ = false;   // r0 of the last tick
  bool reading_ = false;
  double fraction_ = 0.0;
  int pulse_ticks_ = 0;
  int start_lo_ticks_ = 0, start_hi_ticks_ = 0;
  long pulse_start_ = -1;     // tick a pending pulse starts, -1 if none
  long pulse_end_ = -1;       // first tick after the active pulse
  bool pulse_active_ = false;
  int swings_ = 0;
  int false_pulses_ = 0;
  std::mt19937_64 rng_;
};

}  // namespace alphred::sim

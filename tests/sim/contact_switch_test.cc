// The foot switch model on synthetic contact signals with known truth: a periodic gait of
// 250 ms stances and swings (1 ms ticks), so every swing, delay and pulse can be counted.
#include "sim/contact_switch.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace alphred::sim {
namespace {

constexpr double kTick = 0.001;

hal::SensorConfig Faults() {
  hal::SensorConfig c;
  c.contact_delay_s = 0.005;
  c.contact_touchdown_delay_s = 0.010;
  c.contact_false_swing_fraction = 0.1;
  c.contact_false_pulse_s = 0.02;
  c.contact_false_pulse_start_s = {0.02, 0.2};
  return c;
}

// Raw closure of a trot foot: closed for `stance` ticks, open for `swing` ticks, repeating.
bool Raw(long k, int stance, int swing) { return k % (stance + swing) < stance; }

std::vector<bool> Readings(ContactSwitch& s, long ticks, int stance, int swing) {
  std::vector<bool> out;
  s.Reset(true);
  for (long k = 1; k <= ticks; ++k) out.push_back(s.Step(Raw(k, stance, swing)));
  return out;
}

TEST(ContactSwitch, WithoutFaultsIsTheRawSignalDelayed) {
  hal::SensorConfig c;
  c.contact_delay_s = 0.005;
  ContactSwitch s(c, kTick, 1, 0);
  const std::vector<bool> r = Readings(s, 5000, 250, 250);
  for (long k = 1; k <= 5000; ++k) ASSERT_EQ(r[k - 1], Raw(std::max(k - 5, 1L), 250, 250)) << "tick " << k;
  EXPECT_EQ(s.false_pulses(), 0);
  EXPECT_EQ(s.swings(), 10);
}

TEST(ContactSwitch, TouchdownDelayDelaysClosingOnly) {
  hal::SensorConfig c;
  c.contact_delay_s = 0.005;
  c.contact_touchdown_delay_s = 0.010;
  ContactSwitch s(c, kTick, 1, 0);
  const std::vector<bool> r = Readings(s, 5000, 250, 250);
  // Reference: closes 5 + 10 ticks after the raw closure, opens 5 ticks after the raw opening.
  for (long k = 300; k <= 5000; ++k) {
    const long phase = k % 500;
    const bool expected = phase >= 15 && phase < 255;
    ASSERT_EQ(r[k - 1], expected) << "tick " << k;
  }
}

TEST(ContactSwitch, ClosuresShorterThanTheTouchdownDelayAreNeverReported) {
  hal::SensorConfig c;
  c.contact_delay_s = 0.0;
  c.contact_touchdown_delay_s = 0.010;
  ContactSwitch s(c, kTick, 1, 0);
  s.Reset(false);
  // 8 ms bounces 20 ms apart: none lasts the 10 ms the switch needs.
  for (long k = 1; k <= 1000; ++k) ASSERT_FALSE(s.Step(k % 20 < 8)) << "tick " << k;
}

TEST(ContactSwitch, FalsePulsesAtTheConfiguredRateInsideSwingsOnly) {
  const hal::SensorConfig c = Faults();
  ContactSwitch s(c, kTick, 7, 2);
  constexpr int kStance = 250, kSwing = 250, kCycles = 10000;
  const long ticks = static_cast<long>(kCycles) * (kStance + kSwing);
  s.Reset(true);
  // The fault-free reading r0 (closes 15 ticks after the raw closure, opens 5 after the
  // opening), as in TouchdownDelayDelaysClosingOnly.
  auto fault_free = [](long k) {
    const long phase = k % 500;
    return phase >= 15 && phase < 255;
  };
  int pulses = 0;
  long pulse_start = -1;
  for (long k = 1; k <= ticks; ++k) {
    const bool r = s.Step(Raw(k, kStance, kSwing));
    const bool r0 = fault_free(k);
    if (k < 15) continue;   // Reset(true) closed the switch at once
    if (r == r0) {
      if (pulse_start >= 0) {
        // A pulse just ended: 20 ticks long, starting 20..200 ticks after the swing began
        // (r0 opens at phase 255).
        EXPECT_EQ(k - pulse_start, 20) << "pulse at " << pulse_start;
        const long into_swing = pulse_start % 500 - 255;
        EXPECT_GE(into_swing, 20) << "pulse at " << pulse_start;
        EXPECT_LE(into_swing, 200) << "pulse at " << pulse_start;
        pulse_start = -1;
      }
      continue;
    }
    // The only allowed difference: reading closed while r0 is open, inside a swing.
    ASSERT_TRUE(r && !r0) << "tick " << k;
    if (pulse_start < 0) {
      pulse_start = k;
      ++pulses;
    }
  }
  EXPECT_EQ(pulses, s.false_pulses());
  // Binomial(10000, 0.1): std 30; 5 std is 150.
  EXPECT_NEAR(static_cast<double>(s.false_pulses()) / s.swings(), 0.1, 5 * std::sqrt(0.1 * 0.9 / kCycles));
  EXPECT_EQ(s.swings(), kCycles);
}

TEST(ContactSwitch, SwingsThatEndBeforeThePulseGetNone) {
  hal::SensorConfig c = Faults();
  c.contact_delay_s = 0.0;
  c.contact_touchdown_delay_s = 0.0;
  c.contact_false_swing_fraction = 1.0;
  c.contact_false_pulse_start_s = {0.05, 0.1};
  ContactSwitch s(c, kTick, 1, 0);
  // 30 ms swings (bounces) never last until a pulse could start.
  const std::vector<bool> r = Readings(s, 20000, 100, 30);
  for (long k = 1; k <= 20000; ++k) ASSERT_EQ(r[k - 1], Raw(k, 100, 30)) << "tick " << k;
  EXPECT_EQ(s.false_pulses(), 0);
  EXPECT_GT(s.swings(), 100);
}

TEST(ContactSwitch, StreamsAreDeterministicAndIndependent) {
  const hal::SensorConfig c = Faults();
  ContactSwitch a(c, kTick, 3, 0), b(c, kTick, 3, 0), other(c, kTick, 3, 1);
  const std::vector<bool> ra = Readings(a, 200000, 250, 250);
  EXPECT_EQ(ra, Readings(b, 200000, 250, 250));
  EXPECT_NE(ra, Readings(other, 200000, 250, 250));
  EXPECT_GT(a.false_pulses(), 0);
}

TEST(ContactSwitch, RejectsOutOfRangeSettings) {
  hal::SensorConfig c;
  c.contact_false_swing_fraction = 1.5;
  EXPECT_THROW(ContactSwitch(c, kTick, 1, 0), std::runtime_error);
  c = {};
  c.contact_delay_s = 0.5;
  EXPECT_THROW(ContactSwitch(c, kTick, 1, 0), std::runtime_error);
  c = {};
  c.contact_false_pulse_start_s = {0.2, 0.1};
  EXPECT_THROW(ContactSwitch(c, kTick, 1, 0), std::runtime_error);
  c = {};
  c.contact_touchdown_delay_s = -0.01;
  EXPECT_THROW(ContactSwitch(c, kTick, 1, 0), std::runtime_error);
}

}  // namespace
}  // namespace alphred::sim

// The slip detector on synthetic series of the pads' yaw error (m at the pad): a held grip
// with position noise of a documented standard deviation, then a slip that closes the
// commanded centimetre at a known speed. Detected within the bound the thresholds imply; no
// trip on noise alone over a long hold.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/config_error.h"
#include "task/slip_detector.h"

namespace alphred::task {
namespace {

// The noise the defaults are designed for (slip_detector.h): 0.3 mm at the pad, i.i.d. per
// 1 kHz sample (a 14-bit encoder on a 0.3 m lever is 0.1 mm; this is 3x that).
constexpr double kNoiseStdM = 0.0003;
constexpr double kHoldErrorM = 0.008;   // of the 0.01 m commanded inside, the face holds ~8 mm

struct Series {
  double t_slip_s;   // the slip starts (inf: none)
  double speed_mps;  // closure speed of the slipping pad
  int pad;
};

// Runs the detector from t = 0 (armed at 0) to t_end; returns the trip time (inf: none).
double RunSeries(SlipDetector& det, const Series& s, double t_end_s, std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, kNoiseStdM);
  const double dt = det.config().dt_s;
  det.Arm(0.0);
  for (int k = 0; k * dt <= t_end_s; ++k) {
    const double t = k * dt;
    std::array<double, 2> e{kHoldErrorM + noise(rng), kHoldErrorM + 0.0005 + noise(rng)};
    if (t >= s.t_slip_s) e[s.pad] -= std::min(kHoldErrorM, s.speed_mps * (t - s.t_slip_s));
    if (det.Update(t, e) == SlipState::kSlipped) return t;
  }
  return INFINITY;
}

TEST(SlipDetector, DetectsASlipWithinTheBoundOfItsThresholds) {
  SlipDetector det;
  const SlipDetectorConfig& c = det.config();
  std::mt19937 rng(5);
  for (double speed : {0.01, 0.05, 0.2, 1.0}) {
    for (int pad : {0, 1}) {
      for (int trial = 0; trial < 20; ++trial) {
        const Series s{0.5, speed, pad};
        const double t = RunSeries(det, s, 2.0, rng);
        // Worst case: the closure threshold reached with the noise 4 sigma against it, then
        // the debounce, one sample.
        const double bound = (c.closure_m + 4 * kNoiseStdM) / speed + c.debounce_s + c.dt_s;
        ASSERT_TRUE(std::isfinite(t)) << "speed " << speed;
        EXPECT_GE(t, s.t_slip_s) << "tripped before the slip";
        EXPECT_LE(t - s.t_slip_s, bound) << "speed " << speed;
        EXPECT_EQ(det.slipped_pad(), pad);
      }
    }
  }
}

TEST(SlipDetector, FastSlipTripsOnTheRateBeforeTheClosureThreshold) {
  // At 0.2 m/s the closure passes rate_min_closure (1.5 mm) after 7.5 ms with a rate of
  // 0.075 m/s over the window, so the debounce runs from then: a trip at ~17.5 ms, before the
  // 15 ms + 10 ms the closure threshold alone would take.
  SlipDetector det;
  std::mt19937 rng(9);
  const double t = RunSeries(det, Series{0.5, 0.2, 0}, 2.0, rng);
  EXPECT_LT(t - 0.5, det.config().closure_m / 0.2 + det.config().debounce_s);
}

TEST(SlipDetector, NoFalseTripOnNoiseAlone) {
  SlipDetector det;
  std::mt19937 rng(77);
  for (int trial = 0; trial < 20; ++trial) {
    EXPECT_FALSE(std::isfinite(RunSeries(det, Series{INFINITY, 0.0, 0}, 30.0, rng))) << "trial " << trial;
    EXPECT_EQ(det.state(), SlipState::kHolding);
  }
}

TEST(SlipDetector, StatesAndBadInput) {
  SlipDetector det;
  EXPECT_EQ(det.Update(0.0, {0.008, 0.008}), SlipState::kDisarmed);
  det.Arm(0.0);
  EXPECT_EQ(det.Update(0.0, {0.008, 0.008}), SlipState::kArming);
  for (int k = 1; k < 60; ++k) det.Update(0.001 * k, {0.008, 0.008});
  EXPECT_EQ(det.state(), SlipState::kHolding);
  EXPECT_EQ(det.Update(0.06, {0.008, NAN}), SlipState::kSlipped);
  EXPECT_EQ(det.slipped_pad(), 1);
  EXPECT_EQ(det.Update(0.061, {0.008, 0.008}), SlipState::kSlipped);   // latched
  SlipDetectorConfig bad;
  bad.rate_window_s = 1.0;   // over the ring's capacity at 1 kHz
  EXPECT_THROW(SlipDetector{bad}, ConfigError);
  bad = SlipDetectorConfig{};
  bad.closure_m = 0.0;
  EXPECT_THROW(SlipDetector{bad}, ConfigError);
}

}  // namespace
}  // namespace alphred::task

// Grip slip detection for the pseudo force-position control of D 5.2.2: the pads' yaw is
// commanded 1 cm inside the box face, so while the box is held each pad stands off its target
// by a steady error (the face stops it). When the box slips out, the face gives way and the
// position loop closes that centimetre: the pad's error shrinks. D: "the end-effectors will
// move 1 cm inwards and the robot will know the package slipped."
//
// Input per pad and cycle: e = L (q1_cmd - q1) s, the yaw position error carried to the pad
// (m, L the lever of task/clamp_force.h, s its press sign so e > 0 while pressing). Armed with
// the errors of a held grip e_0 (the mean over the first arm_window_s), the closure
//   c(t) = e_0 - e(t)   (m, > 0: the pad moved further into where the face was)
// and its rate over a window of W = rate_window_s, cdot = (c(t) - c(t - W)) / W, trip a slip
// when, for debounce_s without a break, either
//   c > closure_m                                      (most of the way to the 1 cm), or
//   cdot > closure_rate_mps and c > rate_min_closure_m (closing fast, already clear of noise).
// Noise: with i.i.d. position noise of standard deviation sigma on e, c has sigma (plus
// sigma / sqrt(n) from e_0) and cdot has sqrt(2) sigma / W; the defaults sit at 10 sigma and
// 5 sigma (c) for sigma = 0.3 mm, and cdot's noise is 0.021 m/s (docs/manipulation_estimators.md).
// Fixed capacity, no allocation.
#pragma once

#include <array>

#include "core/types.h"

namespace alphred::task {

struct SlipDetectorConfig {
  double dt_s = 0.001;                 // the update period (a fixed-rate loop)
  double arm_window_s = 0.05;          // e_0: the mean error over this long after Arm()
  double closure_m = 0.003;            // of the commanded 0.01 m
  double closure_rate_mps = 0.05;
  double rate_min_closure_m = 0.0015;
  double rate_window_s = 0.02;         // W; at most kMaxWindowSamples * dt_s
  double debounce_s = 0.01;
};

enum class SlipState { kDisarmed, kArming, kHolding, kSlipped };
const char* ToString(SlipState state);

class SlipDetector {
 public:
  static constexpr int kMaxWindowSamples = 256;

  // Throws ConfigError("slip_detector", field) when the config is out of range.
  explicit SlipDetector(const SlipDetectorConfig& config = {});

  // Starts watching a new grip at time t_s (the errors of the next arm_window_s become e_0).
  void Arm(double t_s);
  void Disarm() { state_ = SlipState::kDisarmed; }

  // One cycle: the two pads' errors e (m). Returns the state after it; kSlipped latches until
  // Arm(). A non-finite error counts as a slip of that pad (the reading cannot be trusted).
  SlipState Update(double t_s, const std::array<double, 2>& e_pad_m);

  SlipState state() const { return state_; }
  double slip_time_s() const { return slip_time_s_; }   // when kSlipped was reached
  int slipped_pad() const { return slipped_pad_; }      // 0 or 1, -1 before a slip
  double closure_m(int pad) const { return closure_[pad]; }
  double closure_rate_mps(int pad) const { return rate_[pad]; }
  const SlipDetectorConfig& config() const { return config_; }

 private:
  SlipDetectorConfig config_;
  int window_ = 1;         // W in samples
  int arm_samples_ = 1;
  int debounce_samples_ = 1;
  SlipState state_ = SlipState::kDisarmed;
  double t_arm_s_ = 0.0;
  int n_arm_ = 0;
  std::array<double, 2> e0_{}, sum_{}, closure_{}, rate_{};
  std::array<int, 2> over_{};
  std::array<std::array<double, kMaxWindowSamples + 1>, 2> history_{};   // closures, a ring
  int head_ = 0, filled_ = 0;
  double slip_time_s_ = 0.0;
  int slipped_pad_ = -1;
};

}  // namespace alphred::task

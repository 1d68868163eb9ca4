#include "task/slip_detector.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/config_error.h"

namespace alphred::task {
namespace {

void Require(bool ok, const char* field, double value) {
  if (!ok) throw ConfigError("slip_detector", field, "out of range: " + std::to_string(value));
}

int Samples(double duration_s, double dt_s) { return std::max(1, static_cast<int>(std::lround(duration_s / dt_s))); }

}  // namespace

const char* ToString(SlipState state) {
  switch (state) {
    case SlipState::kDisarmed: return "disarmed";
    case SlipState::kArming: return "arming";
    case SlipState::kHolding: return "holding";
    case SlipState::kSlipped: return "slipped";
  }
  return "?";
}

SlipDetector::SlipDetector(const SlipDetectorConfig& config) : config_(config) {
  Require(config.dt_s > 0.0 && std::isfinite(config.dt_s), "dt_s", config.dt_s);
  Require(config.arm_window_s >= config.dt_s, "arm_window_s", config.arm_window_s);
  Require(config.closure_m > 0.0, "closure_m", config.closure_m);
  Require(config.closure_rate_mps > 0.0, "closure_rate_mps", config.closure_rate_mps);
  Require(config.rate_min_closure_m >= 0.0, "rate_min_closure_m", config.rate_min_closure_m);
  Require(config.rate_window_s >= config.dt_s && config.rate_window_s <= kMaxWindowSamples * config.dt_s,
          "rate_window_s", config.rate_window_s);
  Require(config.debounce_s >= 0.0, "debounce_s", config.debounce_s);
  window_ = Samples(config.rate_window_s, config.dt_s);
  arm_samples_ = Samples(config.arm_window_s, config.dt_s);
  debounce_samples_ = std::max(1, Samples(config.debounce_s, config.dt_s));
}

void SlipDetector::Arm(double t_s) {
  state_ = SlipState::kArming;
  t_arm_s_ = t_s;
  n_arm_ = 0;
  sum_ = {};
  closure_ = {};
  rate_ = {};
  over_ = {};
  head_ = 0;
  filled_ = 0;
  slipped_pad_ = -1;
}

SlipState SlipDetector::Update(double t_s, const std::array<double, 2>& e_pad_m) {
  if (state_ == SlipState::kDisarmed || state_ == SlipState::kSlipped) return state_;
  for (int p = 0; p < 2; ++p) {
    if (!std::isfinite(e_pad_m[p])) {
      state_ = SlipState::kSlipped;
      slip_time_s_ = t_s;
      slipped_pad_ = p;
      return state_;
    }
  }
  if (state_ == SlipState::kArming) {
    for (int p = 0; p < 2; ++p) sum_[p] += e_pad_m[p];
    if (++n_arm_ >= arm_samples_) {
      for (int p = 0; p < 2; ++p) e0_[p] = sum_[p] / n_arm_;
      state_ = SlipState::kHolding;
    }
    return state_;
  }
  // Ring of the last window_ + 1 closures per pad: the rate over exactly W.
  const int size = window_ + 1;
  head_ = (head_ + 1) % size;
  filled_ = std::min(filled_ + 1, size);
  for (int p = 0; p < 2; ++p) {
    closure_[p] = e0_[p] - e_pad_m[p];
    history_[p][head_] = closure_[p];
    rate_[p] = filled_ == size ? (closure_[p] - history_[p][(head_ + 1) % size]) / (window_ * config_.dt_s) : 0.0;
    const bool tripping = closure_[p] > config_.closure_m ||
                          (rate_[p] > config_.closure_rate_mps && closure_[p] > config_.rate_min_closure_m);
    over_[p] = tripping ? over_[p] + 1 : 0;
    if (over_[p] >= debounce_samples_ && state_ != SlipState::kSlipped) {
      state_ = SlipState::kSlipped;
      slip_time_s_ = t_s;
      slipped_pad_ = p;
    }
  }
  return state_;
}

}  // namespace alphred::task

#include "task/auto_clamp.h"

#include <algorithm>
#include <cmath>

namespace alphred::task {

const char* ToString(AutoClampState state) {
  switch (state) {
    case AutoClampState::kIdle: return "idle";
    case AutoClampState::kClosing: return "closing";
    case AutoClampState::kRaising: return "raising";
    case AutoClampState::kClamped: return "clamped";
    case AutoClampState::kFailed: return "failed";
  }
  return "?";
}

void AutoClamp::Start(double t_s) {
  state_ = AutoClampState::kClosing;
  t0_s_ = t_s;
  t_contact_s_ = t_clamped_s_ = t_both_s_ = -1.0;
  cap_nm_ = config_.initial_cap_nm;
  clamp_cap_nm_ = 0.0;
  peak_m_ = 0.0;
  at_peak_m_ = {0.0, 0.0};
  flexed_pad_ = -1;
  failure_ = "";
}

AutoClampState AutoClamp::Update(double t_s, double dt_s, const std::array<double, 2>& e_pad_m) {
  if (!std::isfinite(e_pad_m[0]) || !std::isfinite(e_pad_m[1])) {
    if (state_ == AutoClampState::kClosing || state_ == AutoClampState::kRaising) {
      state_ = AutoClampState::kFailed;
      failure_ = "auto-clamp: a pad's position error is not finite";
    }
    return state_;
  }
  switch (state_) {
    case AutoClampState::kClosing: {
      const bool both = e_pad_m[0] > config_.contact_error_m && e_pad_m[1] > config_.contact_error_m;
      if (!both) t_both_s_ = -1.0;
      else if (t_both_s_ < 0.0) t_both_s_ = t_s;
      if (both && t_s - t_both_s_ >= config_.contact_s) {
        state_ = AutoClampState::kRaising;
        t_contact_s_ = t_both_s_;
        peak_m_ = e_pad_m[0] + e_pad_m[1];
        at_peak_m_ = e_pad_m;
      } else if (t_s - t0_s_ > config_.close_timeout_s) {
        state_ = AutoClampState::kFailed;
        failure_ = "auto-clamp: the pads closed without both stopping on a face (no box between them)";
      }
      break;
    }
    case AutoClampState::kRaising:
      if (e_pad_m[0] + e_pad_m[1] > peak_m_) {
        peak_m_ = e_pad_m[0] + e_pad_m[1];
        at_peak_m_ = e_pad_m;
      }
      if (e_pad_m[0] < 0.5 * config_.contact_error_m || e_pad_m[1] < 0.5 * config_.contact_error_m) {
        state_ = AutoClampState::kFailed;
        failure_ = "auto-clamp: a pad lost the face while the cap rose (the box slid or turned between the pads)";
      } else if (e_pad_m[0] + e_pad_m[1] < peak_m_ - config_.decrease_m &&
                 at_peak_m_[0] - e_pad_m[0] >= config_.decrease_m / 3.0 && at_peak_m_[1] - e_pad_m[1] >= config_.decrease_m / 3.0) {
        flexed_pad_ = at_peak_m_[0] - e_pad_m[0] >= at_peak_m_[1] - e_pad_m[1] ? 0 : 1;
        state_ = AutoClampState::kClamped;
        clamp_cap_nm_ = cap_nm_;
        t_clamped_s_ = t_s;
      } else if (cap_nm_ >= config_.cap_max_nm) {
        state_ = AutoClampState::kFailed;
        failure_ = "auto-clamp: the torque cap reached its maximum without the box flexing";
      } else {
        cap_nm_ = std::min(config_.cap_max_nm, cap_nm_ + config_.rate_nmps * dt_s);
      }
      break;
    case AutoClampState::kIdle: case AutoClampState::kClamped: case AutoClampState::kFailed:
      break;
  }
  return state_;
}

}  // namespace alphred::task

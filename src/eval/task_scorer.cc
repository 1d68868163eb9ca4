#include "eval/task_scorer.h"

#include <algorithm>
#include <cmath>

namespace alphred {

void TaskScorer::Add(const TaskActivity& a, const hal::GroundTruth& g, double tick_s) {
  if (a.task < 0 || a.task >= kMaxScoredTasks || a.limb < 0 || a.limb >= kNumLimbs) {
    current_ = -1;
    return;
  }
  TaskTruth& t = tasks_[a.task];
  const int f = a.limb;
  if (a.task != current_) {   // a new task: the feet where they stand, the limb's speed from rest
    current_ = a.task;
    t.seen = true;
    feet_at_start_ = g.p_WF_m;
    prev_foot_W_ = g.p_WF_m[f];
    speed_prev_ = speed_prev2_ = 0.0;
    touched_ = false;
  }
  for (int i = 0; i < kNumLimbs; ++i)
    if (i != f) t.max_stance_slip_m = std::max(t.max_stance_slip_m, (g.p_WF_m[i] - feet_at_start_[i]).head<2>().norm());
  const Vec3& n = a.direction_W;
  const double speed = (g.p_WF_m[f] - prev_foot_W_).dot(n) / tick_s;
  prev_foot_W_ = g.p_WF_m[f];
  if (a.phase == TaskPhase::kPressHold && a.force_n > 0.0) {
    const double push = -g.f_WF_n[f].dot(n);   // the surface pushes the foot back
    press_sum_[a.task] += push;
    press_err2_[a.task] += (push - a.force_n) * (push - a.force_n) / (a.force_n * a.force_n);
    ++t.press_samples;
    t.press_force_mean_n = press_sum_[a.task] / t.press_samples;
    t.press_force_rmse_frac = std::sqrt(press_err2_[a.task] / t.press_samples);
  }
  if (a.phase == TaskPhase::kStrike || (touched_ && a.phase == TaskPhase::kMoving)) {
    const double force = g.f_WF_n[f].norm();
    if (!touched_ && force > 1.0) {
      touched_ = true;
      t.strike_speed_mps = speed_prev2_;
      t.strike_peak_force_n = 0.0;
    }
    if (touched_) t.strike_peak_force_n = std::max(t.strike_peak_force_n, force);
  }
  speed_prev2_ = speed_prev_;
  speed_prev_ = speed;
}

const TaskTruth& TaskScorer::truth(int index) const {
  return index >= 0 && index < kMaxScoredTasks ? tasks_[index] : none_;
}

}  // namespace alphred

// Scores the behaviour layer's tasks from the simulator's ground truth, for summary.json's
// `tasks[].truth` (DESIGN.md): fed once per HAL tick with what the running task is doing
// (TaskActivity, from the mode performing it) and the truth. Per task:
//   press   the force the surface takes, -f_WF . n (MuJoCo's contact force on the foot along
//           the press direction), over the hold: its mean and the RMSE of (f - F) / F, F as
//           the task asked it;
//   strike  the foot's speed along the strike direction at the first touch (the step before
//           MuJoCo's contact force appears: its contact list lags its positions by one step)
//           and the peak contact force on the foot until the task ends;
//   both    the largest horizontal excursion of every other foot from where it stood when
//           the task began (stance slip).
// Fixed size; no allocation.
#pragma once

#include <array>
#include <limits>

#include "core/types.h"
#include "behavior/task_activity.h"
#include "hal/robot_io.h"

namespace alphred {

inline constexpr int kMaxScoredTasks = 16;

struct TaskTruth {
  bool seen = false;
  double press_force_mean_n = std::numeric_limits<double>::quiet_NaN();
  double press_force_rmse_frac = std::numeric_limits<double>::quiet_NaN();
  long press_samples = 0;
  double strike_speed_mps = std::numeric_limits<double>::quiet_NaN();
  double strike_peak_force_n = std::numeric_limits<double>::quiet_NaN();
  double max_stance_slip_m = 0.0;
};

class TaskScorer {
 public:
  void Add(const TaskActivity& activity, const hal::GroundTruth& truth, double tick_s);
  // The truth of task `index` (TaskRequest::index); an unseen one for an index never run.
  const TaskTruth& truth(int index) const;

 private:
  std::array<TaskTruth, kMaxScoredTasks> tasks_{};
  std::array<double, kMaxScoredTasks> press_sum_{}, press_err2_{};
  int current_ = -1;
  LimbArray3 feet_at_start_ = ZeroLimbArray3();
  Vec3 prev_foot_W_ = Vec3::Zero();
  double speed_prev_ = 0.0, speed_prev2_ = 0.0;
  bool touched_ = false;
  TaskTruth none_;
};

}  // namespace alphred

// What a mode's running task is doing now (the tripod's press or strike), for the scorer
// (eval/task_scorer.h) and logs. A plain value; the mode writes it, nothing here allocates.
#pragma once

#include <cstdint>

#include "core/types.h"

namespace alphred {

enum class TaskPhase : std::uint8_t { kNone, kMoving, kPressHold, kStrike };

struct TaskActivity {
  int task = -1;                  // TaskRequest::index of the running task, -1: none
  int limb = -1;                  // the limb doing it
  TaskPhase phase = TaskPhase::kNone;
  Vec3 direction_W = Vec3::UnitX();
  double force_n = 0.0;           // press: as asked
};

}  // namespace alphred

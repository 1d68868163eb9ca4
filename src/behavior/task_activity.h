// The tasks a mode performs (the scenario's `tasks:`, ControlCommand::task): what the running
// one is doing now (TaskActivity, for the scorer eval/task_scorer.h and logs) and how each
// ended (TaskRecord, summary.json `tasks`). Plain values; nothing here allocates.
#pragma once

#include <cstdint>

#include "control/control_command.h"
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

enum class TaskStatus : std::uint8_t { kOk, kFailed, kRefused, kRunning, kQueued };
const char* ToString(TaskStatus status);   // "ok", "failed", "refused", "running", "queued"
const char* ToString(TaskKind kind);       // "none", "pick", "carry_to", "drop", "press", "strike"

// One task's outcome (summary.json `tasks`).
struct TaskRecord {
  int index = -1;                // TaskRequest::index: the scenario's tasks[index]
  TaskKind kind = TaskKind::kNone;
  TaskStatus status = TaskStatus::kQueued;
  const char* reason = "";       // string literal
  double t_request_s = 0.0;
  double t_start_s = 0.0;
  double t_contact_s = -1.0;     // the foot touched the surface (-1: never)
  double t_hold_start_s = -1.0;  // press: the force reached force_n
  double t_end_s = -1.0;
  double force_n = 0.0;          // press: commanded
  double speed_mps = 0.0;        // strike: asked
  double cut_s = 0.0;            // press: time of the hold with the force cut below 90 %
};

inline constexpr int kMaxTaskRecords = 16;

}  // namespace alphred

#include "behavior/task_activity.h"

namespace alphred {

const char* ToString(TaskStatus s) {
  switch (s) {
    case TaskStatus::kOk: return "ok";
    case TaskStatus::kFailed: return "failed";
    case TaskStatus::kRefused: return "refused";
    case TaskStatus::kRunning: return "running";
    case TaskStatus::kQueued: return "queued";
  }
  return "queued";
}

const char* ToString(TaskKind k) {
  switch (k) {
    case TaskKind::kNone: return "none";
    case TaskKind::kPick: return "pick";
    case TaskKind::kCarryTo: return "carry_to";
    case TaskKind::kDrop: return "drop";
    case TaskKind::kPress: return "press";
    case TaskKind::kStrike: return "strike";
    case TaskKind::kApproach: return "approach";
  }
  return "none";
}

}  // namespace alphred

// What the user (scenario timeline, later teleop) asks of the stack each cycle: a body
// velocity (D 2.3) and, from the modes and manipulation issues on, mode, gait and task
// requests. A request is an edge: `requested` / kind != kNone on the cycle it is made.
// The requests are carried end to end today and acted on by no controller yet (the
// behaviour layer's mode machine and task runner consume them). Fixed size: a mailbox
// message.
#pragma once

#include <cstdint>

#include "core/types.h"
#include "gait/gait_schedule.h"

namespace alphred {

// Desired body velocity from the user (body frame, D 2.3).
struct VelocityCommand {
  double vx_mps = 0.0;
  double vy_mps = 0.0;
  double yaw_rate_radps = 0.0;
};

// ALPHRED-2's kinds of locomotion (D 2.1, Fig. 2.4); the scenario's `mode:`.
enum class LocomotionMode : std::uint8_t { kOmni, kDynamic, kCaster, kTripod, kBiped, kPronk };

struct ModeRequest {
  bool requested = false;
  LocomotionMode mode = LocomotionMode::kOmni;
};

struct GaitRequest {
  bool requested = false;
  GaitType gait = GaitType::kStand;
  double stance_s = 0.0;
  double swing_s = 0.0;
};

// The scenario's `tasks:` kinds (DESIGN.md); kNone: no request this cycle.
enum class TaskKind : std::uint8_t { kNone, kPick, kCarryTo, kDrop, kPress };

struct TaskRequest {
  TaskKind kind = TaskKind::kNone;
  int package = -1;                    // index into the scenario's packages
  int limb = -1;                       // press: the free limb
  Vec3 point_W_m = Vec3::Zero();       // carry_to / press target
  double force_n = 0.0;
  double duration_s = 0.0;
};

struct ControlCommand {
  VelocityCommand velocity;
  ModeRequest mode;
  GaitRequest gait;
  TaskRequest task;
};

}  // namespace alphred

// What the user (scenario timeline, later teleop) asks of the stack each cycle: a body
// velocity (D 2.3) and, from the modes and manipulation issues on, mode, gait and task
// requests. A mode or gait request is an edge: `requested` on the cycle it is made; a task
// is held with its index until the next one (TaskRequest::index).
// The requests are carried end to end today and acted on by no controller yet (the
// behaviour layer's mode machine and task runner consume them). Fixed size: a mailbox
// message.
#pragma once

#include <cstdint>

#include "core/types.h"
#include "core/velocity_command.h"
#include "gait/gait_schedule.h"
#include "model/robot_model.h"

namespace alphred {

// ALPHRED-2's kinds of locomotion (D 2.1, Fig. 2.4); the scenario's `mode:`.
enum class LocomotionMode : std::uint8_t { kOmni, kDynamic, kCaster, kTripod, kBiped, kPronk };

// The nominal stance a mode's controllers, the footstep rule and the start pose use: its
// own, except that pronking starts from the dynamic stance.
constexpr ModePoseId PoseOf(LocomotionMode mode) {
  switch (mode) {
    case LocomotionMode::kOmni: return ModePoseId::kOmni;
    case LocomotionMode::kDynamic: return ModePoseId::kDynamic;
    case LocomotionMode::kCaster: return ModePoseId::kCaster;
    case LocomotionMode::kTripod: return ModePoseId::kTripod;
    case LocomotionMode::kBiped: return ModePoseId::kBiped;
    case LocomotionMode::kPronk: return ModePoseId::kDynamic;
  }
  return ModePoseId::kOmni;
}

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
// kApproach: walk to the pose that faces a package and lie down before its pick (D 5.3 steps 1-2).
enum class TaskKind : std::uint8_t { kNone, kPick, kCarryTo, kDrop, kPress, kStrike, kApproach };

struct TaskRequest {
  TaskKind kind = TaskKind::kNone;
  int package = -1;                    // index into the scenario's packages
  int limb = -1;                       // press / strike: the free limb (0-based; files say limb: 1..4)
  Vec3 point_W_m = Vec3::Zero();       // carry_to / press / strike target
  double force_n = 0.0;
  double duration_s = 0.0;
  // press / strike: unit direction the foot pushes or strikes along, world frame; zero: the
  // horizontal direction from the robot's CoM to the point.
  Vec3 direction_W = Vec3::Zero();
  double speed_mps = 0.0;              // strike: foot speed at the plate
  // pick / approach: the package's full sizes (length, width, height), m, as the scenario knows them
  // (D 5.2.3's a-priori package information); point_W_m its centre, world. Zero otherwise.
  Vec3 package_size_m = Vec3::Zero();
  double package_yaw_rad = 0.0;        // pick / approach: the package's x axis from the world's, about z
  // The entry's index in the scenario's `tasks:` (-1: none). The timeline holds the latest
  // task in the command until the next one, so a consumer slower than the timeline still
  // sees it: a new index is a new request.
  int index = -1;
  // drop: point_W_m is the last carry_to's point before it (the drop re-aims the set-down at it,
  // ManipScan::StartDrop); false: no carry_to, set down where the pick found it.
  bool has_point = false;
};

struct ControlCommand {
  VelocityCommand velocity;
  ModeRequest mode;
  GaitRequest gait;
  TaskRequest task;
};

}  // namespace alphred

// A mode's task records as one fixed-size value (ModeBehavior::SaveTasks / LoadTasks): with
// the controller in its own process (runtime/process_controller.h) the modes run there, and
// after a control cycle that changed them the records cross to the HAL's process, where the
// stack's copy of each mode takes them (LoadTasks) for summary.json and the reports, which
// read them off the mode as in one process. Numbers, enums, bools, Eigen fixed-size vectors
// and string literals (`reason`: static storage of the same binary image, valid across the
// fork); nothing here allocates.
#pragma once

#include <array>

#include "behavior/biped_shelf_grasp.h"
#include "behavior/task_activity.h"
#include "core/types.h"
#include "task/grasp_feasibility.h"
#include "task/mass_estimator.h"
#include "task/payload.h"
#include "task/scan_geometry.h"

namespace alphred {

// The manipulation desk's per-record results beside its TaskRecords (the caster mode's
// ManipTaskDesk: grasp check, placement, scan, clamp, lift), record k in entry k. The desk
// keeps them as this one member, so saving and loading them is one assignment.
struct ManipDeskResults {
  std::array<task::GraspChoice, kMaxTaskRecords> grasps{};
  std::array<Vec3, kMaxTaskRecords> placements{};
  std::array<double, kMaxTaskRecords> faced_foot_far_u_m{};   // ManipTaskDesk::faced_foot_far_u_m
  std::array<bool, kMaxTaskRecords> scanned{};
  std::array<task::BoxScan, kMaxTaskRecords> scans{};
  std::array<task::WidthScan, kMaxTaskRecords> scan_widths{};
  std::array<double, kMaxTaskRecords> clamp_torque_nm{};
  std::array<std::array<double, 2>, kMaxTaskRecords> clamp_force_n{};
  std::array<double, kMaxTaskRecords> clamp_slide_m{};
  std::array<bool, kMaxTaskRecords> lifted{};
  std::array<task::MassEstimate, kMaxTaskRecords> mass_hip_pitch{}, mass_least_squares{};
  std::array<double, kMaxTaskRecords> grip_force_n{};
  std::array<task::PackageOnBody, kMaxTaskRecords> payload{};
  // A drop: the box's centre where the pads set it down (world, on the state estimate at the
  // drop's end; NaN until it is down) and the tip check's margin before it (m).
  std::array<Vec3, kMaxTaskRecords> set_down_W_m{};
  // A drop: where it aims the box's centre (world, on the state estimate as the drop starts,
  // before anything moves, re-aimed along the heading at the target: ManipScan::StartDrop;
  // NaN if refused).
  std::array<Vec3, kMaxTaskRecords> aim_W_m{};
  std::array<double, kMaxTaskRecords> reaim_m{};   // the set-down moved toward the target (ManipScan::reaim_m)
  std::array<double, kMaxTaskRecords> drop_tip_margin_m{};
  bool holding = false;   // a package rides latched on the back
  int held_record = -1;
};

// The biped's pick records' results (behavior/biped_pick_desk.h), record k in entry k: the
// shelf check, where the box was (along the heading, across it, the faces' yaw off) and
// whether the pads would clamp the package's x faces.
struct BipedPickResults {
  std::array<BipedShelfCheck, kMaxTaskRecords> checks{};
  std::array<Vec3, kMaxTaskRecords> placements{};
  std::array<bool, kMaxTaskRecords> turned{};
};

struct ModeTaskState {
  int count = 0;   // ModeBehavior::task_count()
  std::array<TaskRecord, kMaxTaskRecords> records{};   // task(k), k < count
  ManipDeskResults desk;   // the caster mode's; untouched by the other modes
  BipedPickResults biped;  // the biped mode's
};

}  // namespace alphred

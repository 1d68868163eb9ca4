// The manipulation tasks (the scenario's `tasks:` pick / carry_to / drop, D 5.3) as the mode
// lying on its belly casters takes them (D 5.3 step 2: "if the box is on the ground ALPHRED
// will lower himself onto his belly"). Each new request gets a TaskRecord at once:
//   pick      the package's a-priori size (TaskRequest::package_size_m, D 5.2.3) through the
//             geometry check task/grasp_feasibility.h, before any contact (D 5.4: boxes the
//             limbs cannot transfer); refused with its reason when the manipulation pair
//             cannot clamp the box in front or hold it on the back, or when the box would have
//             to stand on the faced limb's parked foot to be reached. Then where the box is
//             (its scenario pose seen from the state estimate): its centre on the faced
//             limb's heading within lateral_tol_m, inside the reachable window of distances,
//             its clamped faces across the heading within yaw_tol_rad; else refused with
//             which of them fails (D 5.3 step 1: the robot positions itself first). A box
//             that passes is scanned (behavior/manip_scan.h, D 5.2.3): the record runs, the
//             scan's estimate is kept beside it; after the scan the task ends `failed`: the
//             clamp and lift behaviours are not in this build, and the record says so.
//   carry_to  not the desk's: it is taken trotting (behavior/manip_carry.h), which reads
//             holding() and payload(held_record()) for the package on the back.
//   drop      with a package held: the pick-up in reverse (ManipScan::StartDrop, D 5.3), the
//             box set down where the pick found it relative to the body; refused with the reason
//             when it cannot start (the tip check, the support moved), or no package is held.
//             holding() ends when the magnet lets go.
// Requests while the robot is rolling are refused ("stop on the casters first"). Fixed
// storage, no allocation: Take() runs in the control cycle.
#pragma once

#include <array>

#include "behavior/manip_scan.h"
#include "behavior/mode_task_state.h"
#include "behavior/task_activity.h"
#include "control/controller.h"
#include "model/robot_model.h"
#include "task/grasp_feasibility.h"

namespace alphred {

class ManipTaskDesk {
 public:
  // Keeps a reference to params.
  explicit ManipTaskDesk(const RobotModel& params);
  ManipTaskDesk(RobotModel&&) = delete;

  // A new manipulation request in in.command (a new TaskRequest::index of kind pick or drop)
  // gets its record. at_rest: the robot sits still on its casters.
  void Take(const ControlInput& in, bool at_rest);
  // A pick under way (the scan) commands the manipulation pair: Step() writes their joints
  // and tools into out each cycle while active(); the other limbs are the caller's.
  bool active() const { return scan_.active(); }   // a pick or a drop under way
  // The pads hold the box off the support or move it (the lift, the set-down, the drop-off):
  // their reactions turn the body on its casters (0.18 rad over pick_box4's lift, on the
  // truth), so it is not still then (SupportState::body_still).
  bool moving_box() const;
  void Step(const ControlInput& in, hal::JointCommand& out);
  // Ends a pick under way early and safely (ManipScan::Abort; why: a string literal, the
  // record's reason): it stays active() until the box is down, the pads are off it and the
  // legs (the faced limb too) are back; the record reports `failed` then. A drop under way is
  // not cut short: it ends by itself with the box set down (or, before the magnet let go, back
  // on the back).
  void Abort(const ControlInput& in, const char* why) {
    if (running_ >= 0) scan_.Abort(in, why);
  }
  const LimbPair& busy_limbs() const { return params_.roles.manipulation; }
  // Where the geometry check places the box (the caster pose's support, the magnet's site).
  const task::GraspStudy& study() const { return study_; }
  // The last pick's scan, lift and slip watch as they ended (or stand, while active()): its
  // lift-off and slip times, the tip check's margin.
  const ManipScan& last_scan() const { return scan_; }
  void Reset();   // forgets the last request taken (the records stay)
  // The records and their results as one value and back (behavior/mode_task_state.h; defined
  // in mode_task_state.cc): what the accessors below report, nothing of a scan under way.
  void SaveResults(ModeTaskState* out) const;
  void LoadResults(const ModeTaskState& in);

  // A pick's placement tolerances (the scan's reach about the nominal pose, D 5.2.3).
  static constexpr double kLateralTolM = 0.05;
  static constexpr double kYawTolRad = 0.1745;   // 10 deg
  // The a-priori pose is seen through the state estimate, whose position drifts (1.4 cm over
  // the sit onto the casters in pick_box4): the window is widened by this, and the scan
  // measures where the box is.
  static constexpr double kReachTolM = 0.02;

  int count() const { return count_; }
  // Record k's box centre along the faced limb's heading and across it, and its yaw off the
  // orientation the grasp needs (rad), body frame at the request (a pick; 0 otherwise).
  const Vec3& placement(int k) const { return results_.placements[k]; }
  // Record k's faced foot at the request (a pick): its far edge along the heading from the body
  // centre (m), which bounds the box's near face (task::ChooseBellyGrasp).
  double faced_foot_far_u_m(int k) const { return results_.faced_foot_far_u_m[k]; }
  const TaskRecord& record(int k) const { return records_[k]; }   // 0 <= k < count()
  // The grasp check of record k (a pick); check.verdict kInvalidInput for the other kinds.
  const task::GraspChoice& grasp(int k) const { return results_.grasps[k]; }
  // Record k's scan (a pick that got to it; scanned(k) false otherwise): sizes along K (X the
  // approach, Y across the clamped faces, Z up) and the box's centre in K (scan geometry).
  bool scanned(int k) const { return results_.scanned[k]; }
  const task::BoxScan& scan(int k) const { return results_.scans[k]; }
  const task::WidthScan& scan_width(int k) const { return results_.scan_widths[k]; }
  // Record k's auto-clamp (D 5.2.1): the yaw torque cap at the flex (N m, 0: not clamped)
  // and each pad's clamping force by D (5.1), N (left, right of K).
  double clamp_torque_nm(int k) const { return results_.clamp_torque_nm[k]; }
  const std::array<double, 2>& clamp_force_n(int k) const { return results_.clamp_force_n[k]; }
  double clamp_slide_m(int k) const { return results_.clamp_slide_m[k]; }   // ManipScan::clamp_slide_m
  // Record k's lift (D 5.2.2, 5.2.4): lifted off at all; the mass estimates of the pause; the
  // grip force asked for the carry (N per pad); the payload on the back (B) when latched.
  bool lifted(int k) const { return results_.lifted[k]; }
  const task::MassEstimate& mass_hip_pitch(int k) const { return results_.mass_hip_pitch[k]; }
  const task::MassEstimate& mass_least_squares(int k) const { return results_.mass_least_squares[k]; }
  double grip_force_n(int k) const { return results_.grip_force_n[k]; }
  const task::PackageOnBody& payload(int k) const { return results_.payload[k]; }
  // A package rides latched on the back (a pick completed): the magnet stays on.
  bool holding() const { return results_.holding; }
  // While a pick folds the faced limb out of the box's way (ManipScan::faced_limb_busy).
  bool faced_limb_busy() const { return running_ >= 0 && scan_.faced_limb_busy(); }
  int held_record() const { return results_.held_record; }
  // Record k's drop: the box's centre where it was set down (world, the estimate; NaN before),
  // and the tip check's margin with the box held out in front (m; NaN when not checked).
  const Vec3& set_down_W_m(int k) const { return results_.set_down_W_m[k]; }
  const Vec3& aim_W_m(int k) const { return results_.aim_W_m[k]; }
  double reaim_m(int k) const { return results_.reaim_m[k]; }
  double drop_tip_margin_m(int k) const { return results_.drop_tip_margin_m[k]; }

 private:
  void EndDrop(const ControlInput& in, ManipScan::Phase p);   // Step's end for a running drop

  const RobotModel& params_;
  task::GraspStudy study_;
  int last_index_ = -1;
  int count_ = 0;
  std::array<TaskRecord, kMaxTaskRecords> records_{};
  ManipDeskResults results_;   // record k's results in entry k; what SaveResults sends
  ManipScan scan_;
  int running_ = -1;   // the record the scan fills
};

}  // namespace alphred

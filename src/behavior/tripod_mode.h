// Tripod mode (D 2.1, Fig. 2.4b): "three of its limbs into an equilateral triangle formation
// while lifting the remaining limb off of the ground ... the limb in the air can be used for
// manipulation tasks that require large forces" (D punched through a karate board).
//
// Entry (from omni's stance): the quasi-static foot repositioning of the mode machine
// (behavior/foot_reposition.h) walks the three stance feet, one at a time, into the robot
// model's "tripod" pose (an equilateral triangle around the body) with the CoM kept inside
// the support polygon, centres the body over the triangle and lifts the free limb (the one
// the pose leaves off the ground). Exit: the same primitive puts the free foot down and
// walks the feet back to omni's stance.
//
// Performing: the tripod balances on a stance force QP (behavior/stance_force_qp.h): a PD
// law on the CoM (over the triangle's centroid, body height above the feet) and on the
// attitude (level, the entry heading) asks for a wrench, from which the known reaction of
// the free limb's push is taken off (the press force is a known external wrench on the
// robot); the QP spreads the rest over the three feet inside the friction pyramid; the
// stance legs apply tau_i = -J_i^T R_WB^T f_i + G_i(q). The free limb runs the hybrid
// force-position law of behavior/free_limb_control.h. Tasks (ControlCommand::task):
//   press   reach a stand-off point before the target, advance along the press direction
//           until the foot touches (its switch closes, or it lags its reference: blocked),
//           ramp the force up to force_n, hold it duration_s with the position held across
//           the direction, ramp down, back off, return to the free pose;
//   strike  wind up to a stand-off point, accelerate along the direction to speed_mps by
//           the target and keep that speed until the foot hits (switch, or lag), recoil,
//           return (D's karate board: the plate is a terrain box).
// A task that finds no surface within search_m past its point fails (the limb returns); a
// task for another limb is refused. Every cycle the mode checks the tripod: |roll|, |pitch|
// within max_tilt_rad and the CoM inside the triangle; otherwise it fails to a safe
// four-foot stand (the free foot straight down, ControlStatus::kSafeStand).
//
// Update() allocates nothing, throws nothing and writes finite commands only.
#pragma once

#include <array>
#include <cstdint>
#include <limits>

#include "behavior/foot_reposition.h"
#include "behavior/known_terrain.h"
#include "behavior/tripod_placement.h"
#include "behavior/reposition_sequence.h"
#include "behavior/free_limb_control.h"
#include "behavior/mode_behavior.h"
#include "behavior/stance_force_qp.h"
#include "behavior/support_polygon.h"
#include "behavior/task_activity.h"
#include "behavior/whole_body_com.h"
#include "model/robot_model.h"

namespace alphred {

struct TripodConfig {
  FootRepositionConfig reposition;   // entry and exit (behavior/foot_reposition.h)
  TripodPlacementConfig placement;   // the entry's pose turned clear of known terrain (behavior/tripod_placement.h)
  // Balance (accelerations per unit error; the wrench is m a and I wdot).
  Vec3 kp_com_ps2 = Vec3(60.0, 60.0, 400.0);    // CoM x, y; body height z (1/s^2)
  Vec3 kd_com_ps = Vec3(16.0, 16.0, 40.0);      // 1/s
  // The CoM's horizontal acceleration asked of the feet is capped: a large error must not ask
  // for more friction than the press leaves.
  double max_accel_xy_mps2 = 1.5;
  double kp_attitude_ps2 = 400.0;               // 1/s^2, times the nominal inertia
  double kd_attitude_ps = 40.0;
  StanceForceConfig forces;
  // The free limb.
  FreeLimbGains free_gains;
  double free_move_speed_mps = 0.4;       // reaching moves (cosine profile, at least 0.4 s)
  // Press.
  double standoff_m = 0.06;               // before the press point, along the direction
  double approach_speed_mps = 0.08;       // advance until contact
  double search_m = 0.06;                 // past the point before "no surface"
  double blocked_lag_m = 0.015;           // the foot this far behind its reference: touching
  double force_ramp_s = 0.3;              // force up (and down) over this, cosine
  // A press the stance QP cannot balance (friction) is cut to what it can, recovering at
  // this rate; a hold spent more than max_cut_s below 90 % of force_n fails the task.
  double cut_recovery_nps = 20.0;
  double max_cut_s = 0.1;
  // Strike.
  double windup_m = 0.2;                  // stand-off before the plate
  double strike_overspeed = 1.2;          // reference speed over the asked one (tracking lag)
  double recoil_s = 0.15;                 // held back off the plate after the hit
  // Checks.
  double max_tilt_rad = 0.3;
  // A press that pushes the CoM this far off its place over the triangle (the feet cannot
  // hold the reaction: friction or reach) is released and the task fails.
  double max_com_error_m = 0.05;
  double min_margin_m = 0.0;              // the CoM's margin inside the triangle
};

// What the free limb is doing (for logs and the scorer: the press's hold is kPress).
enum class TripodTaskStage : std::uint8_t {
  kIdle, kReach, kSeek, kRamp, kPress, kRelease, kRetract, kWindup, kStrike, kRecoil, kReturn
};
const char* ToString(TripodTaskStage stage);


class TripodMode final : public ModeBehavior {
 public:
  // `terrain`: the boxes the entry keeps its legs clear of (the scenario's, KnownTerrain).
  explicit TripodMode(const RobotModel& model, const TripodConfig& config = {}, const KnownTerrain& terrain = {});
  TripodMode(RobotModel&&, const TripodConfig& = {}, const KnownTerrain& = {}) = delete;   // keeps a reference

  const char* name() const override { return "tripod"; }
  LocomotionMode mode() const override { return LocomotionMode::kTripod; }
  bool CanEnter(const ControlInput& in, const char** why) const override;
  void Activate(const ControlInput& in) override;
  void ActivateInMode(const ControlInput& in) override;
  void RequestExit() override;
  void Reset() override;
  ControlStatus Update(const ControlInput& in, hal::JointCommand& out) override;
  ModeProgress progress() const override;
  void Expect(double t_s, ContactExpectation* out) const override;
  const BodyReference& reference() const override;

  int free_limb() const { return free_limb_; }
  // The last entry's placement: the pose's turn about the body and the legs' least clearance.
  const TripodPlacementResult& placement() const { return placement_result_; }
  TripodTaskStage task_stage() const { return stage_; }
  // The press force commanded now (N, along the press direction; 0 outside a press).
  double commanded_force_n() const { return force_cmd_n_; }
  // The press / strike direction of the current task, world frame.
  const Vec3& task_direction_W() const { return dir_W_; }
  const std::array<TaskRecord, kMaxTaskRecords>& tasks() const { return records_; }
  TaskActivity task_activity() const override;
  int task_count() const override { return record_count_; }
  const TaskRecord& task(int k) const override { return records_[k]; }
  void SaveTasks(ModeTaskState* out) const override;   // behavior/mode_task_state.cc
  void LoadTasks(const ModeTaskState& in) override;

 private:
  // kEnter: the reposition into the tripod; kReturn: back to omni after a failed entry;
  // kHold: performing (balance, tasks); kExit (kExitRetry once more after a failed step):
  // the reposition back to omni; kDone: in omni's stance; kFailed: a failed entry, back in
  // omni's stance; kSafe: the mode's own four-foot stand after a failure while performing;
  // kSafeRepo: the reposition's recovered four-foot stand after a failure it could not undo.
  enum class Stage : std::uint8_t { kIdle, kEnter, kReturn, kHold, kExit, kExitRetry, kDone, kFailed, kSafe, kSafeRepo };
  bool Repositioning() const;
  ControlStatus UpdateRepositioning(const ControlInput& in, hal::JointCommand& out);
  ControlStatus UpdateHold(const ControlInput& in, hal::JointCommand& out);
  void ReportSupport(double t_s, const std::array<bool, kNumLimbs>& stance, const GroundPlaneEstimate& ground);
  void RefuseQueued(const char* reason, double t_s);
  void BeginHold(const ControlInput& in);
  void Fail(const char* why, double t_s);
  void TakeTask(const ControlInput& in);
  void StartNextTask(double t_s);
  void FinishTask(TaskStatus status, const char* reason, double t_s);
  // The free foot's world target this cycle (task stages), or false to hold the free pose.
  bool TaskTarget(const ControlInput& in, const Vec3& p_WF, const Vec3& free_pose_W, SwingSample* target,
                  bool* force_axis);
  void StartMove(const Vec3& from_W, const Vec3& to_W, double t_s);
  SwingSample MoveSample(double t_s) const;

  const RobotModel& model_;
  const LegKinematics& kin_;
  TripodConfig config_;
  ModePose pose_;                      // the robot model's "tripod" pose
  ModePose placed_;                    // ... turned clear of the known terrain: the one entered and held
  mutable ModePose scratch_;           // CanEnter's trial placement (a copy made at construction)
  KnownTerrain terrain_;
  TripodPlacement placement_;
  TripodPlacementResult placement_result_;
  const ModePose& omni_;               // the hub's
  int free_limb_ = -1;
  WholeBodyCom com_;
  StanceForceQp qp_;
  FreeLimbController free_;
  LegDynamics dynamics_;
  RepositionSequence sequence_;   // the entry, the return after a failed entry, the exit and its retry
  GroundPlaneEstimate ground_;         // held while repositioning
  const char* reason_ = "";            // kFailed / kSafe / kSafeRepo: why
  Mat3 inertia_B_ = Mat3::Identity();  // nominal, D (4.63)

  Stage stage_main_ = Stage::kIdle;
  double margin_m_ = std::numeric_limits<double>::quiet_NaN();   // the CoM's margin in the triangle, this cycle
  BodyReference reference_;
  bool exit_requested_ = false;
  double yaw_rad_ = 0.0;               // heading held
  double height_m_ = 0.0;              // body origin above the stance feet's centres
  std::array<bool, kNumLimbs> stance_{};

  // Tasks.
  std::array<TaskRecord, kMaxTaskRecords> records_{};
  int record_count_ = 0;
  int current_ = -1;                   // index into records_ of the running task
  int next_queued_ = 0;                // first record not started
  int last_request_index_ = -1;        // TaskRequest::index last taken
  std::array<TaskRequest, kMaxTaskRecords> requests_{};
  TripodTaskStage stage_ = TripodTaskStage::kIdle;
  double t_stage_s_ = 0.0;
  Vec3 point_W_ = Vec3::Zero();        // the task's point
  Vec3 dir_W_ = Vec3::UnitX();         // unit, world
  Vec3 contact_W_ = Vec3::Zero();      // where the foot touched
  double force_cmd_n_ = 0.0;
  double release_from_n_ = 0.0;
  double press_limit_n_ = 1e9;         // what the stance balanced last cycle (cut presses)
  double t_last_s_ = 0.0;
  const char* abort_reason_ = nullptr;   // the running task was cut short: why
  double seek_s0_ = 0.0;               // seek / strike reference start (along dir from point)
  // The current straight move (cosine profile).
  Vec3 move_from_W_ = Vec3::Zero(), move_to_W_ = Vec3::Zero();
  double move_t0_s_ = 0.0, move_T_s_ = 1.0;
};

}  // namespace alphred

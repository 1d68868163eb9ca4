// ManipCarry: after the latch (D 5.3 step 6, D 5.2.4: the learned mass and inertia "passed to
// the locomotion controller"), the package rides on the back while the robot stands up and
// trots to a `carry_to` point.
//
//   payload  while a package is held (ManipTaskDesk::holding, the pick's estimate, never the
//            truth) and payload_model is on, the legged controllers' MPCs plan for robot +
//            box: task::AddPackage (parallel-axis theorem, D (5.2) for the box) handed to
//            MpcStance::SetBody once per new estimate; off (or nothing held): the robot alone.
//   magnet   on while a package is held, in every mode (the caster mode keeps it on itself).
//   carry_to a request taken outside the caster mode with a package held and the robot
//            trotting in the dynamic mode: the velocity command is replaced by
//              v_W = min(speed, gain |e|) e / |e|,  e = p_target - (p_WB + R_z(yaw) d_B)
//            (horizontal; d_B the package's set-down point, task::PackageOnBody::p_B_set_down_m:
//            the point is where the drop-off will set the box down),
//            turned into the body's heading, with the heading held where the carry began
//            (yaw rate = heading_gain * (yaw_0 - yaw)), until |e| < arrive_tol_m (arrived) or
//            timeout_s (failed). Arrived, the same loop holds the point while the robot trots
//            in place (a trot with a zero command wanders 0.1 m and turns 0.07 rad in 7 s,
//            deliver_box4 at 73-80 s): the record ends when the trot stops, ok within
//            hold_tol_m of the point then (miss_m its distance), failed beyond. Until arrival
//            the trot's tracking is accumulated from the estimate: velocity RMSE (command vs
//            estimate, horizontal, body heading), base height mean and spread, roll and pitch
//            RMSE and peaks.
//
//   approach a request taken standing in the legged mode (omni or dynamic) with nothing held:
//            ManipApproach (behavior/manip_approach.h) trots to the pose that faces the box
//            with the same loop (behavior/point_heading_loop.h), stops and lies down; its
//            record ends ok lying in front of the box (miss_m: the placement's horizontal
//            error from the nominal one), failed otherwise. Only with EnableApproach().
//
// Fixed storage; Update() and After() never allocate. Records as the modes' (TaskRecord).
#pragma once

#include <array>
#include <memory>

#include "behavior/manip_approach.h"
#include "behavior/manip_task_desk.h"
#include "behavior/point_heading_loop.h"
#include "behavior/task_activity.h"
#include "control/controller.h"
#include "control/mpc_stance.h"
#include "mpc/srb_model.h"
#include "task/payload.h"

namespace alphred {

struct ManipCarryConfig {
  // The learned payload in the MPC (the scenario's mpc.payload_model): off runs the same
  // scenario with the MPC planning for the robot alone, for the on/off comparison.
  bool payload_model = true;
  double speed_mps = 0.3;       // carry_to's trot speed (the trot scenarios run 0.3-0.4 m/s)
  double gain_per_s = 1.0;      // the speed falls off linearly within speed / gain of the point
  double arrive_tol_m = 0.05;   // the point is reached
  double hold_tol_m = 0.04;     // the trot stops within this of the point: ok (its sway in place: 2-3 cm)
  double heading_gain_per_s = 1.0;    // the heading held where the carry began
  double max_yaw_rate_radps = 0.3;
  double timeout_s = 40.0;      // 3 m at 0.3 m/s is 10 s, to the arrival
};

// The trot's tracking while a carry_to runs (from the estimate).
struct CarryTracking {
  int samples = 0;
  double velocity_rmse_mps = 0.0;
  double height_mean_m = 0.0;
  double height_std_m = 0.0;
  double roll_rmse_rad = 0.0, pitch_rmse_rad = 0.0;
  double max_abs_roll_rad = 0.0, max_abs_pitch_rad = 0.0;
};

// ManipCarry's records and results as one value (the tasks message of a controller in its own
// process, runtime/control_cycle.h ControllerTasksMessage): what its accessors report.
// Changes only when a carry_to is taken or ends and when the payload is handed or cleared.
struct ManipCarryResults {
  int count = 0;
  std::array<TaskRecord, kMaxTaskRecords> records{};
  std::array<CarryTracking, kMaxTaskRecords> tracking{};   // final, when the record ended
  std::array<double, kMaxTaskRecords> miss_m{};
  std::array<ApproachResult, kMaxTaskRecords> approach{};   // an approach record's (else zero)
  bool applied = false;
  mpc::SrbBody body;
};

class ManipCarry {
 public:
  // robot: the MPC's body of the robot alone (mpc::RobotSrbParams, CoM at the body origin).
  // stances: the legged controllers' MPC stances (nullptr entries ignored) the payload goes to.
  static constexpr int kMaxStances = 2;
  ManipCarry(const mpc::SrbBody& robot, const std::array<MpcStance*, kMaxStances>& stances,
             const ManipCarryConfig& config = {});

  // The approach task for `model` (its manipulation tools); without it an approach is refused.
  // Configuration: allocates.
  void EnableApproach(const RobotModel& model, const ManipApproachConfig& config = {});

  // Before the mode machine's update: the payload to the MPCs, a carry_to or approach request
  // taken, and while one runs the velocity command in *command replaced (an approach also
  // requests gaits and the caster mode there). held: the package on the back (nullptr: none);
  // machine: the machine's state now.
  void Update(const ControlInput& in, const task::PackageOnBody* held, const MachineView& machine,
              ControlCommand* command);
  // After the machine's update: the magnet stays on while a package is held.
  void After(hal::JointCommand& out) const { out.magnet_on = out.magnet_on || held_; }

  // The body handed to the MPCs (valid while payload_applied()).
  const mpc::SrbBody& body() const { return body_; }
  bool payload_applied() const { return applied_; }
  const ManipCarryConfig& config() const { return config_; }

  int count() const { return count_; }
  const TaskRecord& record(int k) const { return records_[k]; }
  // Record k's tracking: the running one's so far, an ended one's final.
  const CarryTracking& tracking(int k) const { return k == running_ ? live_ : tracking_[k]; }
  void SaveResults(ManipCarryResults* out) const;
  void LoadResults(const ManipCarryResults& in);   // the records of a carry in another process
  // Record k's final horizontal distance to its point (m).
  double miss_m(int k) const { return miss_m_[k]; }
  // Record k's approach result (an approach record's; the running one's so far).
  const ApproachResult& approach(int k) const { return approach_results_[k]; }

 private:
  // Why a carry_to or an approach is refused while another one runs.
  const char* BusyReason() const;
  void Accumulate(const ControlInput& in, const Vec3& v_ref_B);
  void TakeApproach(const ControlInput& in, const MachineView& machine);
  void StepApproach(const ControlInput& in, const MachineView& machine, ControlCommand* command);
  void Finish(double t_s, TaskStatus status, const char* reason, double miss_m);

  mpc::SrbBody robot_;
  std::array<MpcStance*, kMaxStances> stances_{};
  ManipCarryConfig config_;
  bool held_ = false;
  bool applied_ = false;
  task::PackageOnBody applied_box_;
  mpc::SrbBody body_;
  int last_index_ = -1;
  int count_ = 0;
  int running_ = -1;
  Vec3 target_W_m_ = Vec3::Zero();
  double yaw_hold_rad_ = 0.0;   // the heading where the running carry began
  bool arrived_ = false;        // the running carry reached the point: it holds it
  std::array<TaskRecord, kMaxTaskRecords> records_{};
  std::array<CarryTracking, kMaxTaskRecords> tracking_{};
  CarryTracking live_;   // the running record's
  std::array<double, kMaxTaskRecords> miss_m_{};
  std::unique_ptr<ManipApproach> approach_;   // EnableApproach's
  std::array<ApproachResult, kMaxTaskRecords> approach_results_{};
  // Sums while a carry runs.
  double sum_v2_ = 0.0, sum_h_ = 0.0, sum_h2_ = 0.0, sum_roll2_ = 0.0, sum_pitch2_ = 0.0;
};

}  // namespace alphred

// ManipApproach: D 5.3 step 1, the robot "positions itself relative to the box" before the belly
// pick-up (issue 13, What to build 3: "approach and face the box"). Taken by ManipCarry
// (behavior/manip_carry.h) from the `approach` task, standing in the legged mode (omni or
// dynamic); it trots to the body pose where the faced limb's heading u is square to the box's
// clamped faces and the box's centre sits at the pick's nominal distance along u, stops, and
// lies down on the casters (D 5.3 step 2: "box on the ground -> lie on the belly"). The pick
// that follows (the caster mode's desk) then finds the box where its lift path was laid out.
//
// The box's pose is the package's scenario pose (the a-priori information the pick uses, seen
// through the state estimate). With the faced limb at angle a_f in B, the box at c_W with yaw
// psi_K and the grasp task::ChooseBellyGrasp chooses (turned: the pads on its x faces):
//
//   psi_sit = psi_K - a_f - (turned ? pi/2 : 0)     (mod pi, the one nearest the body's yaw)
//   p_sit   = c_W - R_z(psi_sit) d* (cos a_f, sin a_f)
//   d*      = the grasp's front window's far end - window_inset_m (the box clear of the
//             parked faced foot; box 4: 0.655 m, scenarios/pick_box4.yaml's place)
//
// is where the body must be once it lies down. The sit moves the body by sit_shift_B_m and
// turns it by sit_yaw_rad (in B, measured: the caster's sit from omni's stand), so the walk
// aims at
//
//   psi_stand = psi_sit - sit_yaw,   p_stand = p_sit - R_z(psi_stand) sit_shift_B
//
// with the carry's loop (behavior/point_heading_loop.h) at a trot; within arrive_tol of it the
// trot stops (the stand gait), and settle_s later the stopped pose is checked against
// accept_tol: inside, the caster mode is requested; outside, the trot starts again (at most
// max_tries stops). The placement the pick will see (along u, across u, the faces' yaw from the
// pads; from the estimate once lying) is the result beside the nominal one.
//
// Fixed storage; Step() never allocates.
#pragma once

#include "behavior/mode_machine.h"
#include "behavior/point_heading_loop.h"
#include "control/control_command.h"
#include "control/controller.h"
#include "model/robot_model.h"
#include "task/grasp_feasibility.h"

namespace alphred {

struct ManipApproachConfig {
  PointLoopGains loop{0.15, 1.0, 1.0, 0.3};   // slow: the stop, not the speed, sets the accuracy
  double arrive_tol_m = 0.006;        // the trot stops within this of p_stand ...
  double arrive_yaw_tol_rad = 0.008;  // ... and of psi_stand
  double settle_s = 1.0;              // on the stand gait, before the stopped pose is checked
  double accept_tol_m = 0.012;        // the stopped pose: lie down within this of p_stand ...
  double accept_yaw_tol_rad = 0.015;  // ... and of psi_stand (0.9 deg)
  int max_tries = 4;                  // trot-and-stop attempts before the approach fails
  double timeout_s = 45.0;            // from the request to the lie-down's request
  double lie_down_timeout_s = 15.0;   // the caster mode entered within this of its request
  double lie_settle_s = 1.0;          // lying, before the result is taken
  // The caster's sit from omni's stand, in B (scenarios/pick_box4.yaml on 447fe24, log.csv
  // base_x/y, yaw at 0.5 s and 4.5 s): the body 2.15 cm back, turned -0.32 deg.
  Vec3 sit_shift_B_m = Vec3(-0.0215, 0.0001, 0.0);
  double sit_yaw_rad = -0.0055;
  // d* this far inside the window's far end (box 4: 0.655 m, where pick_box4's lift path was laid out).
  double window_inset_m = 0.0025;
  double stance_s = 0.25, swing_s = 0.25;   // the trot (the trot scenarios')
};

// What the machine is doing, for the approach's requests and checks.
struct MachineView {
  MachineState state = MachineState::kOmni;
  bool in_transition = false;
  GaitType gait = GaitType::kStand;
};

// The approach's result: where it aimed and what the pick will see.
struct ApproachResult {
  Vec3 p_stand_W_m = Vec3::Zero();   // the walk's target (z 0)
  double yaw_stand_rad = 0.0;
  double distance_m = 0.0;           // d*: the box centre's nominal distance along u
  int tries = 0;                     // stops made
  Vec3 stop_error = Vec3::Zero();    // at the last stop: along x_W, y_W (m), yaw (rad) from the target
  // Lying (the estimate): the box's centre along u minus d*, across u, and its clamped faces'
  // yaw from the pads' (rad, signed): the pick's placement beside the nominal one.
  Vec3 placement_error = Vec3::Zero();
  bool lying = false;
};

class ManipApproach {
 public:
  enum class Phase : std::uint8_t { kIdle, kTrot, kStop, kLieDown, kDone, kFailed };

  explicit ManipApproach(const RobotModel& model, const ManipApproachConfig& config = {});

  // A request (TaskKind::kApproach with the package's size, centre and yaw). false: refused,
  // *why says why (a literal).
  bool Start(const ControlInput& in, const TaskRequest& r, const MachineView& m, const char** why);
  // Each cycle while running: the velocity command replaced; a gait or the caster mode requested.
  Phase Step(const ControlInput& in, const MachineView& m, ControlCommand* command);

  Phase phase() const { return phase_; }
  const char* reason() const { return reason_; }
  const ApproachResult& result() const { return result_; }
  const ManipApproachConfig& config() const { return config_; }

 private:
  void Fail(const char* why);
  // The placement of the box as the pick computes it (manip_task_desk.cc), minus d*.
  Vec3 PlacementError(const BodyState& x) const;

  const RobotModel& model_;
  ManipApproachConfig config_;
  task::GraspStudy study_;
  Phase phase_ = Phase::kIdle;
  const char* reason_ = "";
  ApproachResult result_;
  Vec3 box_W_m_ = Vec3::Zero();
  double box_normal_yaw_rad_ = 0.0;   // the clamped faces' normal, world
  double t_start_s_ = 0.0, t_phase_s_ = 0.0;
  double t_lying_s_ = -1.0;   // the caster mode entered (-1: not yet)
  bool gait_asked_ = false;
};

const char* ToString(ManipApproach::Phase p);

}  // namespace alphred

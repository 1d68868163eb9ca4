// StandController: holds a mode's nominal stance by joint PD, and stands up from lying on the
// belly casters. Until the locomotion controllers land it is the default controller.
//
// The foot targets p_BF(t) move from where the feet were at start-up to the mode's nominal
// positions along a cosine profile over rise_time_s (feet on the ground, so the body rises);
// IK gives the joint targets for motor-level PD in the HAL. The feed-forward carries the
// body's weight, shared by the stance feet: tau = J^T R_WB^T (0, 0, -m g / n) per stance
// limb (the leg pushes down on the ground), ramped in with the rise so the body lifts off
// its casters smoothly, plus the limb's own gravity G(q) of D (4.6).
#pragma once

#include "control/controller.h"
#include "model/leg_dynamics.h"
#include "model/leg_kinematics.h"
#include "model/robot_model.h"

namespace alphred {

struct StandConfig {
  double rise_time_s = 1.5;            // stand-up duration from the initial foot positions
  double kp_nm_per_rad = 150.0;        // motor-level PD gains, per BEAR module
  double kd_nms_per_rad = 3.0;
  double damping_kd_nms_per_rad = 2.0; // safe damping stand (no position hold)
};

class StandController final : public Controller {
 public:
  // Rises to the nominal stance `pose`. Allocation happens here, never in Update().
  StandController(const RobotModel& params, ModePoseId pose, const StandConfig& config = {});
  StandController(RobotModel&&, ModePoseId, const StandConfig& = {}) = delete;   // keeps a reference to the model

  const char* name() const override { return "stand"; }
  // Latches the measured foot positions as the start of the rise.
  void Activate(const ControlInput& in) override;
  void Reset() override { active_ = false; }
  ControlStatus Update(const ControlInput& in, hal::JointCommand& out) override;
  const BodyReference& reference() const override { return reference_; }

 private:
  const RobotModel& params_;   // shared, immutable; outlives this
  const LegKinematics& kinematics_;   // the model's
  LegDynamics dynamics_;
  StandConfig config_;
  ModePose pose_;
  LimbArray3 start_foot_B_m_ = ZeroLimbArray3();
  double t_start_s_ = 0.0;
  double start_height_m_ = 0.0;
  Vec2 start_xy_W_m_ = Vec2::Zero();
  double start_yaw_rad_ = 0.0;
  BodyReference reference_;
};

}  // namespace alphred

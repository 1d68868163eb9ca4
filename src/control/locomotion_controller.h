// LocomotionController: legged locomotion from velocity commands, shared by the stance
// controllers (MPC, D 4.3; position PD, D 4.2).
//
// Every call (the controller rate, 700 Hz: runtime/stack.cc):
//   1. the gait schedule (D 3.1) gives each leg's desired contact and timing;
//   2. the footstep planner (D (3.3)) gives the coming footholds;
//   3. each limb's state machine (D 4.1) combines schedule, foot switch and foot speed into
//      its state and, for swing-like states, a foot target on the cycloid of D (4.1)-(4.4);
//   4. swing-like legs get the swing force law D (4.5) with the feed-forward D (4.10);
//   5. stance-owned legs (ST, ETD) get their torques from the StanceStrategy.
// The "measured contact" of steps 3 and 5 (limb state machines, support guard) is the
// contact stage's decision (ControlInput::contacts; estimate/contact_stage.h), made before
// this cycle from the same schedule. Each cycle ends with a SupportState report (legs held
// in stance, the fitted ground plane) for the contact stage and the state estimator.
// The gait schedule and the plan are the behaviour layer's (ControllerContext), read here.
// A straight-line reference (D 2.3) integrates the command into a desired pose; its position
// is re-anchored on the robot when it drifts more than 0.1 m away (D 4.3.6.1). With a
// trajectory planner (ControllerContext::plan, planner: zmp_qp | nlp) the active plan
// replaces it: the plan's CoM as the reference, its footholds, and standing after each leg's
// last planned step (the plan's safe stop); docs/planning.md "The planning loop".
#pragma once

#include <array>
#include <limits>
#include <memory>

#include "control/controller.h"
#include "control/limb_state_machine.h"
#include "control/plan_tracker.h"
#include "control/swing_control.h"
#include "gait/footstep_planner.h"
#include "gait/gait_schedule.h"
#include "model/leg_kinematics.h"
#include "model/robot_model.h"

namespace alphred {

// Everything one cycle knows, for the stance strategy. Frames per docs/notation.md.
struct LocomotionState {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  double t_s = 0.0;
  Vec3 p_WB_m = Vec3::Zero();
  Mat3 R_WB = Mat3::Identity();
  Vec3 v_WB_mps = Vec3::Zero();
  Vec3 w_B_radps = Vec3::Zero();
  std::array<Vec3, kNumLimbs> q{}, qd{};
  LimbArray3 p_WF_m = ZeroLimbArray3();                        // measured foot positions (kinematics + state)
  std::array<LegPhase, kNumLimbs> phase{};    // schedule now
  std::array<const LimbStateMachine*, kNumLimbs> limb{};
  const FootstepPlan* plan = nullptr;
  const GaitSchedule* schedule = nullptr;
  VelocityCommand command;                    // with a plan: the plan's velocity (body frame)
  Vec3 p_des_W_m = Vec3::Zero();              // straight-line reference now, or the plan's CoM
  // The trajectory plan being tracked (planner: zmp_qp | nlp), nullptr on the straight line;
  // MPC reads its horizon from it. A leg stands from stand_from_s on (the plan's safe stop).
  const PlanTracker* tracker = nullptr;
  std::array<double, kNumLimbs> stand_from_s{kInf, kInf, kInf, kInf};
  double yaw_des_rad = 0.0;
  double height_des_m = 0.4;                  // body height above the ground under it
  // Ground under the body, a plane through where the feet last stood (beyond D: slopes and
  // plateaus): height at the body's x-y (world z; 0 on the flat ground of the start) and
  // its slope dz/dx, dz/dy in the world frame.
  double ground_z_W_m = 0.0;
  Vec2 ground_slope_W = Vec2::Zero();
  // Body attitude that follows the ground plane (roll, pitch, ZYX), limited to
  // LocomotionConfig::max_terrain_tilt_rad: the legs then stay near their nominal stance.
  double roll_des_rad = 0.0;
  double pitch_des_rad = 0.0;
  // The ground plane's height at a world x-y.
  double GroundAt(const Vec2& xy_W_m) const {
    return ground_z_W_m + ground_slope_W.dot(xy_W_m - p_WB_m.head<2>());
  }
};

// Joint targets for a stance leg run by the HAL's motor-level PD (CommandMode::kPositionPd).
struct StanceJointTarget {
  Vec3 q_rad = Vec3::Zero();
  Vec3 qd_radps = Vec3::Zero();
  Vec3 kp_nm_per_rad = Vec3::Zero();    // per module (hip yaw, hip pitch, knee motor)
  Vec3 kd_nms_per_rad = Vec3::Zero();
};

class StanceStrategy {
 public:
  virtual ~StanceStrategy() = default;
  virtual const char* name() const = 0;
  // Joint torques of the stance-owned legs (others are ignored). Never allocates.
  virtual void Compute(const LocomotionState& s, std::array<Vec3, kNumLimbs>* tau_nm) = 0;
  virtual int solver_failures() const { return 0; }
  virtual const TimingBuffer* solve_timings() const { return nullptr; }
  // The strategy asks for the safe damping stand (e.g. too many consecutive failures).
  virtual bool wants_safe_stand() const { return false; }
  // Back to the configured state (a latched failure cleared); the next Compute() starts afresh.
  virtual void Reset() {}
  // Position-mode strategies (D 4.2's position control): joint targets for a stance-owned leg
  // of the last Compute(); its tau_nm is then the feed-forward torque. False: torque only.
  virtual bool JointTargets(int /*limb*/, StanceJointTarget* /*target*/) const { return false; }
};

struct LocomotionConfig {
  ModePoseId pose = ModePoseId::kDynamic;   // nominal stance
  // The gait and its times are the contact schedule's (ControllerContext::schedule, the
  // behaviour layer's), never a copy here.
  FootstepConfig footsteps;
  LimbStateMachineConfig limb;
  SwingGains swing_gains{Vec3::Constant(30000.0), Vec3::Constant(60.0)};   // ~1.5 kN/m at the foot
  // Swings aim this far below the planned foothold so that tracking lag still finds the
  // ground on time (the same idea as D 4.3.5's hold point below the touchdown point).
  double swing_touchdown_depth_m = 0.01;
  SwingGains touchdown_gains{Vec3::Constant(1500.0), Vec3::Constant(15.0)};   // D 4.1.3 low impedance
  double reanchor_distance_m = 0.1;      // D 4.3.6.1
  int min_support_legs = 2;              // support guard: legs that must hold the ground before one lifts
  double max_liftoff_delay = 0.4;        // ... for at most this fraction of its swing
  double damping_kp_nm_per_rad = 40.0;   // safe damping stand
  double damping_kd_nms_per_rad = 2.0;
  double ground_filter_s = 0.1;           // time constant of the ground-height estimate
  double max_terrain_tilt_rad = 0.35;    // largest roll / pitch the body takes from the ground
  // Feet that do not lie on one plane (a step under one foot of a pair, a trot half-way down
  // a block) give a fitted tilt that is not the ground's: while a foot sits further than this
  // from the fitted plane, the slope (and so the terrain roll / pitch) is held.
  double max_ground_fit_residual_m = 0.01;
};

class LocomotionController final : public Controller {
 public:
  LocomotionController(const RobotModel& params, const LocomotionConfig& config,
                       std::unique_ptr<StanceStrategy> stance);

  const char* name() const override { return stance_->name(); }
  // Needs the schedule (ConfigError otherwise); with a plan, tracks it instead of the
  // straight line whenever it holds an active plan: CoM reference, footholds, safe stop.
  void Configure(const ControllerContext& context) override;
  void Activate(const ControlInput& in) override;
  void Reset() override;
  ControlStatus Update(const ControlInput& in, hal::JointCommand& out) override;
  const BodyReference& reference() const override { return reference_; }
  ControllerStats stats() const override {
    return {stance_->solver_failures(), stance_->solve_timings(), safe_stand_};
  }
  const StanceStrategy& stance() const { return *stance_; }
  // The stance strategy to reconfigure between cycles (e.g. MpcStance::SetBody with a payload).
  StanceStrategy& stance() { return *stance_; }

 private:
  void SafeStand(const ControlInput& in, hal::JointCommand& out);
  // The report to the contact stage and the state estimator (ControllerContext::support).
  void ReportSupport(double t_s);
  // The leg stands whatever the schedule says: before the gait starts, and from the plan's
  // stand_from_s on.
  bool Standing(int leg, double t_s) const;

  const RobotModel& params_;   // shared, immutable; outlives this
  LocomotionConfig config_;
  const LegKinematics& kinematics_;   // the model's
  SwingController swing_;
  const GaitSchedule* schedule_ = nullptr;
  FootstepPlanner planner_;
  std::array<LimbStateMachine, kNumLimbs> limbs_;
  std::unique_ptr<StanceStrategy> stance_;
  const PlanTracker* tracker_ = nullptr;
  std::array<bool, kNumLimbs> contact_{};   // measured contact fed to the limbs and the guard
  FootstepPlan plan_;
  void UpdateGround(double dt);

  LocomotionState state_;
  LimbArray3 stance_foot_W_m_ = ZeroLimbArray3();          // where each foot last stood (sphere centre)
  double start_foot_z_W_m_ = 0.0;          // mean foot-centre height at the start, on the ground
  BodyReference reference_;
  bool safe_stand_ = false;
  double last_t_s_ = 0.0;
  JointVector safe_q_ = JointVector::Zero();
};

}  // namespace alphred

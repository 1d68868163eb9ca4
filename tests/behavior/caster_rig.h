// A small closed loop for the caster mode without the mode machine: the MuJoCo robot
// (sim/), the state estimator (EKF by default, as the acceptance asks), the contact stage and
// CasterMode, stepped as the lockstep driver steps the stack (runtime/lockstep_driver.cc):
// HAL at 1 kHz, estimator at 400 Hz, controller at 700 Hz. Until Start() (or StartLying())
// the stand controller holds omni's stance, as the omni mode would. The run is scored by
// the same MetricsAccumulator summary.json's figures come from (eval/run_metrics.h), over a
// window the test opens and closes.
#pragma once

#include <memory>
#include <optional>

#include "behavior/caster_mode.h"
#include "control/stand_controller.h"
#include "estimate/contact_stage.h"
#include "estimate/ekf_estimator.h"
#include "estimate/filter_config.h"
#include "estimate/state_estimator.h"
#include "eval/run_metrics.h"
#include "model/robot_model.h"
#include "runtime/rate_divider.h"
#include "sim/mujoco_robot.h"

namespace alphred::testing {

struct CasterRigConfig {
  unsigned seed = 1;
  double friction = 1.0;
  bool ekf = true;             // false: ground truth
  bool start_lying = false;
  CasterModeConfig mode;
};

class CasterRig {
 public:
  CasterRig(const RobotModel& params, const CasterRigConfig& config)
      : params_(params),
        robot_(params, MakeSim(config)),
        contact_stage_(params, ContactStageConfig{}),
        mode_(params, config.mode),
        stand_(params, ModePoseId::kOmni),
        estimator_div_(400.0, robot_.tick_s()),
        controller_div_(700.0, robot_.tick_s()) {
    if (config.ekf) {
      estimate::FilterConfig filter = estimate::MakeFilterConfig(hal::SensorConfig{});
      estimator_ = std::make_unique<estimate::EkfEstimator>(params, filter);
    } else {
      estimator_ = std::make_unique<GroundTruthEstimator>();
    }
    ControllerContext context;
    context.support = &support_;
    mode_.Configure(context);
    stand_.Configure(ControllerContext{});
    Estimate();
    lying_ = config.start_lying;
  }

  // From the next controller cycle: the mode enters from omni's stance (Activate) / takes
  // over lying on its casters (ActivateInMode).
  void Start() { start_ = kEnter; }
  void StartLying() { start_ = kInMode; }

  // One HAL tick under `command`.
  void Tick(const ControlCommand& command) {
    command_ = command;
    if (estimator_div_.Due(tick_)) Estimate();
    if (controller_div_.Due(tick_)) Control();
    robot_.Write(joint_command_);
    robot_.Step();
    if (metrics_) {
      metrics_->Add(*robot_.ground_truth(), command_.velocity, controller().reference(), robot_.motor_torque_nm(),
                    robot_.positive_power_w(), robot_.tick_s());
    }
    ++tick_;
  }
  void RunFor(double seconds, const ControlCommand& command) {
    const long n = static_cast<long>(seconds / robot_.tick_s() + 0.5);
    for (long k = 0; k < n; ++k) Tick(command);
  }

  // Scores from now (summary.json's definitions), until Score().
  void OpenWindow() {
    FallCriteria criteria;
    criteria.nominal_height_m = params_.mode_pose(ModePoseId::kCaster).base_height_m;
    criteria.body_contact_allowed = false;
    metrics_.emplace(criteria, params_.total_mass_kg, params_.actuator.peak_torque_nm);
  }
  RunMetrics Score() const { return metrics_->Finish(); }

  double t_s() const { return robot_.sensors().t_s; }
  const hal::GroundTruth& truth() const { return *robot_.ground_truth(); }
  const BodyState& estimate() const { return estimator_->state(); }
  const CasterMode& mode() const { return mode_; }
  const sim::MujocoRobot& robot() const { return robot_; }
  const hal::JointCommand& joint_command() const { return joint_command_; }
  ControlStatus status() const { return status_; }
  const Controller& controller() const {
    return mode_.active() ? static_cast<const Controller&>(mode_) : static_cast<const Controller&>(stand_);
  }
  // The last control cycle's input (for calling the mode directly, e.g. under an allocation count).
  ControlInput LastInput() const { return Input(); }
  CasterMode& mutable_mode() { return mode_; }

 private:
  enum StartRequest { kNone, kEnter, kInMode };

  static sim::SimConfig MakeSim(const CasterRigConfig& c) {
    sim::SimConfig s;
    s.seed = c.seed;
    s.ground.friction = c.friction;
    s.start_lying = c.start_lying;
    return s;
  }

  void Estimate() {
    EstimatorInput in;
    in.sensors = &robot_.sensors();
    in.truth = robot_.ground_truth();
    in.contact_probability = have_report_ ? AnchorProbabilities(report_, support_.empty() ? nullptr : &support_.Latest())
                                          : SwitchProbabilities(robot_.sensors());
    estimator_->Update(in);
  }

  ControlInput Input() const {
    ControlInput in;
    in.t_s = robot_.sensors().t_s;
    in.sensors = &robot_.sensors();
    in.state = &estimator_->state();
    in.contacts = &report_;
    in.command = command_;
    return in;
  }

  void Control() {
    const double t = robot_.sensors().t_s;
    ContactExpectation expect;   // standing: every foot down
    if (mode_.active()) mode_.Expect(t, &expect);
    const GroundPlaneEstimate ground = support_.empty() ? GroundPlaneEstimate{} : support_.Latest().ground;
    contact_stage_.Update(t, robot_.sensors(), estimator_->state(), expect, ground, &report_);
    have_report_ = true;
    const ControlInput in = Input();
    if (start_ == kEnter) {
      stand_.Deactivate();
      mode_.Activate(in);
    } else if (start_ == kInMode) {
      mode_.ActivateInMode(in);
    }
    start_ = kNone;
    if (mode_.active()) {
      status_ = mode_.Update(in, joint_command_);
    } else if (!lying_) {
      if (!stand_.active()) stand_.Activate(in);
      status_ = stand_.Update(in, joint_command_);
    } else {
      joint_command_.mode = hal::CommandMode::kPositionPd;   // lying, waiting: hold the joints
      joint_command_.q_des_rad = robot_.sensors().q_rad;
      joint_command_.kp_nm_per_rad.setConstant(150.0);
      joint_command_.kd_nms_per_rad.setConstant(3.0);
    }
  }

  const RobotModel& params_;
  sim::MujocoRobot robot_;
  std::unique_ptr<StateEstimator> estimator_;
  ContactStage contact_stage_;
  CasterMode mode_;
  StandController stand_;
  Mailbox<SupportState> support_;
  ContactReport report_;
  bool have_report_ = false;
  bool lying_ = false;
  RateDivider estimator_div_, controller_div_;
  long tick_ = 0;
  StartRequest start_ = kNone;
  ControlCommand command_;
  hal::JointCommand joint_command_;
  ControlStatus status_ = ControlStatus::kInactive;
  std::optional<MetricsAccumulator> metrics_;
};

}  // namespace alphred::testing

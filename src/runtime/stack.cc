#include "runtime/stack.h"

#include <chrono>
#include <cmath>

#include "control/locomotion_controller.h"
#include "control/mpc_stance.h"
#include "control/pd_stance.h"
#include "control/stand_controller.h"
#include "core/config_error.h"
#include "estimate/ekf_estimator.h"
#include "estimate/ukf_estimator.h"
#include "mpc/mpc_config.h"

namespace alphred {
namespace {

// The controller's rate (D 2.3): the MPC locomotion controller's limb state machines and
// swing control run every 1 kHz HAL tick (the MPC itself at mpc.rate_hz, its own unit); the
// position PD and the stand controller at pd.rate_hz (700 Hz by default, D 2.3's motion
// control). Until issue 15 item 1 every controller ran at 700 Hz: the Simulation this stack
// was split from wrote these rates into a member that its default initializer then
// overwrote. A function of the scenario, computed once into a const member: nothing can
// overwrite it again.
constexpr double kLegControlRateHz = 1000.0;

double ControllerRateHz(const Scenario& s) {
  return s.controller == ControllerKind::kMpc ? kLegControlRateHz : s.pd.rate_hz;
}

BehaviorConfig MakeBehaviorConfig(const Scenario& s, const RobotModel& p) {
  BehaviorConfig b;
  b.gait = ParseGaitType(ToString(s.gait.name));
  b.stance_s = s.gait.stance_s;
  b.swing_s = s.gait.swing_s;
  b.plans = s.planner != PlannerKind::kStraightLine;
  b.foot_radius_m = p.foot_radius_m;
  b.roles = p.roles;
  return b;
}

std::unique_ptr<StateEstimator> MakeEstimator(const Scenario& s, const RobotModel& p, double start_ground_z_m) {
  estimate::FilterConfig filter = estimate::MakeFilterConfig(s.sensors);
  filter.flat_ground = s.terrain.empty();   // the plane z = 0 only; terrain is not a plane
  filter.ground_z_m = start_ground_z_m;     // where the world frame's z starts: the surface under the feet
  switch (s.estimator) {
    case EstimatorKind::kGroundTruth: return std::make_unique<GroundTruthEstimator>();
    case EstimatorKind::kEkf: return std::make_unique<estimate::EkfEstimator>(p, filter);
    case EstimatorKind::kUkf: return std::make_unique<estimate::UkfEstimator>(p, filter);
  }
  throw ConfigError(s.file, "estimator", std::string("'") + ToString(s.estimator) + "' is not available");
}

ContactStageConfig MakeContactStageConfig(const Scenario& s) {
  ContactStageConfig c;
  // The stand controller has no schedule to fuse with: its limbs run on the switches.
  const bool fused = s.controller != ControllerKind::kStand && s.contact_estimator == ContactEstimatorKind::kFused;
  c.source = fused ? ContactSource::kFused : ContactSource::kSwitch;
  return c;
}

// The locomotion controllers' common part (MPC and PD stance).
LocomotionConfig MakeLocomotionConfig(const Scenario& s) {
  LocomotionConfig loco;
  loco.mode = ModePoseName(s.mode);
  loco.gait = ParseGaitType(ToString(s.gait.name));
  loco.stance_s = s.gait.stance_s;
  loco.swing_s = s.gait.swing_s;
  return loco;
}

mpc::MpcConfig MakeMpcConfig(const Scenario& s, const RobotModel& p) {
  mpc::MpcConfig mpc = mpc::MakeMpcConfig(p);
  mpc.horizon = s.mpc.horizon;
  mpc.dt_s = s.mpc.dt_s;
  mpc.form = s.mpc.form == MpcForm::kDirect ? mpc::MpcForm::kDirect : mpc::MpcForm::kIndirect;
  mpc.swing_dynamics = s.mpc.swing_dynamics;
  mpc.weights = s.mpc.weights.Over(mpc.weights);
  mpc.backend = s.mpc.backend == MpcBackend::kIpopt       ? qp::QpBackendKind::kIpopt
                : s.mpc.backend == MpcBackend::kDense     ? qp::QpBackendKind::kDense
                : s.mpc.backend == MpcBackend::kActiveSet ? qp::QpBackendKind::kActiveSet
                                                          : qp::QpBackendKind::kRiccati;
  // Lockstep simulation: simulated time stands still while the MPC computes, so a
  // wall-clock deadline would only make runs depend on the machine's load (and break the
  // bit-for-bit determinism). Deadlines belong to real-time mode.
  mpc.deadline_us = 1e12;
  return mpc;
}

}  // namespace

const char* ModePoseName(Mode mode) {
  switch (mode) {
    case Mode::kOmni: return "omni";
    case Mode::kDynamic: return "dynamic";
    case Mode::kCaster: return "caster";
    case Mode::kTripod: return "tripod";
    case Mode::kBiped: return "biped";
    case Mode::kPronk: return "dynamic";   // pronking starts from the dynamic stance
  }
  return "omni";
}

Stack::Stack(const Scenario& s, const RobotModel& p, hal::RobotInterface& robot, CommandSource& commands,
             double start_ground_z_m)
    : robot_(robot),
      commands_(commands),
      controller_rate_hz_(ControllerRateHz(s)),
      behavior_(MakeBehaviorConfig(s, p)),
      estimator_(MakeEstimator(s, p, start_ground_z_m)),
      contact_stage_(p, MakeContactStageConfig(s)) {
  switch (s.controller) {
    case ControllerKind::kStand:
      controller_ = std::make_unique<StandController>(p, ModePoseName(s.mode));
      break;
    case ControllerKind::kMpc: {
      const LocomotionConfig loco = MakeLocomotionConfig(s);
      const mpc::MpcConfig mpc = MakeMpcConfig(s, p);
      mpc_ = std::make_unique<MpcUnit>(mpc, s.duration_s * s.mpc.rate_hz, &mpc_request_, &mpc_solution_);
      MpcPort port;
      port.request = &mpc_request_;
      port.solution = &mpc_solution_;
      port.trigger = mpc_.get();   // lockstep: solved as posted
      port.timings = &mpc_->timings();
      controller_ = std::make_unique<LocomotionController>(
          p, loco, std::make_unique<MpcStance>(p, mpc, s.mpc.rate_hz, loco.limb.step_height_m, port));
      break;
    }
    case ControllerKind::kPd: {
      const LocomotionConfig loco = MakeLocomotionConfig(s);
      PdStanceConfig pd = s.pd.gains;
      pd.mode = loco.mode;
      pd.position_output = s.pd.mode == PdOutput::kPosition;
      controller_ = std::make_unique<LocomotionController>(p, loco, std::make_unique<PdStance>(p, pd));
      break;
    }
  }
  if (!controller_)
    throw ConfigError(s.file, "controller", std::string("'") + ToString(s.controller) + "' is not available");
  ControllerContext context;
  context.schedule = &behavior_.schedule();
  context.plan = behavior_.plan();
  context.support = &support_;
  controller_->Configure(context);
  if (behavior_.plan()) {
    if (s.controller == ControllerKind::kStand)
      throw ConfigError(s.file, "planner",
                        std::string("'") + ToString(s.planner) + "' needs a locomotion controller (mpc | pd)");
    planning_ = std::make_unique<PlanningLoop>(s, p, ModePoseName(s.mode), behavior_.schedule(), *behavior_.plan(),
                                               *behavior_.plan_inbox());
  }
  const std::size_t calls = static_cast<std::size_t>(std::ceil(s.duration_s * controller_rate_hz_)) + 2;
  ctrl_timing_.us.assign(calls, 0.0f);
  ctrl_timing_t_.assign(calls, 0.0f);
  est_timing_.us.assign(static_cast<std::size_t>(std::ceil(s.duration_s * s.estimator_rate_hz)) + 2, 0.0f);
  sensors_.Write(robot_.sensors(), robot_.sensors().t_s);
  StepCommands(time_s());
  // Start from a consistent state: the estimator has seen the first readings.
  UpdateEstimator();
}

Stack::~Stack() = default;

void Stack::StepCommands(double t_s) { command_.Write(commands_.Poll(t_s), t_s); }

std::array<double, kNumLimbs> Stack::AnchorProbabilities() const {
  if (contacts_.empty()) return SwitchProbabilities(sensors());   // no contact stage yet: the switches speak
  return alphred::AnchorProbabilities(contacts_.Latest(), support_.empty() ? nullptr : &support_.Latest());
}

void Stack::StepEstimator() {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  UpdateEstimator();
  est_timing_.Record(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
}

void Stack::UpdateEstimator() {
  EstimatorInput in;
  in.sensors = &sensors();
  in.truth = robot_.ground_truth();
  in.contact_probability = AnchorProbabilities();
  estimator_->Update(in);
  estimate_.Write(estimator_->state(), sensors().t_s);
}

void Stack::StepPlanner(double t_s) {
  if (!planning_) return;
  behavior_.AdvancePlan(t_s);
  planning_->Step(t_s, estimate(), sensors(), robot_.depth_image(), command().velocity);
}

void Stack::StepController(double t_s) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  behavior_.AdvancePlan(t_s);
  behavior_.Expect(t_s, &expectation_);
  const GroundPlaneEstimate ground = support_.Latest().ground;
  contact_stage_.Update(t_s, sensors(), estimate(), expectation_, ground, &contacts_.Loan());
  contacts_.Publish(t_s);
  ControlInput in;
  in.t_s = t_s;
  in.sensors = &sensors();
  in.state = &estimate();
  in.contacts = &contacts_.Latest();
  in.command = command();
  if (!controller_->active()) controller_->Activate(in);
  status_ = controller_->Update(in, joint_command_.Loan());
  joint_command_.Publish(t_s);
  const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
  if (ctrl_timing_.count < ctrl_timing_t_.size()) ctrl_timing_t_[ctrl_timing_.count] = static_cast<float>(t_s);
  ctrl_timing_.Record(us);
}

void Stack::StepHalWrite() {
  if (joint_command_.sequence() == written_command_) return;
  robot_.Write(joint_command_.Latest());
  written_command_ = joint_command_.sequence();
}

void Stack::StepHal() {
  robot_.Step();
  sensors_.Write(robot_.sensors(), robot_.sensors().t_s);
}

}  // namespace alphred

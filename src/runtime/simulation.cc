#include "core/so3.h"
#include "runtime/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "control/locomotion_controller.h"
#include "control/mpc_stance.h"
#include "control/pd_stance.h"
#include "control/stand_controller.h"
#include "gait/gait_schedule.h"
#include "mpc/mpc_config.h"
#include "core/config_error.h"
#include "core/json_writer.h"
#include "estimate/ekf_estimator.h"
#include "estimate/ukf_estimator.h"

namespace alphred {
namespace {

constexpr double kRunOnAfterFallS = 1.0;   // keep simulating a little after a fall, for the log
constexpr double kLegControlRateHz = 1000.0;   // limb state machines and swing control, every HAL tick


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

sim::SimConfig MakeSimConfig(const Scenario& s) {
  sim::SimConfig c;
  c.terrain = s.terrain;
  c.ground = s.ground;
  c.sensors = s.sensors;
  c.camera = s.camera;
  c.disturbances = s.disturbances;
  c.seed = s.seed;
  c.start_mode = ModePoseName(s.mode);
  c.start_lying = s.start == StartPose::kLying;
  return c;
}

std::unique_ptr<StateEstimator> MakeEstimator(const Scenario& s, const RobotModel& p) {
  estimate::FilterConfig filter = estimate::MakeFilterConfig(s.sensors);
  filter.flat_ground = s.terrain.empty();   // the plane z = 0 only; terrain is not a plane
  switch (s.estimator) {
    case EstimatorKind::kGroundTruth: return std::make_unique<GroundTruthEstimator>();
    case EstimatorKind::kEkf: return std::make_unique<estimate::EkfEstimator>(p, filter);
    case EstimatorKind::kUkf: return std::make_unique<estimate::UkfEstimator>(p, filter);
  }
  throw ConfigError(s.file, "estimator", std::string("'") + ToString(s.estimator) + "' is not available");
}

ContactSource ContactSourceOf(const Scenario& s) {
  return s.contact_estimator == ContactEstimatorKind::kSwitch ? ContactSource::kSwitch : ContactSource::kFused;
}

std::unique_ptr<Controller> MakeController(const Scenario& s, const RobotModel& p, PlanTracker* tracker,
                                           double* rate_hz) {
  if (s.controller == ControllerKind::kStand) {
    *rate_hz = s.pd.rate_hz;   // joint PD runs at the position controller's rate (D 2.3)
    return std::make_unique<StandController>(p, ModePoseName(s.mode));
  }
  if (s.controller == ControllerKind::kMpc) {
    *rate_hz = kLegControlRateHz;
    LocomotionConfig loco;
    loco.mode = ModePoseName(s.mode);
    loco.gait = ParseGaitType(ToString(s.gait.name));
    loco.stance_s = s.gait.stance_s;
    loco.swing_s = s.gait.swing_s;
    loco.contact_source = ContactSourceOf(s);
    mpc::MpcConfig mpc = mpc::MakeMpcConfig(p);
    mpc.horizon = s.mpc.horizon;
    mpc.dt_s = s.mpc.dt_s;
    mpc.form = s.mpc.form == MpcForm::kDirect ? mpc::MpcForm::kDirect : mpc::MpcForm::kIndirect;
    mpc.swing_dynamics = s.mpc.swing_dynamics;
    mpc.weights = s.mpc.weights;
    mpc.backend = s.mpc.backend == MpcBackend::kIpopt       ? qp::QpBackendKind::kIpopt
                  : s.mpc.backend == MpcBackend::kDense     ? qp::QpBackendKind::kDense
                  : s.mpc.backend == MpcBackend::kActiveSet ? qp::QpBackendKind::kActiveSet
                                                            : qp::QpBackendKind::kRiccati;
    // Lockstep simulation: simulated time stands still while the MPC computes, so a
    // wall-clock deadline would only make runs depend on the machine's load (and break the
    // bit-for-bit determinism). Deadlines belong to real-time mode.
    mpc.deadline_us = 1e12;
    auto stance = std::make_unique<MpcStance>(p, mpc, s.mpc.rate_hz, loco.limb.step_height_m, loco.gait_start_s,
                                              s.duration_s * s.mpc.rate_hz);
    auto c = std::make_unique<LocomotionController>(p, loco, std::move(stance));
    c->SetPlanTracker(tracker);
    return c;
  }
  if (s.controller == ControllerKind::kPd) {
    *rate_hz = s.pd.rate_hz;   // D 2.3: the position PD controller runs at 700 Hz
    LocomotionConfig loco;
    loco.mode = ModePoseName(s.mode);
    loco.gait = ParseGaitType(ToString(s.gait.name));
    loco.stance_s = s.gait.stance_s;
    loco.swing_s = s.gait.swing_s;
    loco.contact_source = ContactSourceOf(s);
    PdStanceConfig pd = s.pd.gains;
    pd.mode = loco.mode;
    pd.position_output = s.pd.mode == PdOutput::kPosition;
    auto c = std::make_unique<LocomotionController>(p, loco, std::make_unique<PdStance>(p, pd));
    c->SetPlanTracker(tracker);
    return c;
  }
  throw ConfigError(s.file, "controller", std::string("'") + ToString(s.controller) + "' is not available");
}

}  // namespace

Simulation::Simulation(const Scenario& scenario)
    : scenario_(scenario),
      params_(LoadRobotModel(scenario.robot_dir)),
      robot_(std::make_unique<sim::MujocoRobot>(params_, MakeSimConfig(scenario))),
      estimator_(MakeEstimator(scenario, params_)),
      plan_tracker_(scenario.planner == PlannerKind::kStraightLine ? nullptr : std::make_unique<PlanTracker>()),
      controller_(MakeController(scenario, params_, plan_tracker_.get(), &controller_rate_hz_)),
      estimator_div_(scenario.estimator_rate_hz, robot_->tick_s()),
      controller_div_(controller_rate_hz_, robot_->tick_s()),
      log_div_(scenario.log_rate_hz, robot_->tick_s()),
      planner_div_(scenario.planner_rate_hz, robot_->tick_s()),
      metrics_(FallCriteria{params_.ModePoseByName(ModePoseName(scenario.mode)).base_height_m, 1.0,
                            scenario.mode == Mode::kCaster, 3.0},
               params_.total_mass_kg, params_.actuator.peak_torque_nm),
      log_(StandardLogColumns(),
           static_cast<std::size_t>(std::ceil(scenario.duration_s * std::min(scenario.log_rate_hz, 1.0 / robot_->tick_s()))) + 2) {
  const std::size_t calls = static_cast<std::size_t>(std::ceil(scenario.duration_s * controller_rate_hz_)) + 2;
  ctrl_timing_.us.assign(calls, 0.0f);
  ctrl_timing_t_.assign(calls, 0.0f);
  est_timing_.us.assign(static_cast<std::size_t>(std::ceil(scenario.duration_s * scenario.estimator_rate_hz)) + 2, 0.0f);
  velocity_command_ = CommandAt(0.0);
  if (plan_tracker_) {
    if (scenario.controller == ControllerKind::kStand)
      throw ConfigError(scenario.file, "planner", std::string("'") + ToString(scenario.planner) +
                                                      "' needs a locomotion controller (mpc | pd)");
    planning_ = std::make_unique<PlanningLoop>(scenario, params_, ModePoseName(scenario.mode),
                                               LocomotionConfig{}.gait_start_s,
                                               plan_tracker_.get());
  }
  // Start from a consistent state: the estimator has seen the first readings.
  UpdateEstimator();
}

VelocityCommand Simulation::CommandAt(double t) const {
  VelocityCommand v;
  for (const Command& c : scenario_.commands) {
    if (c.t_s > t + 1e-12) break;
    v = {c.vx_mps, c.vy_mps, c.yaw_rate_radps};
  }
  return v;
}

void Simulation::Tick() {
  using Clock = std::chrono::steady_clock;
  const double t = robot_->sensors().t_s;
  while (next_command_ < scenario_.commands.size() && scenario_.commands[next_command_].t_s <= t + 1e-12) {
    const Command& c = scenario_.commands[next_command_++];
    velocity_command_ = {c.vx_mps, c.vy_mps, c.yaw_rate_radps};
  }
  if (estimator_div_.Due(tick_)) {
    const auto t0 = Clock::now();
    UpdateEstimator();
    est_timing_.Record(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    est_metrics_.Add(*estimator_, *robot_->ground_truth());
  }
  // The planner between estimator and controller, outside the control cycle (it allocates).
  if (planning_ && planner_div_.Due(tick_))
    planning_->Step(t, estimator_->state(), robot_->sensors(), robot_->depth_image(), velocity_command_);
  if (controller_div_.Due(tick_)) {
    ControlInput in;
    in.t_s = t;
    in.sensors = &robot_->sensors();
    in.state = &estimator_->state();
    in.command = velocity_command_;
    const auto t0 = Clock::now();
    controller_->Update(in, command_);
    const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
    if (ctrl_timing_.count < ctrl_timing_t_.size()) ctrl_timing_t_[ctrl_timing_.count] = static_cast<float>(t);
    ctrl_timing_.Record(us);
    robot_->Write(command_);
  }
  if (log_div_.Due(tick_)) LogRow();
  robot_->Step();
  ++tick_;
  metrics_.Add(*robot_->ground_truth(), velocity_command_, controller_->reference(), robot_->motor_torque_nm(),
               robot_->positive_power_w(), robot_->tick_s());
}

void Simulation::UpdateEstimator() {
  EstimatorInput in;
  in.sensors = &robot_->sensors();
  in.truth = robot_->ground_truth();
  in.contact_probability = controller_->contact_probability();
  if (tick_ == 0)   // the controller has not run yet: the switches speak
    for (int i = 0; i < kNumLimbs; ++i) in.contact_probability[i] = in.sensors->contact[i] ? 1.0 : 0.0;
  estimator_->Update(in);
}

bool Simulation::Done() const {
  const double t = robot_->sensors().t_s;
  if (t >= scenario_.duration_s - 1e-9) return true;
  return metrics_.fell() && t >= metrics_.fall_time_s() + kRunOnAfterFallS;
}

void Simulation::LogRow() {
  double* r = log_.NewRow();
  if (!r) return;
  const hal::GroundTruth& x = *robot_->ground_truth();
  const hal::SensorFrame& s = robot_->sensors();
  const BodyReference& ref = controller_->reference();
  std::size_t k = 0;
  r[k++] = s.t_s;
  const Vec3 rpy = RollPitchYaw(x.q_WB.toRotationMatrix());
  for (int a = 0; a < 3; ++a) r[k++] = x.p_WB_m[a];
  for (int a = 0; a < 3; ++a) r[k++] = rpy[a];
  for (int a = 0; a < 3; ++a) r[k++] = x.v_WB_mps[a];
  for (int a = 0; a < 3; ++a) r[k++] = x.w_B_radps[a];
  for (int a = 0; a < 3; ++a) r[k++] = ref.p_WB_m[a];
  for (int a = 0; a < 3; ++a) r[k++] = ref.rpy_rad[a];
  for (int a = 0; a < 3; ++a) r[k++] = ref.v_WB_mps[a];
  for (int a = 0; a < 3; ++a) r[k++] = ref.w_B_radps[a];
  r[k++] = velocity_command_.vx_mps;
  r[k++] = velocity_command_.vy_mps;
  r[k++] = velocity_command_.yaw_rate_radps;
  const JointVector& tau = robot_->applied_torque_nm();
  for (int j = 0; j < kNumJoints; ++j) {
    r[k++] = command_.q_des_rad[j];
    r[k++] = s.q_rad[j];
    r[k++] = command_.qd_des_radps[j];
    r[k++] = s.qd_radps[j];
    r[k++] = command_.tau_ff_nm[j];
    r[k++] = tau[j];
  }
  const std::array<double, kNumLimbs> contact_p = controller_->contact_probability();
  for (int i = 0; i < kNumLimbs; ++i) {
    r[k++] = ref.contact[i] ? 1.0 : 0.0;
    r[k++] = s.contact[i] ? 1.0 : 0.0;
    r[k++] = contact_p[i];
    for (int a = 0; a < 3; ++a) r[k++] = x.f_WF_n[i][a];
    for (int a = 0; a < 3; ++a) r[k++] = x.p_WF_m[i][a];
    r[k++] = ref.limb_state[i];
  }
  r[k++] = controller_->solver_failures();
  r[k++] = robot_->rejected_commands();
  const BodyState& e = estimator_->state();
  const Vec3 est_rpy = RollPitchYaw(e.q_WB.toRotationMatrix());
  for (int a = 0; a < 3; ++a) r[k++] = e.p_WB_m[a];
  for (int a = 0; a < 3; ++a) r[k++] = est_rpy[a];
  for (int a = 0; a < 3; ++a) r[k++] = e.v_WB_mps[a];
}

const std::vector<PlanRecord>& Simulation::plan_records() const {
  static const std::vector<PlanRecord> kNone;
  return planning_ ? planning_->records() : kNone;
}

bool Simulation::WriteTimingCsv(const std::string& path) const {
  std::string text = "t_s,controller_us\n";
  char buf[64];
  const std::size_t n = std::min(ctrl_timing_.count, ctrl_timing_.us.size());
  for (std::size_t i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof(buf), "%.6f,%.3f\n", ctrl_timing_t_[i], ctrl_timing_.us[i]);
    text += buf;
  }
  return WriteFileAtomic(path, text);
}

}  // namespace alphred

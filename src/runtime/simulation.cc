#include "runtime/simulation.h"

#include "core/config_error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/atomic_file.h"
#include "runtime/safe_sit.h"

namespace alphred {
namespace {

constexpr double kRunOnAfterFallS = 1.0;   // keep simulating a little after a fall, for the log

sim::SimConfig MakeSimConfig(const Scenario& s) {
  sim::SimConfig c;
  c.terrain = s.terrain;
  c.ground = s.ground;
  c.sensors = s.sensors;
  c.camera = s.camera;
  c.disturbances = s.disturbances;
  c.seed = s.seed;
  c.start_pose = PoseOf(s.mode);
  c.start_lying = s.start == StartPose::kLying;
  c.payload = s.payload;
  c.actuator_strength = s.actuator_strength;
  c.packages = s.packages;
  return c;
}

// A start pose that cannot stand on the scenario's terrain is the scenario's fault: exit 2.
std::unique_ptr<sim::MujocoRobot> MakeRobot(const RobotModel& p, const Scenario& s) {
  try {
    return std::make_unique<sim::MujocoRobot>(p, MakeSimConfig(s));
  } catch (const sim::StartPoseError& e) {
    throw ConfigError(s.file, "terrain", e.what());
  }
}

// The HAL-side safety layer: the one asked for, or with `faults:` the default one (a fault
// run is about what the safety layer does); with the safe sit to the robot's sit pose.
std::unique_ptr<SafetyLayer> MakeSafety(const Scenario& s, const SafetyLayerConfig* asked, const RobotModel& p,
                                        hal::RobotInterface& robot) {
  if (!asked && s.faults.empty()) return nullptr;
  SafetyLayerConfig c = asked ? *asked : SafetyLayerConfig{};
  c.safe_sit = true;
  c.sit_q_rad = SitPoseJoints(p);
  return std::make_unique<SafetyLayer>(robot, c);
}

LockstepRates MakeRates(const Scenario& s, const Stack& stack) {
  LockstepRates r;
  r.estimator_hz = s.estimator_rate_hz;
  r.planner_hz = s.planner_rate_hz;
  r.controller_hz = stack.controller_rate_hz();
  r.log_hz = s.log_rate_hz;
  return r;
}

}  // namespace

Simulation::Simulation(const Scenario& scenario, const SafetyLayerConfig* safety) : Simulation(scenario, nullptr, safety) {}

Simulation::Simulation(const Scenario& scenario, CommandSource& commands, const SafetyLayerConfig* safety)
    : Simulation(scenario, &commands, safety) {}

Simulation::Simulation(const Scenario& scenario, CommandSource* commands, const SafetyLayerConfig* safety)
    : scenario_(scenario),
      params_(LoadRobotModel(scenario.robot_dir)),
      robot_(MakeRobot(params_, scenario)),
      safety_(MakeSafety(scenario, safety, params_, *robot_)),
      timeline_(scenario.commands, scenario.tasks),
      stack_(std::make_unique<Stack>(scenario, params_, safety_ ? static_cast<hal::RobotInterface&>(*safety_) : *robot_,
                                     commands ? *commands : timeline_, robot_->start_ground_height_m())),
      driver_(*stack_, robot_->tick_s(), MakeRates(scenario, *stack_)),
      log_(static_cast<std::size_t>(
               std::ceil(scenario.duration_s * std::min(scenario.log_rate_hz, 1.0 / robot_->tick_s()))) +
           2),
      scorer_(FallCriteria{params_.mode_pose(PoseOf(scenario.mode)).base_height_m, 1.0,
                           scenario.mode == Mode::kCaster, 3.0},
              params_.total_mass_kg, params_.actuator.peak_torque_nm) {
  if (safety_) {
    safety_->WatchAttitude(&stack_->estimate());
    safety_->WatchHeartbeats(&stack_->heartbeats());
  }
  if (scenario.runtime.processes) {
    if (process_link::free_running().enabled) {   // serve --free-running: each child at its scenario rate
      process_link::FreeRunning f = process_link::free_running();
      f.estimator_hz = scenario.estimator_rate_hz;
      f.controller_hz = stack_->controller_rate_hz();
      f.mpc_hz = scenario.mpc.rate_hz;
      process_link::SetFreeRunning(f);
    }
    process_estimator_ =
        std::make_unique<ProcessEstimator>(stack_->local_estimator(), stack_->heartbeats().estimator);
    stack_->UseRemoteEstimator(process_estimator_.get(), process_estimator_.get());
    if (stack_->mpc()) process_mpc_ = std::make_unique<ProcessMpc>(*stack_->mpc());
    // Every scenario: its mode requests fit the record that crosses back (kMaxModeRequests,
    // checked at load); an operator's requests cross in ControlCycleInput.
    process_controller_ = std::make_unique<ProcessController>(*stack_);
    stack_->UseRemoteController(process_controller_.get());
    if (stack_->has_planner()) {   // planner: zmp_qp | nlp
      process_planner_ = std::make_unique<ProcessPlanner>(*stack_);
      stack_->UseRemotePlanner(process_planner_.get());
    }
  }
}

Simulation::~Simulation() {
  if (stack_) {   // the proxies go first
    stack_->UseRemotePlanner(nullptr);
    stack_->UseRemoteController(nullptr);
    stack_->UseRemoteEstimator(nullptr, nullptr);
  }
}

// The nominal base height of the machine's state now (DESIGN.md: "fell" is below half the
// current mode's nominal); in a transition the lower of its two ends' (sitting down onto the
// casters, rising from them).
double Simulation::NominalHeightNow() const {
  auto height = [&](MachineState s) {
    switch (s) {
      case MachineState::kLying:
      case MachineState::kCaster: return params_.mode_pose(ModePoseId::kCaster).base_height_m;
      case MachineState::kOmni: return params_.mode_pose(ModePoseId::kOmni).base_height_m;
      case MachineState::kDynamic:
      case MachineState::kPronk: return params_.mode_pose(ModePoseId::kDynamic).base_height_m;
      case MachineState::kTripod: return params_.mode_pose(ModePoseId::kTripod).base_height_m;
      case MachineState::kBiped: return params_.mode_pose(ModePoseId::kBiped).base_height_m;
    }
    return params_.mode_pose(ModePoseId::kOmni).base_height_m;
  };
  // Damping or the safe sit lowers the body onto its casters on purpose: judged as lying.
  if (safety_ && safety_->damping()) return height(MachineState::kLying);
  // The machine's, wherever the control cycle runs (the controller's process reports it).
  double h = height(stack_->machine_state());
  if (const TransitionRecord* open = stack_->open_transition()) h = std::min({h, height(open->from), height(open->to)});
  return h;
}

void Simulation::Tick() {
  // A loop that is a process is killed for real (SIGKILL, reaped) from the tick its `kill`
  // fault starts, and stopped (SIGSTOP, then SIGCONT) for its `stall`. The stack sends it
  // nothing meanwhile (the same schedule), so lockstep never waits on a stopped process.
  const double t = robot_->sensors().t_s;
  const FaultSchedule& faults = stack_->faults();
  auto apply = [&](process_link::Child& process, FaultProcess which) {
    if (!process.alive()) return;
    if (faults.Killed(which, t)) process.Kill(t);
    else process.Pause(faults.Stopped(which, t));
  };
  if (process_estimator_) apply(process_estimator_->process(), FaultProcess::kEstimator);
  if (process_controller_) apply(process_controller_->process(), FaultProcess::kController);
  if (process_planner_) apply(process_planner_->process(), FaultProcess::kPlanner);
  if (process_mpc_) apply(process_mpc_->process(), FaultProcess::kMpc);
  driver_.Tick(this);
}

void Simulation::OnEstimated() {
  if (!estimate_failure_ && !AllFinite(stack_->estimate())) estimate_failure_ = "the state estimate became non-finite";
  scorer_.AddEstimate(stack_->estimator(), *robot_->ground_truth());
}

void Simulation::OnLogDue() { log_.Row(*stack_, *robot_); }

void Simulation::OnStepped() {
  scorer_.SetNominalHeight(NominalHeightNow());
  scorer_.AddTick(*robot_->ground_truth(), stack_->command().velocity, stack_->reference(),
                  robot_->motor_torque_nm(), robot_->positive_power_w(), robot_->tick_s());
  // The task the running mode performs, if any (tasks are scored from the truth), wherever
  // the control cycle runs.
  task_scorer_.Add(stack_->task_activity(), *robot_->ground_truth(), robot_->tick_s());
}

bool Simulation::Done() const {
  if (simulation_failure()) return true;   // nothing after a blow-up is physics, nor after a NaN estimate control
  const double t = robot_->sensors().t_s;
  if (t >= scenario_.duration_s - 1e-9) return true;
  return scorer_.fell() && t >= scorer_.fall_time_s() + kRunOnAfterFallS;
}

const std::vector<PlanRecord>& Simulation::plan_records() const {
  static const std::vector<PlanRecord> kNone;
  return stack_->planning() ? stack_->planning()->records() : kNone;
}

bool Simulation::WriteTimingCsv(const std::string& path) const {
  std::string text = "t_s,controller_us\n";
  char buf[64];
  const TimingBuffer& timing = stack_->controller_timings();
  const std::vector<float>& t = stack_->controller_timing_t();
  const std::size_t n = std::min(timing.count, timing.us.size());
  for (std::size_t i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof(buf), "%.6f,%.3f\n", t[i], timing.us[i]);
    text += buf;
  }
  return WriteFileAtomic(path, text);
}

}  // namespace alphred

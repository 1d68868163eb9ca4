#include "runtime/stack.h"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <limits>

#include "control/locomotion_controller.h"
#include "control/mpc_stance.h"
#include "control/pd_stance.h"
#include "behavior/mode_factory.h"
#include "behavior/caster_mode.h"
#include "behavior/dynamic_mode.h"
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

// The estimator is settled (a mode machine precondition) this long after the start, with a
// velocity and tilt standard deviation below these (the filters' own covariance).
constexpr double kEstimatorSettleS = 0.5;
constexpr double kSettledVelocityStd = 0.05;   // m/s
constexpr double kSettledAttitudeStd = 0.02;   // rad

BehaviorConfig MakeBehaviorConfig(const Scenario& s, const RobotModel& p) {
  BehaviorConfig b;
  b.gait = s.gait;
  b.plans = s.planner != PlannerKind::kStraightLine;
  b.foot_radius_m = p.foot_radius_m;
  b.roles = p.roles;
  return b;
}

std::unique_ptr<StateEstimator> MakeEstimator(const Scenario& s, const RobotModel& p, double start_ground_z_m) {
  estimate::FilterConfig filter = estimate::MakeFilterConfig(s.sensors);
  filter.flat_ground = s.terrain.empty();   // the plane z = 0 only; terrain is not a plane
  filter.ground_z_m = start_ground_z_m;     // where the world frame's z starts: the surface under the feet
  filter.still_update = s.estimator_still_update;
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
  c.source = s.controller == ControllerKind::kStand ? ContactSource::kSwitch : s.contact_estimator;
  return c;
}

// The locomotion controllers' common part (MPC and PD stance).
LocomotionConfig MakeLocomotionConfig(const Scenario& s) {
  LocomotionConfig loco;
  loco.pose = PoseOf(s.mode);
  return loco;
}

mpc::MpcConfig MakeMpcConfig(const Scenario& s, const RobotModel& p) {
  // The robot's body and weights (mpc::MakeMpcConfig), with what the file's `mpc:` sets.
  mpc::MpcConfig mpc = mpc::MakeMpcConfig(p);
  mpc.horizon = s.mpc.horizon;
  mpc.dt_s = s.mpc.dt_s;
  mpc.form = s.mpc.form;
  mpc.backend = s.mpc.backend;
  mpc.swing_dynamics = s.mpc.swing_dynamics;
  mpc.swing_reaction = s.mpc.swing_reaction;
  mpc.swing_prediction_delay_s = s.mpc.swing_prediction_delay_s;
  mpc.swing_force_reference = s.mpc.swing_force_reference;
  mpc.weights = s.mpc.weight_overrides.Over(mpc.weights);
  // Lockstep simulation: simulated time stands still while the MPC computes, so a
  // wall-clock deadline would only make runs depend on the machine's load (and break the
  // bit-for-bit determinism). Deadlines belong to real-time mode.
  mpc.deadline_us = 1e12;
  return mpc;
}

// The modes the scenario uses: its `mode:`, every `commands[].mode`, and the caster mode's
// rise for `start: lying` when this build has one.
std::array<bool, kNumLocomotionModes> WantedModes(const Scenario& s) {
  std::array<bool, kNumLocomotionModes> wanted{};
  wanted[static_cast<int>(s.mode)] = true;
  for (const Command& c : s.commands)
    if (c.has_mode) wanted[static_cast<int>(c.mode)] = true;
  // The approach lies down on the casters itself (behavior/manip_approach.h).
  for (const ScenarioTask& t : s.tasks)
    if (t.request.kind == TaskKind::kApproach) wanted[static_cast<int>(Mode::kCaster)] = true;
  return wanted;
}

// The scenario's boxes and steps as the modes' a-priori map (behavior/known_terrain.h); slopes
// and random blocks are not in it. Only for a scenario that uses the tripod (its entry is the
// one reader): more items than the map holds is a load error.
KnownTerrain KnownTerrainOf(const Scenario& s, const std::array<bool, kNumLocomotionModes>& wanted) {
  KnownTerrain known;
  if (!wanted[static_cast<int>(Mode::kTripod)]) return known;
  for (std::size_t i = 0; i < s.terrain.size(); ++i) {
    const sim::TerrainItem& t = s.terrain[i];
    KnownBox b;
    if (t.type == sim::TerrainType::kBox) {
      for (int k = 0; k < 3; ++k) {
        b.min_W_m[k] = t.pos_W_m[k] - 0.5 * t.size_m[k];
        b.max_W_m[k] = t.pos_W_m[k] + 0.5 * t.size_m[k];
      }
    } else if (t.type == sim::TerrainType::kStep) {   // the plateau from x_m on
      b.min_W_m = Vec3(t.x_m, -sim::kMaxArenaM, 0.0);
      b.max_W_m = Vec3(2.0 * sim::kMaxArenaM, sim::kMaxArenaM, t.height_m);
    } else {
      continue;
    }
    if (!known.Add(b))
      throw ConfigError(s.file, "terrain[" + std::to_string(i) + "]",
                        "the tripod's a-priori map holds at most " + std::to_string(kMaxKnownBoxes) +
                            " boxes and steps (behavior/known_terrain.h)");
  }
  return known;
}

bool HasModeRequests(const Scenario& s) {
  for (const Command& c : s.commands)
    if (c.has_mode) return true;
  for (const ScenarioTask& t : s.tasks)
    if (t.request.kind == TaskKind::kApproach) return true;   // its lie-down
  return false;
}

// What a mode needs and cannot have: a load error naming the key (exit 2).
void CheckModes(const Scenario& s, const ModeSet& set) {
  const auto missing = [&](Mode m) { return m != Mode::kOmni && !set.modes[static_cast<int>(m)]; };
  if (missing(s.mode))
    throw ConfigError(s.file, "mode", std::string("mode '") + ToString(s.mode) + "' is not available in this build");
  for (std::size_t i = 0; i < s.commands.size(); ++i) {
    const Command& c = s.commands[i];
    const std::string key = "commands[" + std::to_string(i) + "].mode";
    if (c.has_mode && missing(c.mode))
      throw ConfigError(s.file, key, std::string("mode '") + ToString(c.mode) + "' is not available in this build");
    if (c.has_mode && s.planner != PlannerKind::kStraightLine)
      throw ConfigError(s.file, key,
                        std::string("mode changes need planner: straight_line (the ") + ToString(s.planner) +
                            " planner plans for one stance)");
  }
  for (std::size_t i = 0; i < s.tasks.size(); ++i) {
    if (s.tasks[i].request.kind != TaskKind::kApproach) continue;
    const std::string key = "tasks[" + std::to_string(i) + "].type";
    if (missing(Mode::kCaster))
      throw ConfigError(s.file, key, "approach lies down on the casters: mode 'caster' is not available in this build");
    if (s.planner != PlannerKind::kStraightLine)
      throw ConfigError(s.file, key, std::string("approach changes modes: it needs planner: straight_line (the ") +
                                         ToString(s.planner) + " planner plans for one stance)");
  }
}

}  // namespace

Stack::Stack(const Scenario& s, const RobotModel& p, hal::RobotInterface& robot, CommandSource& commands,
             double start_ground_z_m)
    : faults_(s.faults, s.sensors.latency_s),
      robot_(robot),
      commands_(commands),
      controller_rate_hz_(ControllerRateHz(s)),
      behavior_(MakeBehaviorConfig(s, p)),
      estimator_(MakeEstimator(s, p, start_ground_z_m)),
      contact_stage_(p, MakeContactStageConfig(s)) {
  if (s.controller == ControllerKind::kMpc) {
    const mpc::MpcConfig mpc = MakeMpcConfig(s, p);
    mpc_ = std::make_unique<MpcUnit>(mpc, s.duration_s * s.mpc.rate_hz, &mpc_request_, &mpc_solution_);
  }
  // The scenario's legged controller in a pose: omni's hub and the legged modes share it
  // (and, with the MPC, the one MPC unit: only the active controller posts to it).
  const LeggedControllerBuilder legged = [this, &s, &p](ModePoseId pose) -> std::unique_ptr<Controller> {
    switch (s.controller) {
      case ControllerKind::kStand: return std::make_unique<StandController>(p, pose);
      case ControllerKind::kMpc: {
        LocomotionConfig loco = MakeLocomotionConfig(s);
        loco.pose = pose;
        const mpc::MpcConfig mpc = MakeMpcConfig(s, p);
        MpcPort port;
        port.request = &mpc_request_;
        port.solution = &mpc_solution_;
        port.trigger = &mpc_gate_;   // lockstep: solved as posted (unless a fault stops the MPC)
        port.timings = &mpc_->timings();
        return std::make_unique<LocomotionController>(
            p, loco, std::make_unique<MpcStance>(p, mpc, s.mpc.rate_hz, loco.limb.step_height_m, port));
      }
      case ControllerKind::kPd: {
        LocomotionConfig loco = MakeLocomotionConfig(s);
        loco.pose = pose;
        PdStanceConfig pd = s.pd.gains;
        pd.pose = pose;
        pd.position_output = s.pd.mode == PdOutput::kPosition;
        return std::make_unique<LocomotionController>(p, loco, std::make_unique<PdStance>(p, pd));
      }
    }
    throw ConfigError(s.file, "controller", std::string("'") + ToString(s.controller) + "' is not available");
  };
  ModeFactoryInput factory;
  factory.model = &p;
  factory.legged = legged;
  factory.stand_controller = s.controller == ControllerKind::kStand;
  factory.lying_start = s.start == StartPose::kLying;
  factory.wanted = WantedModes(s);
  factory.terrain = KnownTerrainOf(s, factory.wanted);
  if (factory.lying_start) factory.wanted[static_cast<int>(Mode::kCaster)] = true;   // its rise, if built
  ModeSet modes = MakeModes(factory);
  CheckModes(s, modes);
  ControllerContext context;
  context.schedule = &behavior_.schedule();
  context.plan = behavior_.plan();
  context.support = &support_;
  ModeMachineStart start;
  // Lying on the casters: the rise to omni first, unless the scenario starts in caster mode.
  start.state = s.start == StartPose::kLying && s.mode != Mode::kCaster ? MachineState::kLying : StateOf(s.mode);
  std::size_t requests = 0;
  for (const Command& c : s.commands) requests += c.has_mode ? 1 : 0;
  for (const ScenarioTask& t : s.tasks) requests += t.request.kind == TaskKind::kApproach ? 1 : 0;   // its lie-down
  // Each request makes at most two transitions (X -> omni -> Y), each a timeline entry.
  start.capacity = 2 * requests + 4;
  machine_ = std::make_unique<ModeMachine>(std::move(modes), &behavior_, context, start);
  mode_requests_ = HasModeRequests(s);
  tasks_ = !s.tasks.empty();
  if (tasks_) {
    // After a pick: the payload to the legged controllers' MPCs, the magnet held, carry_to
    // (behavior/manip_carry.h).
    caster_ = dynamic_cast<const CasterMode*>(machine_->mode_behavior(LocomotionMode::kCaster));
    const auto stance_of = [](Controller* c) -> MpcStance* {
      auto* loco = dynamic_cast<LocomotionController*>(c);
      return loco ? dynamic_cast<MpcStance*>(&loco->stance()) : nullptr;
    };
    auto* dynamic = dynamic_cast<DynamicMode*>(machine_->mode_behavior(LocomotionMode::kDynamic));
    mpc::SrbBody robot_body;
    if (s.controller == ControllerKind::kMpc) robot_body.params = mpc::RobotSrbParams(MakeMpcConfig(s, p));
    ManipCarryConfig carry;
    carry.payload_model = s.mpc.payload_model;
    carry_ = std::make_unique<ManipCarry>(
        robot_body, std::array<MpcStance*, ManipCarry::kMaxStances>{stance_of(&machine_->hub()), dynamic ? stance_of(&dynamic->legged()) : nullptr},
        carry);
    // The approach before a belly pick (behavior/manip_approach.h): on a robot with the tools.
    if (p.tools() != nullptr && p.tools()->faced_limb >= 0) carry_->EnableApproach(p);
  }
  if (behavior_.plan()) {
    if (s.controller == ControllerKind::kStand)
      throw ConfigError(s.file, "planner",
                        std::string("'") + ToString(s.planner) + "' needs a locomotion controller (mpc | pd)");
    planning_ = std::make_unique<PlanningLoop>(s.planning, s.planner, s.duration_s, p, PoseOf(s.mode), behavior_.schedule(), *behavior_.plan(),
                                               *behavior_.plan_inbox());
  }
  const std::size_t calls = static_cast<std::size_t>(std::ceil(s.duration_s * controller_rate_hz_)) + 2;
  ctrl_timing_.us.assign(calls, 0.0f);
  ctrl_timing_t_.assign(calls, 0.0f);
  est_timing_.us.assign(static_cast<std::size_t>(std::ceil(s.duration_s * s.estimator_rate_hz)) + 2, 0.0f);
  if (const double delay = faults_.MaxSensorDelayS(); delay > 0.0)
    delay_line_.resize(static_cast<std::size_t>(std::ceil(delay / robot_.tick_s())) + 2);
  routed_ = !delay_line_.empty() || faults_.Has(FaultStream::kSensors);
  sensors_.Write(robot_.sensors(), robot_.sensors().t_s);
  est_sensors_.Write(robot_.sensors(), robot_.sensors().t_s);
  t_start_s_ = time_s();
  StepCommands(time_s());
  // Start from a consistent state: the estimator has seen the first readings.
  UpdateEstimator();
}

Stack::~Stack() = default;

void Stack::StepCommands(double t_s) {
  const ControlCommand& c = commands_.Poll(t_s);
  // Requests are edges; the controller runs slower than the command loop, so they wait here
  // for the next control cycle (a later request replaces one not yet taken).
  if (c.mode.requested) pending_mode_ = c.mode;
  if (c.gait.requested) pending_gait_ = c.gait;
  command_.Write(c, t_s);
}

bool Stack::EstimatorSettled(double t_s) const {
  const BodyState& x = estimate();
  if (!x.valid || t_s - t_start_s_ < kEstimatorSettleS) return false;
  BodyCov P;
  if (!estimator().BodyCovariance(&P)) return true;   // ground truth: nothing to settle
  // Velocity and tilt uncertainty small enough to stand a quasi-static step on. Not yaw (the
  // body-frame z of dth near level): no leg-kinematics filter observes it, its variance only
  // grows, and after a trot it would keep every later mode from being entered.
  return P.block<3, 3>(3, 3).trace() < 3 * kSettledVelocityStd * kSettledVelocityStd &&
         P(6, 6) + P(7, 7) < 2 * kSettledAttitudeStd * kSettledAttitudeStd;
}

std::array<double, kNumLimbs> Stack::AnchorProbabilities() const {
  if (contacts_.empty()) return SwitchProbabilities(sensors());   // no contact stage yet: the switches speak
  return alphred::AnchorProbabilities(contacts_.Latest(), support_.empty() ? nullptr : &support_.Latest());
}

void Stack::StepEstimator() {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  // One beat per estimate published: the loop's liveness. Not only per estimate of a new frame:
  // then a sensor-latency step of L stopped the beat for L + 1 ms (the first frame after the
  // step, 1 ms newer than the last, arrives L later) + up to one estimator period (seen at
  // 400 Hz), 21-23.5 ms for 20 ms, so the data's age (SafetyLayer's estimate_stale) read as a
  // dead estimator. An estimator process counts its own the same way, in shared memory.
  if (!remote_beats_) ++beats_.estimator;
  UpdateEstimator();
  if (remote_beats_) beats_.estimator = remote_beats_->beats();
  est_timing_.Record(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
}

void Stack::UpdateEstimator() {
  EstimatorInput in;
  in.sensors = &estimator_sensors();
  in.truth = robot_.ground_truth();
  in.contact_probability = AnchorProbabilities();
  in.body_still = !support_.empty() && support_.Latest().body_still;
  in.body_parked = !support_.empty() && support_.Latest().body_parked;
  StateEstimator& estimator = remote_estimator_ ? *remote_estimator_ : *estimator_;
  estimator.Update(in);
  if (reanchor_height_) {
    estimator.ReanchorHeight(remote_controller_ ? remote_anchor_z_W_m_ : machine_->height_anchor_feet_z_W_m());
    reanchor_height_ = false;
  }
  if (faults_.NanEstimate(in.sensors->t_s)) {
    BodyState nan = estimator.state();   // a fault (faults.h): the estimate made NaN on its way out
    nan.v_WB_mps.setConstant(std::numeric_limits<double>::quiet_NaN());
    estimate_.Write(nan, in.sensors->t_s);
  } else {
    estimate_.Write(estimator.state(), in.sensors->t_s);
  }
}

void Stack::StepPlanner(double t_s) {
  if (!planning_) return;
  behavior_.AdvancePlan(t_s);
  if (remote_planner_) {   // the planner's process: the same inputs, its plan into the same inbox
    remote_planner_->Run(t_s, estimate(), sensors(), robot_.depth_image(), command().velocity,
                         *behavior_.plan_inbox(), *planning_);
    beats_.planner = remote_planner_->beats();
    return;
  }
  planning_->Step(t_s, estimate(), sensors(), robot_.depth_image(), command().velocity);
  ++beats_.planner;
}

void Stack::StepController(double t_s) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  if (remote_controller_) StepRemoteController(t_s);
  else ControlCycle(t_s, robot_.sensors().t_s, EstimatorSettled(t_s));
  const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
  if (ctrl_timing_.count < ctrl_timing_t_.size()) ctrl_timing_t_[ctrl_timing_.count] = static_cast<float>(t_s);
  ctrl_timing_.Record(us);
}

void Stack::ControlCycle(double t_s, double t_hal_s, bool estimator_settled) {
  cycle_t_hal_s_ = t_hal_s;
  if (mpc_) mpc_->Poll();   // an MPC process free-running: its latest solution (else nothing)
  behavior_.AdvancePlan(t_s);
  machine_->Expect(t_s, &expectation_);
  const GroundPlaneEstimate ground = support_.Latest().ground;
  contact_stage_.Update(t_s, sensors(), estimate(), expectation_, ground, &contacts_.Loan());
  contacts_.Publish(t_s);
  ControlInput in;
  in.t_s = t_s;
  in.sensors = &sensors();
  in.state = &estimate();
  in.contacts = &contacts_.Latest();
  in.command = command();
  in.command.mode = pending_mode_;
  in.command.gait = pending_gait_;
  pending_mode_ = ModeRequest{};
  pending_gait_ = GaitRequest{};
  if (carry_) {
    const task::PackageOnBody* held = nullptr;
    if (caster_ && caster_->manipulation_tasks().holding())
      held = &caster_->manipulation_tasks().payload(caster_->manipulation_tasks().held_record());
    MachineView view;
    view.state = machine_->state();
    view.in_transition = machine_->in_transition();
    view.gait = behavior_.schedule().gait();
    carry_->Update(in, held, view, &in.command);
  }
  MachineInput min;
  min.control = in;
  min.estimator_settled = estimator_settled;
  hal::JointCommand& joints = joint_command_.Loan();
  status_ = machine_->Update(min, joints);
  if (carry_) carry_->After(joints);
  // A mode's legs hold the body on the ground again after no foot anchored the estimator
  // (the caster's rise): its height is re-anchored on them at the estimator's next tick.
  if (machine_->height_anchor_requests() != height_anchors_seen_) {
    height_anchors_seen_ = machine_->height_anchor_requests();
    reanchor_height_ = true;
  }
  joint_command_.Publish(t_s);
  ++beats_.controller;
  if (mpc_)
    BeatMpc(mpc_request_.sequence(), mpc_solution_.empty() ? 0 : mpc_solution_.Latest().request_sequence,
            mpc_solution_.sequence(), t_hal_s);
}

// The HAL process's side of a control cycle in the controller's process: the mailboxes'
// values out, the cycle's outputs back into the same mailboxes, as ControlCycle leaves them.
void Stack::StepRemoteController(double t_s) {
  ControlCycleInput& in = remote_controller_->input();
  in.t_s = t_s;
  in.t_hal_s = robot_.sensors().t_s;
  in.sensors = sensors();
  in.estimate = estimate();
  in.estimate_stamp_s = estimate_.stamp_s();
  in.command = command();
  // Requests are edges: numbered, and sent with every input until the process took them (in
  // lockstep that is this input's answer; free-running perhaps a later one).
  if (pending_mode_.requested || pending_gait_.requested) {
    if (pending_mode_.requested) remote_mode_sent_ = pending_mode_;
    if (pending_gait_.requested) remote_gait_sent_ = pending_gait_;
    ++in.requests;
  }
  in.command.mode = remote_mode_sent_;
  in.command.gait = remote_gait_sent_;
  in.command_stamp_s = command_.stamp_s();
  in.estimator_settled = EstimatorSettled(t_s);
  pending_mode_ = ModeRequest{};
  pending_gait_ = GaitRequest{};
  // A plan published since the last cycle (the planner runs in this process) goes first.
  if (const Mailbox<WorldPlan>* inbox = behavior_.plan_inbox(); inbox && inbox->sequence() != remote_plan_sent_) {
    remote_plan_sent_ = inbox->sequence();
    remote_controller_->SendPlan(inbox->Latest(), remote_plan_sent_, inbox->stamp_s());
  }
  in.plan_sequence = remote_plan_sent_;
  const ControlCycleOutput& out = remote_controller_->Run();
  remote_cycle_ = &out;
  if (out.requests_taken == in.requests) {
    remote_mode_sent_ = ModeRequest{};
    remote_gait_sent_ = GaitRequest{};
  }
  contacts_.Write(out.contacts, t_s);
  if (out.support_sequence != remote_support_seen_) {   // the controller reported its support anew
    remote_support_seen_ = out.support_sequence;
    support_.Write(out.support, out.support_stamp_s);
  }
  status_ = out.status;
  if (out.height_anchor_requests != height_anchors_seen_) {
    height_anchors_seen_ = out.height_anchor_requests;
    remote_anchor_z_W_m_ = out.height_anchor_feet_z_W_m;
    reanchor_height_ = true;
  }
  joint_command_.Write(out.joint_command, t_s);
  while (remote_solve_timings_.count < out.solves) remote_solve_timings_.Record(out.last_solve_us);
  if (out.tasks_sequence != remote_tasks_seen_) {   // the modes' task records changed there
    // Free-running: perhaps a later one, or (a busy read) the previous one, read again next tick.
    const ControllerTasksMessage& tasks = remote_controller_->tasks(out.tasks_sequence);
    remote_tasks_seen_ = tasks.sequence;
    if (tasks.sequence > 0) LoadTasks(tasks);
  }
  if (out.modes_sequence != remote_modes_seen_) {   // the mode machine's record changed there
    const ControllerModesMessage& modes = remote_controller_->modes(out.modes_sequence);   // as the tasks
    remote_modes_seen_ = modes.sequence;
    if (modes.sequence > 0) remote_modes_ = &modes;
  }
  beats_.controller = remote_controller_->beats();
  if (mpc_) BeatMpc(out.mpc_requests, out.mpc_answered, out.mpc_solutions, in.t_hal_s);
}

void Stack::RunControlCycle(const ControlCycleInput& in, ControlCycleOutput* out) {
  sensors_.Write(in.sensors, in.sensors.t_s);
  estimate_.Write(in.estimate, in.estimate_stamp_s);
  command_.Write(in.command, in.command_stamp_s);
  const bool new_requests = in.requests != requests_taken_;   // taken once (ControlCycleInput::requests)
  pending_mode_ = new_requests ? in.command.mode : ModeRequest{};
  pending_gait_ = new_requests ? in.command.gait : GaitRequest{};
  requests_taken_ = in.requests;
  ControlCycle(in.t_s, in.t_hal_s, in.estimator_settled);
  out->input_sequence = in.sequence;
  out->requests_taken = requests_taken_;
  out->joint_command = joint_command_.Latest();
  out->status = status_;
  const Controller& c = machine_->commanding();
  out->reference = c.reference();
  const ControllerStats stats = c.stats();
  out->solver_failures = stats.solver_failures;
  out->safe_stand = stats.safe_stand;
  out->contacts = contacts_.Latest();
  out->support_sequence = support_.sequence();
  out->support = support_.Latest();
  out->support_stamp_s = support_.stamp_s();
  out->height_anchor_requests = machine_->height_anchor_requests();
  out->height_anchor_feet_z_W_m = machine_->height_anchor_feet_z_W_m();
  out->mpc_requests = mpc_request_.sequence();
  out->mpc_answered = mpc_solution_.empty() ? 0 : mpc_solution_.Latest().request_sequence;
  out->mpc_solutions = mpc_solution_.sequence();
  out->has_solve_timings = stats.solve_timings != nullptr;
  out->solves = stats.solve_timings ? stats.solve_timings->count : 0;
  const std::size_t kept = stats.solve_timings ? std::min(out->solves, stats.solve_timings->us.size()) : 0;
  out->last_solve_us = kept > 0 ? stats.solve_timings->us[kept - 1] : 0.0f;
  out->machine_state = machine_->state();
  out->in_transition = machine_->in_transition();
  out->task_activity = task_activity();
  out->controller_name = c.name();
}

TaskActivity Stack::task_activity() const {
  if (remote_cycle_) return remote_cycle_->task_activity;
  TaskActivity activity;
  for (int m = 0; m < kNumLocomotionModes && activity.task < 0; ++m)
    if (const ModeBehavior* mode = machine_->mode_behavior(static_cast<LocomotionMode>(m)))
      activity = mode->task_activity();
  return activity;
}

void Stack::SaveTasks(ControllerTasksMessage* out) const {
  for (int m = 0; m < kNumLocomotionModes; ++m)
    if (const ModeBehavior* mode = machine_->mode_behavior(static_cast<LocomotionMode>(m)))
      mode->SaveTasks(&out->modes[m]);
  if (carry_) carry_->SaveResults(&out->carry);
}

void Stack::SaveModes(ControllerModesMessage* out) const {
  out->timeline_size = machine_->timeline_size();
  for (int i = 0; i < std::min(out->timeline_size, ControllerModesMessage::kCapacity); ++i)
    out->timeline[i] = machine_->timeline()[i];
  out->transitions_size = machine_->transitions_size();
  for (int i = 0; i < std::min(out->transitions_size, ControllerModesMessage::kCapacity); ++i)
    out->transitions[i] = machine_->transitions()[i];
  out->dropped_records = machine_->dropped_records();
}

void Stack::LoadTasks(const ControllerTasksMessage& in) {
  for (int m = 0; m < kNumLocomotionModes; ++m)
    if (ModeBehavior* mode = machine_->mode_behavior(static_cast<LocomotionMode>(m))) mode->LoadTasks(in.modes[m]);
  if (carry_) carry_->LoadResults(in.carry);
}

const BodyReference& Stack::reference() const {
  return remote_cycle_ ? remote_cycle_->reference : machine_->commanding().reference();
}

ControllerStats Stack::controller_stats() const {
  ControllerStats stats = machine_->commanding().stats();
  if (remote_cycle_) {
    stats.solver_failures = remote_cycle_->solver_failures;
    stats.safe_stand = remote_cycle_->safe_stand;
    stats.solve_timings = remote_cycle_->has_solve_timings ? &remote_solve_timings_ : nullptr;
  }
  return stats;
}

void Stack::ReportModes(double t_end_s, std::vector<ModeInterval>* timeline,
                        std::vector<TransitionRecord>* transitions) const {
  if (!remote_modes_) {   // the cycle runs here, or the process has not changed the fork's record
    machine_->Report(t_end_s, timeline, transitions);
    return;
  }
  // ModeMachine::Report's closing of the open records, on the controller process's copy.
  const ControllerModesMessage& o = *remote_modes_;
  timeline->assign(o.timeline.begin(),
                   o.timeline.begin() + std::min(o.timeline_size, ControllerModesMessage::kCapacity));
  if (!timeline->empty() && std::isnan(timeline->back().t_exit_s)) timeline->back().t_exit_s = t_end_s;
  transitions->assign(o.transitions.begin(),
                      o.transitions.begin() + std::min(o.transitions_size, ControllerModesMessage::kCapacity));
  for (TransitionRecord& r : *transitions) {
    if (!std::isnan(r.t_end_s)) continue;
    r.t_end_s = t_end_s;
    r.ok = false;
    r.reason = "not completed by the end of the run";
  }
}

MachineState Stack::machine_state() const { return remote_cycle_ ? remote_cycle_->machine_state : machine_->state(); }

const TransitionRecord* Stack::open_transition() const {
  const bool open = remote_cycle_ ? remote_cycle_->in_transition : machine_->in_transition();
  if (remote_modes_) {
    const int n = std::min(remote_modes_->transitions_size, ControllerModesMessage::kCapacity);
    return open && n > 0 ? &remote_modes_->transitions[n - 1] : nullptr;
  }
  const int n = machine_->transitions_size();
  return open && n > 0 ? &machine_->transitions()[n - 1] : nullptr;
}

int Stack::mode_records_dropped() const {
  return remote_modes_ ? remote_modes_->dropped_records : machine_->dropped_records();
}

void Stack::StepHalWrite() {
  if (joint_command_.sequence() == written_command_) return;
  const double t_hal = robot_.sensors().t_s;
  written_command_ = joint_command_.sequence();
  if (faults_.Dropped(FaultStream::kCommand, t_hal)) return;   // lost on the way: the HAL keeps the last one
  if (faults_.NanCommand(t_hal)) {
    faulty_command_ = joint_command_.Latest();
    faulty_command_.tau_ff_nm.setConstant(std::numeric_limits<double>::quiet_NaN());
    robot_.Write(faulty_command_);
    return;
  }
  robot_.Write(joint_command_.Latest());
}

void Stack::StepHal() {
  robot_.Step();
  PublishSensors();
}

void Stack::PublishSensors() {
  const hal::SensorFrame& now = robot_.sensors();
  sensors_.Write(now, now.t_s);
  if (!routed_) return;
  if (delay_line_.empty()) {   // drops only: the frame as measured, or none
    if (!faults_.Dropped(FaultStream::kSensors, now.t_s)) est_sensors_.Write(now, now.t_s);
    return;
  }
  delay_line_[delay_next_] = now;
  delay_next_ = (delay_next_ + 1) % delay_line_.size();
  delay_count_ = std::min(delay_count_ + 1, delay_line_.size());
  if (faults_.Dropped(FaultStream::kSensors, now.t_s)) return;
  // The newest frame measured at least `delay` ago, if newer than what the stack has.
  const double due_s = now.t_s - faults_.SensorDelayS(now.t_s) + 1e-9;
  for (std::size_t k = 1; k <= delay_count_; ++k) {
    const hal::SensorFrame& f = delay_line_[(delay_next_ + delay_line_.size() - k) % delay_line_.size()];
    if (f.t_s > due_s) continue;
    if (f.t_s > est_sensors_.Latest().t_s) est_sensors_.Write(f, f.t_s);
    return;
  }
}

void Stack::BeatMpc(std::uint64_t asked, std::uint64_t answered, std::uint64_t solutions, double t_hal_s) {
  beats_.mpc_solutions = solutions;
  // The HAL's time each request was first seen posted. The MPC is late by the age of its oldest
  // unanswered request (answered + 1): in lockstep the first cycle that saw it, as before; a
  // free-running MPC one request behind (its solution lands after the next post) is not late.
  const std::uint64_t first_new = std::max(mpc_seen_asked_ + 1, asked >= kMpcPosts ? asked - kMpcPosts + 1 : 1);
  for (std::uint64_t s = first_new; s <= asked; ++s) mpc_posted_s_[s % kMpcPosts] = t_hal_s;
  mpc_seen_asked_ = std::max(mpc_seen_asked_, asked);
  if (asked == 0 || answered >= asked) beats_.mpc_waiting_since_s = -1.0;
  else if (asked - answered <= kMpcPosts) beats_.mpc_waiting_since_s = mpc_posted_s_[(answered + 1) % kMpcPosts];
  else if (beats_.mpc_waiting_since_s < 0.0) beats_.mpc_waiting_since_s = t_hal_s;   // older than the ring: kept
}

// In the control cycle: the HAL's time of that cycle (the controller's process has no HAL).
void Stack::MpcGate::RequestPosted() {
  if (stack_.faults_.Stopped(FaultProcess::kMpc, stack_.cycle_t_hal_s_)) return;
  stack_.mpc_->RequestPosted();
}

}  // namespace alphred

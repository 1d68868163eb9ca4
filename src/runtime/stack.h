// Stack: the robot-agnostic control stack of one scenario wired over hal::RobotInterface and
// a CommandSource: state estimator, contact stage, behaviour layer (contact schedule, plan),
// controller, MPC unit, trajectory planner. It knows no simulator: a fake HAL drives it as
// well as MuJoCo does (tests/runtime/stack_fake_hal_test.cc).
//
// Each loop is a unit with its own Step, exchanging fixed-size messages through mailboxes
// (core/mailbox.h: one writer, latest value):
//   HAL        writes the latest joint command, steps; publishes the sensor frame.
//   commands   the command in force                               -> command
//   estimator  sensors, contact report + support                  -> estimate
//   planner    estimate, sensors, depth image, command            -> plan (behaviour's inbox)
//   controller behaviour (schedule, plan) -> contact stage -> controller -> joint command;
//              the controller's support report -> support
//   MPC        request -> solution (control/mpc_unit.h), posted by the controller at the
//              MPC rate; in lockstep solved as it is posted (MpcTrigger).
// The order and the rates are the driver's (runtime/lockstep_driver.h). Construction
// allocates everything; the units allocate nothing, except the planner when it makes a plan.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "behavior/behavior.h"
#include "behavior/manip_carry.h"
#include "behavior/mode_machine.h"
#include "control/controller.h"
#include "control/mpc_messages.h"
#include "control/mpc_unit.h"
#include "core/mailbox.h"
#include "core/timing_buffer.h"
#include "estimate/contact_stage.h"
#include "estimate/state_estimator.h"
#include "hal/robot_interface.h"
#include "model/robot_model.h"
#include "runtime/command_source.h"
#include "runtime/control_cycle.h"
#include "runtime/faults.h"
#include "runtime/heartbeat.h"
#include "planner/planning_loop.h"
#include "runtime/scenario.h"

namespace alphred {

// A control cycle run in another process (runtime/process_controller.h): the stack fills
// input(), Run() sends it and returns the cycle's output; beats() is that process's own
// controller heartbeat, from shared memory. No allocation, no blocking but the lockstep wait.
class CasterMode;   // behavior/caster_mode.h

class RemoteControlCycle : public HeartbeatSource {
 public:
  virtual ControlCycleInput& input() = 0;
  virtual const ControlCycleOutput& Run() = 0;
  // A new plan for the process's behaviour layer, before the input that counts it.
  virtual void SendPlan(const WorldPlan& plan, std::uint64_t sequence, double stamp_s) = 0;
  // The modes' task records the process sent with `sequence` (ControlCycleOutput::
  // tasks_sequence; written before the output that counts it).
  virtual const ControllerTasksMessage& tasks(std::uint64_t sequence) = 0;
  // The mode machine's record the process sent with `sequence` (ControlCycleOutput::
  // modes_sequence; written before the output that counts it).
  virtual const ControllerModesMessage& modes(std::uint64_t sequence) = 0;
};

// The planning cycle run in another process (runtime/process_planner.h): Run() sends the
// planner's inputs, waits for its answer, publishes a plan it made to `inbox` (with the
// stamp it had there) and gives its records and stats to the HAL process's `planning` (for
// plans/ and summary.json); beats() is that process's planner heartbeat, from shared memory.
class RemotePlanner : public HeartbeatSource {
 public:
  virtual void Run(double t_s, const BodyState& x, const hal::SensorFrame& sensors, const hal::DepthImage* image,
                   const VelocityCommand& command_B, Mailbox<WorldPlan>& inbox, PlanningLoop& planning) = 0;
};

class Stack {
  // The MPC's trigger as the controller sees it: passes each request on to the unit, unless
  // the MPC is killed or stalled (faults:), when the request is left unanswered.
  class MpcGate final : public MpcTrigger {
   public:
    explicit MpcGate(const Stack& stack) : stack_(stack) {}
    void RequestPosted() override;
   private:
    const Stack& stack_;
  };

 public:
  // Builds every unit from the scenario (ConfigError on what cannot run) and runs the
  // estimator once on the first readings, so that the stack starts from a consistent state.
  // start_ground_z_m: the height of the surface the robot starts on (the estimator's z origin).
  Stack(const Scenario& scenario, const RobotModel& params, hal::RobotInterface& robot, CommandSource& commands,
        double start_ground_z_m = 0.0);
  ~Stack();
  Stack(const Stack&) = delete;
  Stack& operator=(const Stack&) = delete;

  // The units. t_s: the latest sensor frame's time.
  void StepCommands(double t_s);
  void StepEstimator();
  void StepPlanner(double t_s);      // no-op without a trajectory planner
  void StepController(double t_s);
  void StepHalWrite();               // the latest joint command to the HAL, if new
  void StepHal();                    // one HAL tick; publishes the new sensor frame

  bool has_planner() const { return planning_ != nullptr; }
  double controller_rate_hz() const { return controller_rate_hz_; }
  double time_s() const { return sensors_.Latest().t_s; }

  const hal::RobotInterface& robot() const { return robot_; }
  const hal::SensorFrame& sensors() const { return sensors_.Latest(); }
  const ControlCommand& command() const { return command_.Latest(); }
  // The estimator the stack runs: its own, or the proxy of the estimator's process.
  const StateEstimator& estimator() const { return remote_estimator_ ? *remote_estimator_ : *estimator_; }
  // The stack's own estimator (what the estimator's process is forked from).
  StateEstimator& local_estimator() { return *estimator_; }
  // The estimator in its own process (runtime/process_estimator.h): the stack updates `proxy`
  // instead of its own and takes the estimator's heartbeat from `beats` (shared memory).
  // nullptr, nullptr: back to its own.
  void UseRemoteEstimator(StateEstimator* proxy, const HeartbeatSource* beats) {
    remote_estimator_ = proxy;
    remote_beats_ = beats;
  }
  const BodyState& estimate() const { return estimate_.Latest(); }
  // The controller commanding the robot now (ModeMachine::commanding()). With the controller
  // in its own process this is the HAL process's copy, for its name and kind only: read the
  // cycle's outputs through reference() and controller_stats().
  const Controller& controller() const { return machine_->commanding(); }
  // The commanding controller's name after the latest control cycle, wherever it ran.
  const char* controller_name() const { return remote_cycle_ ? remote_cycle_->controller_name : controller().name(); }
  // The commanding controller's reference and stats after the latest control cycle, wherever
  // the cycle ran (this process, or the controller's: UseRemoteController).
  const BodyReference& reference() const;
  ControllerStats controller_stats() const;
  // The mode machine's record closed at t_end_s (ModeMachine::Report; outside the cycle: allocates),
  // and the records it dropped, wherever the cycle ran.
  void ReportModes(double t_end_s, std::vector<ModeInterval>* timeline, std::vector<TransitionRecord>* transitions) const;
  int mode_records_dropped() const;
  // The mode machine's state after the latest control cycle, and its open transition's record
  // (nullptr: none open), wherever the cycle ran.
  MachineState machine_state() const;
  const TransitionRecord* open_transition() const;
  // The control cycle in its own process: StepController sends its inputs to `remote` and
  // publishes the answer in this stack's mailboxes; the controller heartbeat is `remote`'s.
  // nullptr: back to this process. The process runs RunControlCycle on its copy of the stack.
  void UseRemoteController(RemoteControlCycle* remote) {
    remote_controller_ = remote;
    remote_cycle_ = nullptr;
    remote_tasks_seen_ = 0;
    remote_modes_seen_ = 0;
    remote_modes_ = nullptr;
    remote_support_seen_ = support_.sequence();
    remote_plan_sent_ = behavior_.plan_inbox() ? behavior_.plan_inbox()->sequence() : 0;
    if (const TimingBuffer* t = machine_->commanding().stats().solve_timings) remote_solve_timings_ = *t;
  }
  // The controller's process side: one cycle on `in` (the HAL process's mailboxes' values),
  // its outputs into `out`. Allocates nothing.
  void RunControlCycle(const ControlCycleInput& in, ControlCycleOutput* out);
  // The controller's process side: a plan the HAL's process's planner published at stamp_s,
  // into this stack's plan inbox (taken over by the next cycle, as in one process). First the
  // tracker advances to stamp_s, as StepPlanner's AdvancePlan did there before the planner
  // ran: a plan due then starts before the new one could replace it as the pending one.
  // Allocates nothing.
  void ReceivePlan(const WorldPlan& plan, double stamp_s) {
    Mailbox<WorldPlan>* inbox = behavior_.plan_inbox();
    if (!inbox) return;
    behavior_.AdvancePlan(stamp_s);
    inbox->Write(plan, stamp_s);
  }
  std::uint64_t plan_inbox_sequence() {   // 0 without a trajectory planner
    const Mailbox<WorldPlan>* inbox = behavior_.plan_inbox();
    return inbox ? inbox->sequence() : 0;
  }
  // The planning cycle in its own process: StepPlanner advances this stack's plan and hands
  // the planner's inputs to `remote`, which publishes its plans in this stack's inbox; the
  // planner heartbeat is `remote`'s. nullptr: back to this process.
  void UseRemotePlanner(RemotePlanner* remote) { remote_planner_ = remote; }
  // The planner's process side: one planning cycle on the HAL process's values (as
  // StepPlanner runs it in one process); its plans go to this stack's plan inbox.
  void RunPlannerCycle(double t_s, const BodyState& x, const hal::SensorFrame& sensors, const hal::DepthImage* image,
                       const VelocityCommand& command_B) {
    behavior_.AdvancePlan(t_s);
    planning_->Step(t_s, x, sensors, image, command_B);
  }
  const Mailbox<WorldPlan>* plan_inbox() { return behavior_.plan_inbox(); }
  const ModeMachine& machine() const { return *machine_; }
  // The carry after a pick (behavior/manip_carry.h); nullptr without tasks.
  const ManipCarry* carry() const { return carry_.get(); }
  ModeMachine& machine() { return *machine_; }
  // Whether the scenario requests any mode (commands[].mode).
  bool mode_requests() const { return mode_requests_; }
  // Whether the scenario has tasks (`tasks:`): then the controller's process sends the modes'
  // task records back after each cycle that changed them (SaveTasks there, LoadTasks here).
  bool tasks() const { return tasks_; }
  // The task the running mode performs after the latest control cycle (the first mode with
  // one; none: task -1), wherever the cycle ran.
  TaskActivity task_activity() const;
  void SaveTasks(ControllerTasksMessage* out) const;   // every mode's task records
  // The mode machine's record (sizes, entries up to ControllerModesMessage::kCapacity, the
  // dropped count), for the HAL's process; no allocation.
  void SaveModes(ControllerModesMessage* out) const;
  void LoadTasks(const ControllerTasksMessage& in);    // into this stack's copy of the modes
  ControlStatus controller_status() const { return status_; }
  const Behavior& behavior() const { return behavior_; }
  const PlanningLoop* planning() const { return planning_.get(); }
  PlanningLoop* planning() { return planning_.get(); }
  const MpcUnit* mpc() const { return mpc_.get(); }
  MpcUnit* mpc() { return mpc_.get(); }   // the runtime moves it to its own process (runtime/process_mpc.h)
  const ContactReport& contacts() const { return contacts_.Latest(); }
  // What went to the HAL last.
  const hal::JointCommand& joint_command() const { return joint_command_.Latest(); }
  // The contact probabilities the estimator anchors feet with now (switches before any report).
  std::array<double, kNumLimbs> AnchorProbabilities() const;

  // The scenario's faults (`faults:`, `sensors.latency_s`; runtime/faults.h) and every loop's
  // heartbeat (runtime/heartbeat.h). The streams' faults act here: sensor frames delayed or
  // dropped on their way to the state estimator (StepHal), joint commands dropped or made NaN on their
  // way to the HAL (StepHalWrite), MPC requests unanswered while the MPC is killed or stalled.
  // Fault times are the HAL's (robot().sensors().t_s), the stack's own lags it by the delay.
  const FaultSchedule& faults() const { return faults_; }
  const LoopHeartbeats& heartbeats() const { return beats_; }
  // The frame the state estimator sees: the HAL's newest, or with a sensor delay or drop the
  // one the faults let through. The controller's joint feedback is the HAL's own (sensors()):
  // the motor loop and the leg control beside it stay local, as in D 2.3's motor process.
  const hal::SensorFrame& estimator_sensors() const { return routed_ ? est_sensors_.Latest() : sensors(); }

  // Wall-clock time of each controller cycle (contact stage, controller, MPC when it solves)
  // with its simulated time, and of each estimator update.
  const TimingBuffer& controller_timings() const { return ctrl_timing_; }
  const std::vector<float>& controller_timing_t() const { return ctrl_timing_t_; }
  const TimingBuffer& estimator_timings() const { return est_timing_; }

 private:
  void UpdateEstimator();
  bool EstimatorSettled(double t_s) const;
  void PublishSensors();   // the HAL's newest frame to the stack, through the sensor faults
  // The control cycle proper (behaviour, contact stage, mode machine, heartbeat); t_hal_s: the
  // HAL's time, for the MPC's fault gate.
  void ControlCycle(double t_s, double t_hal_s, bool estimator_settled);
  void StepRemoteController(double t_s);
  void BeatMpc(std::uint64_t asked, std::uint64_t answered, std::uint64_t solutions, double t_hal_s);

  FaultSchedule faults_;
  LoopHeartbeats beats_;
  MpcGate mpc_gate_{*this};
  bool routed_ = false;                        // a sensor delay or drop is scheduled
  Mailbox<hal::SensorFrame> est_sensors_;      // the estimator's frame when routed_
  std::vector<hal::SensorFrame> delay_line_;   // a ring of the HAL's frames, when any delay is scheduled
  std::size_t delay_next_ = 0, delay_count_ = 0;
  hal::JointCommand faulty_command_;           // a NaN command's storage

  hal::RobotInterface& robot_;
  CommandSource& commands_;
  const double controller_rate_hz_;   // ControllerRateHz(scenario), fixed at construction
  Behavior behavior_;
  std::unique_ptr<StateEstimator> estimator_;
  StateEstimator* remote_estimator_ = nullptr;      // UseRemoteEstimator
  const HeartbeatSource* remote_beats_ = nullptr;
  RemoteControlCycle* remote_controller_ = nullptr;   // UseRemoteController
  RemotePlanner* remote_planner_ = nullptr;           // UseRemotePlanner
  const ControlCycleOutput* remote_cycle_ = nullptr;  // its latest answer
  double remote_anchor_z_W_m_ = 0.0;                  // the height anchor it asked for
  std::uint64_t remote_support_seen_ = 0;             // its support report's sequence, as last copied
  std::uint64_t remote_plan_sent_ = 0;                // the plan inbox's count as last sent to it
  std::uint64_t remote_tasks_seen_ = 0;               // its task records' count, as last loaded
  std::uint64_t remote_modes_seen_ = 0;               // its mode record's count, as last read
  // The HAL's time each of the last kMpcPosts MPC requests was first seen posted (BeatMpc).
  static constexpr std::uint64_t kMpcPosts = 64;
  std::array<double, kMpcPosts> mpc_posted_s_{};
  std::uint64_t mpc_seen_asked_ = 0;
  ModeRequest remote_mode_sent_;                      // the requests sent until it takes them
  GaitRequest remote_gait_sent_;
  std::uint64_t requests_taken_ = 0;                  // in the controller's process: RunControlCycle's
  // Its mode machine's record as last sent (nullptr: none sent yet, so still the fork's, which
  // this stack's own machine holds: it runs no cycle while the process does).
  const ControllerModesMessage* remote_modes_ = nullptr;
  TimingBuffer remote_solve_timings_;                 // its optimizer's solve times, as reported
  double cycle_t_hal_s_ = 0.0;                        // the HAL's time of the control cycle running
  ContactStage contact_stage_;
  // MPC link (controller: mpc), before the controller that posts to it.
  Mailbox<MpcRequest> mpc_request_;
  Mailbox<MpcSolution> mpc_solution_;
  std::unique_ptr<MpcUnit> mpc_;
  std::unique_ptr<ModeMachine> machine_;   // the hub, the modes and their controllers
  std::unique_ptr<ManipCarry> carry_;      // with tasks: the payload after a pick, carry_to
  const CasterMode* caster_ = nullptr;     // machine_'s caster mode, if built (its desk holds the package)
  std::unique_ptr<PlanningLoop> planning_;

  Mailbox<hal::SensorFrame> sensors_;
  Mailbox<ControlCommand> command_;
  Mailbox<BodyState> estimate_;
  Mailbox<ContactReport> contacts_;
  Mailbox<SupportState> support_;
  Mailbox<hal::JointCommand> joint_command_;
  std::uint64_t written_command_ = 0;
  ContactExpectation expectation_;
  ControlStatus status_ = ControlStatus::kInactive;
  ModeRequest pending_mode_;   // requests waiting for the next control cycle
  GaitRequest pending_gait_;
  bool mode_requests_ = false;
  bool tasks_ = false;
  double t_start_s_ = 0.0;
  int height_anchors_seen_ = 0;   // ModeMachine::height_anchor_requests() acted on
  bool reanchor_height_ = false;  // StateEstimator::ReanchorHeight at the next estimator tick

  TimingBuffer ctrl_timing_, est_timing_;
  std::vector<float> ctrl_timing_t_;
};

}  // namespace alphred

// One control cycle's messages (Stack::StepController): what the cycle reads from the other
// loops (ControlCycleInput) and what it publishes to them (ControlCycleOutput). In one
// process the stack's mailboxes carry them; with the controller in its own process
// (runtime/process_controller.h) they cross shared memory, so these are fixed-size structs of
// numbers, bools, enums and Eigen fixed-size matrices (plain arrays of doubles).
#pragma once

#include <array>
#include <cstdint>

#include "control/control_command.h"
#include "behavior/manip_carry.h"
#include "behavior/mode_machine.h"
#include "behavior/mode_task_state.h"
#include "behavior/task_activity.h"
#include "control/controller.h"
#include "control/plan_tracker.h"
#include "estimate/body_state.h"
#include "estimate/contact_stage.h"
#include "hal/robot_io.h"
#include "ipc/shm_topic.h"

namespace alphred {

// The most mode requests (`commands:` entries with `mode:`) a scenario may hold, checked at
// load (runtime/scenario_loader.cc): the mode machine keeps 2 records per request + 4
// (Stack), and with the controller in its own process the whole record crosses back in
// ControllerModesMessage (below), 256 of each kind.
inline constexpr int kMaxModeRequests = 126;

struct ControlCycleInput {
  std::uint64_t sequence = 0;   // UINT64_MAX: stop (the parent is done)
  double t_s = 0.0;             // the stack's time (the latest sensor frame's)
  double t_hal_s = 0.0;         // the HAL's time (fault times: runtime/faults.h)
  hal::SensorFrame sensors;     // the controller's joint feedback: the HAL's own frame
  BodyState estimate;
  double estimate_stamp_s = 0.0;
  ControlCommand command;       // the command in force, with the requests waiting for this cycle
  double command_stamp_s = 0.0;
  bool estimator_settled = false;
  // The behaviour layer's plan inbox's count in the HAL's process (planner: zmp_qp | nlp): a
  // change means a new plan, sent before this input on the topic "controller_plan".
  std::uint64_t plan_sequence = 0;
  // The mode and gait requests sent so far: command.mode / command.gait are new requests when
  // this count is not the one the child took last (ControlCycleOutput::requests_taken). They
  // stay in every input until an output says they were taken, so a free-running child
  // (process_link::FreeRunning) that never saw an input still takes them once.
  std::uint64_t requests = 0;
};

// A plan the planner published in the HAL's process, for the controller's process's behaviour
// layer (its plan inbox: Behavior::plan_inbox). WorldPlan is fixed size.
struct ControllerPlanMessage {
  std::uint64_t sequence = 0;   // the HAL-side inbox's count with this plan
  double stamp_s = 0.0;         // the inbox's stamp
  WorldPlan plan;
};

struct ControlCycleOutput {
  std::uint64_t input_sequence = 0;
  hal::JointCommand joint_command;
  ControlStatus status = ControlStatus::kInactive;
  BodyReference reference;      // the commanding controller's, for the log and the score
  int solver_failures = 0;
  bool safe_stand = false;
  ContactReport contacts;       // this cycle's contact stage (the estimator's anchors)
  std::uint64_t support_sequence = 0;   // the controller's support report (0: none yet)
  SupportState support;
  double support_stamp_s = 0.0;
  int height_anchor_requests = 0;       // ModeMachine::height_anchor_requests()
  double height_anchor_feet_z_W_m = 0.0;
  // The MPC link's state after the cycle (Stack's MPC heartbeat): requests posted, the
  // request the latest solution answers, solutions delivered.
  std::uint64_t mpc_requests = 0;
  std::uint64_t mpc_answered = 0;
  std::uint64_t mpc_solutions = 0;
  // The optimizer's solves so far and the wall time of the latest (ControllerStats::solve_timings;
  // has_solve_timings false: the commanding controller has none, as the caster).
  bool has_solve_timings = false;
  std::size_t solves = 0;
  float last_solve_us = 0.0f;
  // The mode machine after the cycle: its state and whether a transition is open (the fall
  // test's nominal height, Simulation::NominalHeightNow).
  MachineState machine_state = MachineState::kOmni;
  bool in_transition = false;
  // The count of the mode machine's records sent on the topic "controller_modes"
  // (ControllerModesMessage: a change means a new record, written before this output).
  std::uint64_t modes_sequence = 0;
  std::uint64_t requests_taken = 0;   // ControlCycleInput::requests as this cycle took it
  // The scenario's tasks (`tasks:`): the running mode's task after the cycle (the task
  // scorer's, Stack::task_activity), and the count of the modes' task records sent on the
  // topic "controller_tasks" (ControllerTasksMessage: a change means new records, written
  // before this output).
  TaskActivity task_activity;
  std::uint64_t tasks_sequence = 0;
  // The commanding controller's name after the cycle (Controller::name: a string literal of
  // the same binary image, valid across the fork): summary.json's, whichever mode commands.
  const char* controller_name = "";
};

// The mode machine's record (ModeMachine::timeline / transitions / dropped_records) after a
// control cycle that changed it, for the HAL process's summary.json `modes` / `transitions`
// and the fall test's open transition (Stack::ReportModes, open_transition). The machine
// keeps 2 records per mode request + 4 (Stack) and a scenario holds at most
// kMaxModeRequests (checked at load): all of it fits. `reason` points at a string literal of
// the same binary image: valid across the fork. ~18 kB: sent only when it changes.
struct ControllerModesMessage {
  static constexpr int kCapacity = 2 * kMaxModeRequests + 4;
  std::uint64_t sequence = 0;
  int timeline_size = 0;
  int transitions_size = 0;
  int dropped_records = 0;
  std::array<ModeInterval, kCapacity> timeline{};
  std::array<TransitionRecord, kCapacity> transitions{};
};

// Every mode's task records (ModeBehavior::SaveTasks, by LocomotionMode) after a control cycle
// that changed them, for the HAL process's copy of the modes (Stack::LoadTasks). ~30 kB:
// sent only when they change.
struct ControllerTasksMessage {
  std::uint64_t sequence = 0;
  std::array<ModeTaskState, kNumLocomotionModes> modes{};
  ManipCarryResults carry{};   // the stack's carry_to records (behavior/manip_carry.h)
};

inline constexpr std::uint32_t kControlCycleInputLayout = 4;    // bump with SensorFrame / BodyState / ControlCommand / this
inline constexpr std::uint32_t kControllerPlanLayout = 1;       // bump with WorldPlan / ComPlan / this
inline constexpr std::uint32_t kControlCycleOutputLayout = 5;   // bump with JointCommand / BodyReference / ContactReport / this
inline constexpr std::uint32_t kControllerModesLayout = 1;      // bump with ModeInterval / TransitionRecord / this
inline constexpr std::uint32_t kControllerTasksLayout = 8;      // bump with ModeTaskState / TaskRecord / the desk's results / the carry's / this

}  // namespace alphred

template <>
struct alphred::ipc::ShmCopyable<alphred::ControlCycleInput> : std::true_type {};
template <>
struct alphred::ipc::ShmCopyable<alphred::ControlCycleOutput> : std::true_type {};
template <>
struct alphred::ipc::ShmCopyable<alphred::ControllerPlanMessage> : std::true_type {};
template <>
struct alphred::ipc::ShmCopyable<alphred::ControllerTasksMessage> : std::true_type {};
template <>
struct alphred::ipc::ShmCopyable<alphred::ControllerModesMessage> : std::true_type {};

// ProcessController: the control cycle (behaviour layer's schedule, contact stage, mode
// machine and its controllers: Stack::StepController) in its own process, over shared memory
// (ipc/shm_topic.h), in lockstep with the HAL loop (`runtime: {processes: true}`,
// docs/runtime.md), as D 2.3 runs its motion controller. A fork of the built stack, so the
// child's controllers start in exactly the parent's state; from then on:
//   parent  Stack::StepController fills the cycle's input (runtime/control_cycle.h: the
//           sensor frame, estimate, command and requests, the HAL's time) and Run() writes it
//           to the topic "controller_input" with a sequence number, waits for
//           "controller_output" with that number, and the stack publishes the joint command,
//           reference, contacts, support and the mode machine's state and record from it in
//           its own mailboxes. A plan its planner published (planner: zmp_qp | nlp) goes
//           first, to the topic "controller_plan" (SendPlan), and the input counts it.
//   child   waits for a new input, takes a new plan over (Stack::ReceivePlan), runs
//           Stack::RunControlCycle on its copy of the stack,
//           publishes the mode machine's record to "controller_modes" after a cycle that
//           changed it (and the modes' task records to "controller_tasks", a scenario with
//           tasks), its heartbeat (topic "controller_heartbeat": one beat per control
//           cycle) and then the output. The MPC process (runtime/process_mpc.h), forked
//           before this one, answers this child's requests: the child inherits its topics.
// The HAL-side safety layer reads the heartbeat from shared memory: a real SIGKILL (`kill`
// fault) or SIGSTOP (`stall`) of this process stops it; 20 ms later the motors damp.
// The same inputs reach the same controllers in the same order: the run is the
// single-process run byte for byte. A child that died or did not answer within
// answer_timeout_s ends the run with an error (std::runtime_error), never a hang.
#pragma once

#include <sys/types.h>

#include <memory>
#include <string>

#include "ipc/shm_topic.h"
#include "runtime/control_cycle.h"
#include "runtime/heartbeat.h"
#include "runtime/process_link.h"
#include "runtime/process_proxy.h"
#include "runtime/stack.h"

namespace alphred {

class ProcessController final : public RemoteControlCycle {
 public:
  // Forks the controller process from `stack` (fully built, its MPC already in its own process
  // if it is to be; call before any thread starts). The caller then routes the stack's cycle
  // here (Stack::UseRemoteController).
  explicit ProcessController(Stack& stack, double answer_timeout_s = 10.0);
  ~ProcessController() override;   // stops and reaps the process
  ProcessController(const ProcessController&) = delete;
  ProcessController& operator=(const ProcessController&) = delete;

  // RemoteControlCycle. Run() is only called while the process runs (the stack's driver skips
  // the controller while a fault kills or stalls it).
  ControlCycleInput& input() override { return proxy_.out(); }
  const ControlCycleOutput& Run() override;
  void SendPlan(const WorldPlan& plan, std::uint64_t sequence, double stamp_s) override;
  // The task records the child sent with `sequence` (topic "controller_tasks", a scenario with
  // tasks); std::runtime_error when they are not there.
  const ControllerTasksMessage& tasks(std::uint64_t sequence) override;
  // The mode machine's record the child sent with `sequence` (topic "controller_modes");
  // std::runtime_error when it is not there.
  const ControllerModesMessage& modes(std::uint64_t sequence) override;
  std::uint64_t beats() const override { return proxy_.beats(); }   // the child's counter, as last published
  // The child's loop's allocations after its start-up, with its last beat (-1: not counted;
  // process_link::SetChildAllocationProbe).
  std::int64_t loop_allocations() const { return proxy_.loop_allocations(); }
  // Free-running: the child's own loop timing (topic "controller_loop"); false otherwise.
  bool loop_stats(LoopTimingStats* s) const { return proxy_.loop_stats(s); }

  // Its process, for the faults (process_link::Child: Kill = SIGKILL and reap, `kill`;
  // Pause = SIGSTOP / SIGCONT, `stall`) and what summary.json reports of them (pid,
  // killed_pid, killed_s). The stack's driver sends nothing while it is killed or stalled.
  process_link::Child& process() { return proxy_.child(); }
  const process_link::Child& process() const { return proxy_.child(); }

 private:
  [[noreturn]] static void ChildMain(Stack& stack, const std::string& session, std::uint64_t beats);

  process_link::ChildProxy<ControlCycleInput, ControlCycleOutput> proxy_;
  std::unique_ptr<ipc::ShmWriter<ControllerPlanMessage>> plans_;   // before the fork: the child attaches
  std::unique_ptr<ControllerPlanMessage> plan_out_;                // heap: a WorldPlan is large
  std::unique_ptr<ipc::ShmReader<ControllerTasksMessage>> tasks_;   // a scenario with tasks only
  std::unique_ptr<ControllerTasksMessage> tasks_in_;                // heap: ~30 kB
  std::unique_ptr<ControllerTasksMessage> tasks_scratch_;           // the next read, swapped in when whole
  std::unique_ptr<ipc::ShmReader<ControllerModesMessage>> modes_;
  std::unique_ptr<ControllerModesMessage> modes_in_;                // heap: ~18 kB
  std::unique_ptr<ControllerModesMessage> modes_scratch_;
};

}  // namespace alphred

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
//           publishes its heartbeat (topic "controller_heartbeat": one beat per control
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
  std::uint64_t beats() const override { return proxy_.beats(); }   // the child's counter, as last published
  // The child's loop's allocations after its start-up, with its last beat (-1: not counted;
  // process_link::SetChildAllocationProbe).
  std::int64_t loop_allocations() const { return proxy_.loop_allocations(); }

  // Faults: SIGKILL and reap (`kill`); SIGSTOP / SIGCONT (`stall`).
  void Kill(double t_s) { proxy_.child().Kill(t_s); }
  void Pause(bool paused) { proxy_.child().Pause(paused); }
  bool alive() const { return proxy_.child().alive(); }
  bool paused() const { return proxy_.child().paused(); }
  pid_t child() const { return proxy_.child().pid(); }
  pid_t killed_pid() const { return proxy_.child().killed_pid(); }   // -1: none
  double killed_s() const { return proxy_.child().killed_s(); }

 private:
  [[noreturn]] static void ChildMain(Stack& stack, const std::string& session, std::uint64_t beats);

  process_link::ChildProxy<ControlCycleInput, ControlCycleOutput> proxy_;
  std::unique_ptr<ipc::ShmWriter<ControllerPlanMessage>> plans_;   // before the fork: the child attaches
  std::unique_ptr<ControllerPlanMessage> plan_out_;                // heap: a WorldPlan is large
};

}  // namespace alphred

#include "runtime/process_controller.h"

#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

namespace alphred {
namespace {

constexpr const char* kWhat = "controller";
constexpr std::uint64_t kStop = std::numeric_limits<std::uint64_t>::max();

const process_link::ProxySpec<ControlCycleInput, ControlCycleOutput> kSpec{
    kWhat, "ctl", "controller_input", kControlCycleInputLayout, "ControlCycleInput", "controller_output",
    kControlCycleOutputLayout, "ControlCycleOutput", "controller_heartbeat",
    [](ControlCycleInput* m) { m->sequence = kStop; }, [](const ControlCycleInput& m) { return m.sequence == kStop; },
    [](const ControlCycleOutput& m) { return m.input_sequence; }};

}  // namespace

ProcessController::ProcessController(Stack& stack, double answer_timeout_s)
    : proxy_(kSpec, answer_timeout_s, stack.heartbeats().controller, {"controller_tasks", nullptr}) {
  const std::uint64_t beats_so_far = stack.heartbeats().controller;
  plans_ = std::make_unique<ipc::ShmWriter<ControllerPlanMessage>>(
      ipc::TopicName(proxy_.child().session(), "controller_plan"), kControllerPlanLayout, "ControllerPlanMessage");
  plan_out_ = std::make_unique<ControllerPlanMessage>();
  proxy_.Start([&](const std::string& session) { ChildMain(stack, session, beats_so_far); });
  if (!stack.tasks()) return;
  tasks_in_ = std::make_unique<ControllerTasksMessage>();
  try {
    tasks_ = process_link::AttachToChild<ControllerTasksMessage>(proxy_.child(), "controller_tasks", kControllerTasksLayout,
                                                                 10.0, "ControllerTasksMessage", kWhat);
  } catch (...) {
    proxy_.child().Stop(0.0);
    throw;
  }
}

ProcessController::~ProcessController() = default;   // the proxy sends the stop and reaps

const ControlCycleOutput& ProcessController::Run() {
  // not asked by the stack (its fault gate); the last answer
  if (!proxy_.child().alive() || proxy_.child().paused()) return proxy_.answer();
  ControlCycleInput& out = proxy_.out();
  ++out.sequence;
  return proxy_.Ask(out.sequence, out.t_s);
}

void ProcessController::SendPlan(const WorldPlan& plan, std::uint64_t sequence, double stamp_s) {
  plan_out_->sequence = sequence;
  plan_out_->stamp_s = stamp_s;
  plan_out_->plan = plan;
  plans_->Write(*plan_out_, stamp_s);   // before the input that counts it: the child reads it first
}

const ControllerTasksMessage& ProcessController::tasks(std::uint64_t sequence) {
  // Written before the output that counts it; the child waits for the next input, so no later
  // record has replaced it.
  if (!tasks_ || tasks_->Read(tasks_in_.get()) != ipc::ReadStatus::kOk || tasks_in_->sequence != sequence)
    throw std::runtime_error("runtime: task records " + std::to_string(sequence) + " missing from controller_tasks");
  return *tasks_in_;
}

void ProcessController::ChildMain(Stack& stack, const std::string& session, std::uint64_t beats) {
  int code = 0;
  try {
    ipc::ShmReader<ControlCycleInput> inputs(ipc::TopicName(session, "controller_input"), kControlCycleInputLayout,
                                             10.0, "ControlCycleInput");
    // The count before this child makes its topics: the parent sends its first message only
    // once it has attached to them, so no message can be missed (read after them, the count
    // could already hold the first one, which would never be answered).
    const std::uint64_t seen = inputs.published();
    ipc::ShmWriter<ControlCycleOutput> outputs(ipc::TopicName(session, "controller_output"),
                                               kControlCycleOutputLayout, "ControlCycleOutput");
    ipc::ShmWriter<HeartbeatMessage> heartbeat(ipc::TopicName(session, "controller_heartbeat"), kHeartbeatLayout,
                                               "HeartbeatMessage");
    ipc::ShmReader<ControllerPlanMessage> plans(ipc::TopicName(session, "controller_plan"), kControllerPlanLayout,
                                                10.0, "ControllerPlanMessage");
    HeartbeatMessage beat{beats};
    heartbeat.Write(beat, stack.time_s());
    auto plan = std::make_unique<ControllerPlanMessage>();
    std::uint64_t plan_seen = stack.plan_inbox_sequence();   // what the fork already had
    auto msg = std::make_unique<ControlCycleInput>();
    auto out = std::make_unique<ControlCycleOutput>();
    // The modes' task records (a scenario with tasks): as the fork had them, then sent anew
    // after each cycle that changed their bytes (byte copies: the same bytes compare equal).
    std::unique_ptr<ipc::ShmWriter<ControllerTasksMessage>> tasks;
    auto tasks_sent = std::make_unique<ControllerTasksMessage>();
    auto tasks_now = std::make_unique<ControllerTasksMessage>();
    if (stack.tasks()) {
      stack.SaveTasks(tasks_sent.get());
      std::memcpy(static_cast<void*>(tasks_now.get()), tasks_sent.get(), sizeof(ControllerTasksMessage));
      tasks = std::make_unique<ipc::ShmWriter<ControllerTasksMessage>>(
          ipc::TopicName(session, "controller_tasks"), kControllerTasksLayout, "ControllerTasksMessage");
    }
    process_link::StartLoopAllocationCount();   // start-up done: the loop allocates nothing
    process_link::ServeInputs(kSpec, inputs, seen, 0, msg.get(), [&](const ControlCycleInput& in) {
      // A new plan: written before this input, so it is there (the parent waits for each
      // answer, so no later plan has replaced it).
      if (in.plan_sequence != plan_seen) {
        plan_seen = in.plan_sequence;
        if (plans.Read(plan.get()) == ipc::ReadStatus::kOk && plan->sequence == plan_seen)
          stack.ReceivePlan(plan->plan, plan->stamp_s);
        else
          throw std::runtime_error("plan " + std::to_string(plan_seen) + " missing from controller_plan");
      }
      stack.RunControlCycle(in, out.get());
      if (tasks) {
        stack.SaveTasks(tasks_now.get());
        if (std::memcmp(&tasks_now->modes, &tasks_sent->modes, sizeof(tasks_now->modes)) != 0 ||
            std::memcmp(&tasks_now->carry, &tasks_sent->carry, sizeof(tasks_now->carry)) != 0) {
          tasks_now->sequence = tasks_sent->sequence + 1;
          std::memcpy(static_cast<void*>(tasks_sent.get()), tasks_now.get(), sizeof(ControllerTasksMessage));
          tasks->Write(*tasks_sent, in.t_s);   // before the output that counts it
        }
        out->tasks_sequence = tasks_sent->sequence;
      }
      ++beat.count;   // one per control cycle, as Stack::ControlCycle counts in one process
      beat.loop_allocations = process_link::LoopAllocations();
      heartbeat.Write(beat, in.t_s);
      outputs.Write(*out, in.t_s);
    });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "alphred: controller process: %s\n", e.what());
    code = 1;
  }
  _exit(code);   // no destructors of the parent's objects, no atexit handlers
}

}  // namespace alphred

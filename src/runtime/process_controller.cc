#include "runtime/process_controller.h"

#include <unistd.h>

#include <cstdio>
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
    [](ControlCycleInput* m) { m->sequence = kStop; }, [](const ControlCycleOutput& m) { return m.input_sequence; }};

}  // namespace

ProcessController::ProcessController(Stack& stack, double answer_timeout_s)
    : proxy_(kSpec, answer_timeout_s, stack.heartbeats().controller) {
  const std::uint64_t beats_so_far = stack.heartbeats().controller;
  plans_ = std::make_unique<ipc::ShmWriter<ControllerPlanMessage>>(
      ipc::TopicName(proxy_.child().session(), "controller_plan"), kControllerPlanLayout, "ControllerPlanMessage");
  plan_out_ = std::make_unique<ControllerPlanMessage>();
  proxy_.Start([&](const std::string& session) { ChildMain(stack, session, beats_so_far); });
}

ProcessController::~ProcessController() = default;   // the proxy sends the stop and reaps

const ControlCycleOutput& ProcessController::Run() {
  if (!alive() || paused()) return proxy_.answer();   // not asked by the stack (its fault gate); the last answer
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

void ProcessController::ChildMain(Stack& stack, const std::string& session, std::uint64_t beats) {
  int code = 0;
  try {
    ipc::ShmReader<ControlCycleInput> inputs(ipc::TopicName(session, "controller_input"), kControlCycleInputLayout,
                                             10.0, "ControlCycleInput");
    // The count before this child makes its topics: the parent sends its first message only
    // once it has attached to them, so no message can be missed (read after them, the count
    // could already hold the first one, which would never be answered).
    std::uint64_t seen = inputs.published();   // polls read the count, copy only a new message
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
    std::uint64_t handled = 0;   // the parent's sequence numbers start at 1
    process_link::StartLoopAllocationCount();   // start-up done: the loop allocates nothing
    for (int polls = 0;; ++polls) {
      std::uint64_t count = 0;
      if (inputs.published() == seen || inputs.Read(msg.get(), nullptr, &count) != ipc::ReadStatus::kOk ||
          msg->sequence == handled) {
        if (polls >= 2000) process_link::Nap();
        continue;
      }
      polls = 0;
      seen = count;
      handled = msg->sequence;
      if (msg->sequence == kStop) break;
      // A new plan: written before this input, so it is there (the parent waits for each
      // answer, so no later plan has replaced it).
      if (msg->plan_sequence != plan_seen) {
        plan_seen = msg->plan_sequence;
        if (plans.Read(plan.get()) == ipc::ReadStatus::kOk && plan->sequence == plan_seen)
          stack.ReceivePlan(plan->plan, plan->stamp_s);
        else
          throw std::runtime_error("plan " + std::to_string(plan_seen) + " missing from controller_plan");
      }
      stack.RunControlCycle(*msg, out.get());
      ++beat.count;   // one per control cycle, as Stack::ControlCycle counts in one process
      beat.loop_allocations = process_link::LoopAllocations();
      heartbeat.Write(beat, msg->t_s);
      outputs.Write(*out, msg->t_s);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "alphred: controller process: %s\n", e.what());
    code = 1;
  }
  _exit(code);   // no destructors of the parent's objects, no atexit handlers
}

}  // namespace alphred

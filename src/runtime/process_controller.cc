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

}  // namespace

ProcessController::ProcessController(Stack& stack, double answer_timeout_s)
    : answer_timeout_s_(answer_timeout_s),
      child_(process_link::NewSession("ctl"), {"controller_output", "controller_heartbeat"}),
      out_(std::make_unique<ControlCycleInput>()),
      in_(std::make_unique<ControlCycleOutput>()) {
  const std::uint64_t beats_so_far = stack.heartbeats().controller;
  beat_.count = beats_so_far;
  inputs_ = std::make_unique<ipc::ShmWriter<ControlCycleInput>>(ipc::TopicName(child_.session(), "controller_input"),
                                                                kControlCycleInputLayout, "ControlCycleInput");
  plans_ = std::make_unique<ipc::ShmWriter<ControllerPlanMessage>>(ipc::TopicName(child_.session(), "controller_plan"),
                                                                    kControllerPlanLayout, "ControllerPlanMessage");
  plan_out_ = std::make_unique<ControllerPlanMessage>();
  if (child_.Fork(kWhat)) ChildMain(stack, child_.session(), beats_so_far);
  try {
    outputs_ = process_link::AttachToChild<ControlCycleOutput>(child_, "controller_output", kControlCycleOutputLayout,
                                                               10.0, "ControlCycleOutput", kWhat);
    heartbeat_ = process_link::AttachToChild<HeartbeatMessage>(child_, "controller_heartbeat", kHeartbeatLayout, 10.0,
                                                               "HeartbeatMessage", kWhat);
  } catch (...) {
    child_.Stop(0.0);   // the topics it made before the failure go with it
    throw;
  }
}

ProcessController::~ProcessController() {
  if (child_.alive()) {
    out_->sequence = kStop;
    inputs_->Write(*out_, 0.0);
  }
  child_.Stop(2.0);
}

const ControlCycleOutput& ProcessController::Run() {
  if (!child_.alive() || child_.paused()) return *in_;   // not asked by the stack (its fault gate); the last answer
  const ipc::ShmReader<ControlCycleOutput>& outputs = *outputs_;
  const std::uint64_t before = outputs.published();   // before asking; polls copy only a newer message
  ++out_->sequence;
  inputs_->Write(*out_, out_->t_s);
  const std::uint64_t asked = out_->sequence;
  ControlCycleOutput* in = in_.get();
  process_link::WaitFor(
      [&] {
        return outputs.published() > before && outputs.Read(in) == ipc::ReadStatus::kOk && in->input_sequence == asked;
      },
      child_.pid_slot(), answer_timeout_s_, kWhat);
  return *in_;
}

void ProcessController::SendPlan(const WorldPlan& plan, std::uint64_t sequence, double stamp_s) {
  plan_out_->sequence = sequence;
  plan_out_->stamp_s = stamp_s;
  plan_out_->plan = plan;
  plans_->Write(*plan_out_, stamp_s);   // before the input that counts it: the child reads it first
}

std::uint64_t ProcessController::beats() const {
  HeartbeatMessage m;
  if (heartbeat_ && heartbeat_->Read(&m) == ipc::ReadStatus::kOk) beat_ = m;
  return beat_.count;
}

std::int64_t ProcessController::loop_allocations() const {
  beats();
  return beat_.loop_allocations;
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

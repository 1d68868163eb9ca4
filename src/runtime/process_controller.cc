#include "runtime/process_controller.h"

#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <limits>

#include "runtime/process_link.h"

namespace alphred {
namespace {

constexpr const char* kWhat = "controller";
constexpr std::uint64_t kStop = std::numeric_limits<std::uint64_t>::max();

}  // namespace

ProcessController::ProcessController(Stack& stack, double answer_timeout_s)
    : answer_timeout_s_(answer_timeout_s),
      session_(process_link::NewSession("ctl")),
      out_(std::make_unique<ControlCycleInput>()),
      in_(std::make_unique<ControlCycleOutput>()) {
  const std::uint64_t beats_so_far = stack.heartbeats().controller;
  beat_.count = beats_so_far;
  inputs_ = std::make_unique<ipc::ShmWriter<ControlCycleInput>>(ipc::TopicName(session_, "controller_input"),
                                                                kControlCycleInputLayout, "ControlCycleInput");
  child_ = process_link::ForkChild(kWhat);
  if (child_ == 0) ChildMain(stack, session_, beats_so_far);
  try {
    outputs_ = std::make_unique<ipc::ShmReader<ControlCycleOutput>>(ipc::TopicName(session_, "controller_output"),
                                                                    kControlCycleOutputLayout, 10.0, "ControlCycleOutput");
    heartbeat_ = std::make_unique<ipc::ShmReader<HeartbeatMessage>>(ipc::TopicName(session_, "controller_heartbeat"),
                                                                    kHeartbeatLayout, 10.0, "HeartbeatMessage");
  } catch (...) {
    process_link::KillAndReap(child_);
    throw;
  }
}

ProcessController::~ProcessController() {
  if (child_ > 0) {
    if (paused_) kill(child_, SIGCONT);
    out_->sequence = kStop;
    inputs_->Write(*out_, 0.0);
    process_link::Reap(child_, 2.0);
  }
  // A child that was killed (or died) could not remove the topics it wrote.
  for (const char* topic : {"controller_output", "controller_heartbeat"})
    ipc::ShmSegment::Unlink(ipc::TopicName(session_, topic));
}

const ControlCycleOutput& ProcessController::Run() {
  if (child_ <= 0 || paused_) return *in_;   // not asked by the stack (its fault gate); the last answer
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
      &child_, answer_timeout_s_, kWhat);
  return *in_;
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

void ProcessController::Kill(double t_s) {
  if (child_ <= 0) return;
  process_link::KillAndReap(child_);
  killed_pid_ = child_;
  killed_s_ = t_s;
  child_ = -1;
  paused_ = false;
}

void ProcessController::Pause(bool paused) {
  if (child_ <= 0 || paused == paused_) return;
  kill(child_, paused ? SIGSTOP : SIGCONT);
  paused_ = paused;
}

void ProcessController::ChildMain(Stack& stack, const std::string& session, std::uint64_t beats) {
  int code = 0;
  try {
    ipc::ShmReader<ControlCycleInput> inputs(ipc::TopicName(session, "controller_input"), kControlCycleInputLayout,
                                             10.0, "ControlCycleInput");
    ipc::ShmWriter<ControlCycleOutput> outputs(ipc::TopicName(session, "controller_output"),
                                               kControlCycleOutputLayout, "ControlCycleOutput");
    ipc::ShmWriter<HeartbeatMessage> heartbeat(ipc::TopicName(session, "controller_heartbeat"), kHeartbeatLayout,
                                               "HeartbeatMessage");
    HeartbeatMessage beat{beats};
    heartbeat.Write(beat, stack.time_s());
    auto msg = std::make_unique<ControlCycleInput>();
    auto out = std::make_unique<ControlCycleOutput>();
    std::uint64_t handled = 0;   // the parent's sequence numbers start at 1
    std::uint64_t seen = inputs.published();   // polls read the count, copy only a new message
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

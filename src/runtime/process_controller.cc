#include "runtime/process_controller.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace alphred {
namespace {

constexpr const char* kWhat = "controller";
constexpr std::uint64_t kStop = std::numeric_limits<std::uint64_t>::max();

const process_link::ProxySpec<ControlCycleInput, ControlCycleOutput> kSpec{
    kWhat, "ctl", "controller_input", kControlCycleInputLayout, "ControlCycleInput", "controller_output",
    kControlCycleOutputLayout, "ControlCycleOutput", "controller_heartbeat", "controller_loop",
    [](ControlCycleInput* m) { m->sequence = kStop; }, [](const ControlCycleInput& m) { return m.sequence == kStop; },
    [](const ControlCycleOutput& m) { return m.input_sequence; }};

}  // namespace

ProcessController::ProcessController(Stack& stack, double answer_timeout_s)
    : proxy_(kSpec, answer_timeout_s, stack.heartbeats().controller, {"controller_tasks", "controller_modes"}) {
  const std::uint64_t beats_so_far = stack.heartbeats().controller;
  plans_ = std::make_unique<ipc::ShmWriter<ControllerPlanMessage>>(
      ipc::TopicName(proxy_.child().session(), "controller_plan"), kControllerPlanLayout, "ControllerPlanMessage");
  plan_out_ = std::make_unique<ControllerPlanMessage>();
  proxy_.Start([&](const std::string& session) { ChildMain(stack, session, beats_so_far); });
  modes_in_ = std::make_unique<ControllerModesMessage>();
  modes_scratch_ = std::make_unique<ControllerModesMessage>();
  if (stack.tasks()) {
    tasks_in_ = std::make_unique<ControllerTasksMessage>();
    tasks_scratch_ = std::make_unique<ControllerTasksMessage>();
  }
  try {
    modes_ = process_link::AttachToChild<ControllerModesMessage>(proxy_.child(), "controller_modes",
                                                                 kControllerModesLayout, 10.0, "ControllerModesMessage",
                                                                 kWhat);
    if (stack.tasks())
      tasks_ = process_link::AttachToChild<ControllerTasksMessage>(proxy_.child(), "controller_tasks",
                                                                   kControllerTasksLayout, 10.0, "ControllerTasksMessage",
                                                                   kWhat);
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

// Reads the latest `topic` message into *scratch and swaps it in as *latest when the read is
// whole and answers `sequence`: in lockstep exactly it (written before the output that
// counts it; the child waits for the next input, so no later one has replaced it), free-
// running it or a later one (a busy read keeps the previous message). Otherwise, in lockstep,
// std::runtime_error naming what is missing.
template <class Message>
const Message& ReadRecords(const ipc::ShmReader<Message>* topic, std::unique_ptr<Message>* scratch,
                           std::unique_ptr<Message>* latest, std::uint64_t sequence, bool free_running,
                           const char* what) {
  const bool whole = topic && topic->Read(scratch->get()) == ipc::ReadStatus::kOk;
  if (whole && ((*scratch)->sequence == sequence || (free_running && (*scratch)->sequence > sequence))) {
    std::swap(*scratch, *latest);
    return **latest;
  }
  if (!free_running)
    throw std::runtime_error("runtime: " + std::string(what) + " " + std::to_string(sequence) + " missing");
  return **latest;
}

const ControllerTasksMessage& ProcessController::tasks(std::uint64_t sequence) {
  return ReadRecords(tasks_.get(), &tasks_scratch_, &tasks_in_, sequence, proxy_.is_free_running(),
                     "task records from controller_tasks:");
}

const ControllerModesMessage& ProcessController::modes(std::uint64_t sequence) {
  return ReadRecords(modes_.get(), &modes_scratch_, &modes_in_, sequence, proxy_.is_free_running(),
                     "mode record from controller_modes:");
}

namespace {

// Whether the mode machine's record in `a` differs from `b`'s: the sizes, the dropped count,
// and the entries in use (byte copies of the same values compare equal).
bool ModesDiffer(const ControllerModesMessage& a, const ControllerModesMessage& b) {
  if (a.timeline_size != b.timeline_size || a.transitions_size != b.transitions_size ||
      a.dropped_records != b.dropped_records)
    return true;
  const auto n_timeline = static_cast<std::size_t>(std::min(a.timeline_size, ControllerModesMessage::kCapacity));
  const auto n_transitions = static_cast<std::size_t>(std::min(a.transitions_size, ControllerModesMessage::kCapacity));
  return std::memcmp(a.timeline.data(), b.timeline.data(), n_timeline * sizeof(ModeInterval)) != 0 ||
         std::memcmp(a.transitions.data(), b.transitions.data(), n_transitions * sizeof(TransitionRecord)) != 0;
}

}  // namespace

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
    // The mode machine's record: as the fork had it (the HAL's copy of the machine holds the
    // same), then sent anew after each cycle that changed it.
    auto modes_sent = std::make_unique<ControllerModesMessage>();
    auto modes_now = std::make_unique<ControllerModesMessage>();
    stack.SaveModes(modes_sent.get());
    stack.SaveModes(modes_now.get());
    ipc::ShmWriter<ControllerModesMessage> modes(ipc::TopicName(session, "controller_modes"), kControllerModesLayout,
                                                 "ControllerModesMessage");
    process_link::StartLoopAllocationCount();   // start-up done: the loop allocates nothing
    const double rate_hz = process_link::free_running().controller_hz;
    const bool paced = process_link::free_running().enabled && rate_hz > 0.0;
    process_link::ServeInputsAt(kSpec, session, inputs, seen, 0, msg.get(), rate_hz, [&](const ControlCycleInput& in) {
      // A new plan: written before this input, so it is there. In lockstep it is this input's
      // (the parent waits for each answer, so no later plan has replaced it); free-running a
      // later one may have (the latest plan is taken, once).
      if (in.plan_sequence > plan_seen) {
        if (plans.Read(plan.get()) == ipc::ReadStatus::kOk && plan->sequence >= in.plan_sequence &&
            (paced || plan->sequence == in.plan_sequence)) {
          plan_seen = plan->sequence;
          stack.ReceivePlan(plan->plan, plan->stamp_s);
        } else if (!paced) {
          throw std::runtime_error("plan " + std::to_string(in.plan_sequence) + " missing from controller_plan");
        }   // free-running, a plan being overwritten: read again next run
      }
      stack.RunControlCycle(in, out.get());
      stack.SaveModes(modes_now.get());
      if (ModesDiffer(*modes_now, *modes_sent)) {
        modes_now->sequence = modes_sent->sequence + 1;
        std::memcpy(static_cast<void*>(modes_sent.get()), modes_now.get(), sizeof(ControllerModesMessage));
        modes.Write(*modes_sent, in.t_s);   // before the output that counts it
      }
      out->modes_sequence = modes_sent->sequence;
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

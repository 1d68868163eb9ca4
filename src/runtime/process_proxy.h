// ChildProxy<In, Out>: the parent's side of one loop in its own process, the shape the
// estimator's, the MPC's, the controller's and the planner's proxies share
// (runtime/process_{estimator,mpc,controller,planner}.h): the writer of the child's input
// topic, the fork, the readers of its output and heartbeat topics (the child is stopped and
// its topics removed if attaching fails), one lockstep question and answer, and the stop
// message then Child::Stop(2.0) at the end; and the child's side of the same loop, ServeInputs
// (lockstep) or ServePaced (free-running: process_link::FreeRunning), chosen by ServeInputsAt.
// Start-up and shut-down allocate; Ask, beats, loop_allocations and ServeInputs' polls
// allocate nothing (the 1 kHz path).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>

#include "ipc/shm_topic.h"
#include "runtime/heartbeat.h"
#include "runtime/loop_timing.h"
#include "runtime/process_link.h"

// A free-running child's own loop timing (ServeInputsAt), numbers only.
template <>
struct alphred::ipc::ShmCopyable<alphred::LoopTimingStats> : std::true_type {};

namespace alphred::process_link {

inline constexpr std::uint32_t kLoopTimingLayout = 1;   // bump with LoopTimingStats

// What tells one proxy's topics and messages apart (string literals: static storage).
template <class In, class Out>
struct ProxySpec {
  const char* what;            // "estimator": the process's name in errors
  const char* session_prefix;  // "est": its topics' session (NewSession)
  const char* input_topic;     // written by the parent
  std::uint32_t input_layout;
  const char* input_type;
  const char* output_topic;    // written by the child
  std::uint32_t output_layout;
  const char* output_type;
  const char* heartbeat_topic;   // written by the child (HeartbeatMessage)
  const char* loop_topic;        // written by a free-running child (LoopTimingStats); nullptr: always lockstep
  void (*mark_stop)(In* message);                     // makes `message` the stop message
  bool (*is_stop)(const In& message);                 // mark_stop's message (the child ends)
  std::uint64_t (*answers)(const Out& message);       // the input sequence `message` answers
};

template <class In, class Out>
class ChildProxy {
 public:
  // Creates the input topic. beats_so_far: the loop's heartbeat at the fork (beats() until
  // the child's first). more_child_topics: other topics the child writes (string literals,
  // removed with the child's; nullptr: none).
  ChildProxy(const ProxySpec<In, Out>& spec, double answer_timeout_s, std::uint64_t beats_so_far = 0,
             std::array<const char*, 2> more_child_topics = {})
      : spec_(spec),
        answer_timeout_s_(answer_timeout_s),
        free_running_(process_link::free_running().enabled && spec.loop_topic != nullptr),
        child_(NewSession(spec.session_prefix),
               {spec.output_topic, spec.heartbeat_topic, more_child_topics[0], more_child_topics[1], spec.loop_topic}),
        out_(std::make_unique<In>()),
        in_(std::make_unique<Out>()),
        scratch_(std::make_unique<Out>()) {
    beat_.count = beats_so_far;
    inputs_ = std::make_unique<ipc::ShmWriter<In>>(ipc::TopicName(child_.session(), spec_.input_topic),
                                                   spec_.input_layout, spec_.input_type);
  }
  // Sends the stop message to a running child, then Child::Stop(2.0): reaped, topics removed.
  ~ChildProxy() {
    if (child_.alive()) {
      spec_.mark_stop(out_.get());
      inputs_->Write(*out_, 0.0);
    }
    child_.Stop(2.0);
  }
  ChildProxy(const ChildProxy&) = delete;
  ChildProxy& operator=(const ChildProxy&) = delete;

  // Forks; the child runs child_main(session) (which must end in _exit); the parent attaches
  // to the child's output and heartbeat topics (up to 10 s each), stopping the child on failure.
  template <class ChildMain>
  void Start(ChildMain child_main) {
    if (child_.Fork(spec_.what)) child_main(child_.session());
    try {
      outputs_ =
          AttachToChild<Out>(child_, spec_.output_topic, spec_.output_layout, 10.0, spec_.output_type, spec_.what);
      heartbeat_ = AttachToChild<HeartbeatMessage>(child_, spec_.heartbeat_topic, kHeartbeatLayout, 10.0,
                                                   "HeartbeatMessage", spec_.what);
      if (free_running_)
        loop_ = AttachToChild<LoopTimingStats>(child_, spec_.loop_topic, kLoopTimingLayout, 10.0, "LoopTimingStats",
                                               spec_.what);
    } catch (...) {
      child_.Stop(0.0);   // the topics it made before the failure go with it
      throw;
    }
  }

  // The input being filled (its sequence set by the caller) and the latest answer.
  In& out() { return *out_; }
  Out& answer() { return *in_; }
  const Out& answer() const { return *in_; }

  // Writes out() stamped stamp_s and waits for the answer to `asked` (spec.answers); a child
  // that died or did not answer in time: std::runtime_error (WaitFor). *answer_stamp_s: the
  // answer's stamp.
  // Free-running (process_link::free_running): writes out() and returns at once with the
  // latest answer the child has published (copied whole into a spare buffer, so a busy read
  // keeps the previous answer); `asked` is not waited for.
  const Out& Ask(std::uint64_t asked, double stamp_s, double* answer_stamp_s = nullptr) {
    if (free_running_) return Latest(stamp_s, answer_stamp_s);
    const ipc::ShmReader<Out>& outputs = *outputs_;
    const std::uint64_t before = outputs.published();   // before asking; polls copy only a newer message
    inputs_->Write(*out_, stamp_s);
    Out* in = in_.get();
    std::uint64_t (*answers)(const Out&) = spec_.answers;
    WaitFor([&] { return outputs.published() > before && outputs.Read(in, answer_stamp_s) == ipc::ReadStatus::kOk &&
                         answers(*in) == asked; },
            child_.pid_slot(), answer_timeout_s_, spec_.what);
    return *in_;
  }

  // The child's heartbeat counter as it last published it, and its loop's allocations after
  // its start-up (-1: not counted; SetChildAllocationProbe).
  std::uint64_t beats() const {
    HeartbeatMessage m;
    if (heartbeat_ && heartbeat_->Read(&m) == ipc::ReadStatus::kOk) beat_ = m;
    return beat_.count;
  }
  std::int64_t loop_allocations() const {
    beats();
    return beat_.loop_allocations;
  }

  // A free-running child's own loop timing as it last published it (every 100 runs and at
  // its stop); false: not free-running or nothing published yet.
  bool loop_stats(LoopTimingStats* s) const { return loop_ && loop_->Read(s) == ipc::ReadStatus::kOk; }
  bool is_free_running() const { return free_running_; }

  // Free-running: the latest answer (taken in if newer than the last, as Ask), asking nothing.
  const Out& Poll(double* answer_stamp_s = nullptr) {
    std::uint64_t count = 0;
    double stamp = 0.0;
    if (outputs_->published() != answers_seen_ &&
        outputs_->Read(scratch_.get(), &stamp, &count) == ipc::ReadStatus::kOk) {
      std::swap(in_, scratch_);
      answers_seen_ = count;
      answer_stamp_s_ = stamp;
    }
    if (answer_stamp_s) *answer_stamp_s = answer_stamp_s_;
    return *in_;
  }

  Child& child() { return child_; }
  const Child& child() const { return child_; }

 private:
  const Out& Latest(double stamp_s, double* answer_stamp_s) {
    inputs_->Write(*out_, stamp_s);
    return Poll(answer_stamp_s);
  }

  ProxySpec<In, Out> spec_;
  double answer_timeout_s_;
  bool free_running_;
  Child child_;
  std::unique_ptr<ipc::ShmWriter<In>> inputs_;
  std::unique_ptr<ipc::ShmReader<Out>> outputs_;
  std::unique_ptr<ipc::ShmReader<HeartbeatMessage>> heartbeat_;
  std::unique_ptr<ipc::ShmReader<LoopTimingStats>> loop_;   // free-running only
  std::unique_ptr<In> out_;   // heap: the messages are large (a WorldPlan, an MPC request)
  std::unique_ptr<Out> in_;
  std::unique_ptr<Out> scratch_;        // free-running: the next answer is read here, then swapped in
  std::uint64_t answers_seen_ = 0;      // free-running: the output topic's count as last read
  double answer_stamp_s_ = 0.0;
  mutable HeartbeatMessage beat_;   // the last heartbeat read (kept when a read is busy)
};

// The child's input loop, as every child of a ChildProxy runs it: polls `inputs` (2000 spins,
// then a nap between polls: Nap) for a message published after count `seen` whose sequence is
// not `handled`, copies it into *msg and returns at spec.is_stop's message, else calls
// handle(*msg) (which publishes the answer) and polls again. `seen`: the input topic's count
// read before the child made its own topics (the parent sends its first message only once it
// has attached to them, so none is missed); `handled`: the sequence the fork already answered
// (0: the parent's sequences start at 1). Polls read the count and copy only a new message.
template <class In, class Out, class Handle>
void ServeInputs(const ProxySpec<In, Out>& spec, const ipc::ShmReader<In>& inputs, std::uint64_t seen,
                 std::uint64_t handled, In* msg, Handle handle) {
  for (int polls = 0;; ++polls) {
    std::uint64_t count = 0;
    if (inputs.published() == seen || inputs.Read(msg, nullptr, &count) != ipc::ReadStatus::kOk ||
        msg->sequence == handled) {
      if (polls >= 2000) Nap();
      continue;
    }
    polls = 0;
    seen = count;
    handled = msg->sequence;
    if (spec.is_stop(*msg)) return;
    handle(*msg);
  }
}

// A free-running child's loop (process_link::free_running): released every 1 / rate_hz on
// CLOCK_MONOTONIC (absolute-time sleeps; behind by more than a period, the schedule restarts
// from now rather than running a burst), each run takes the latest input if it is new
// (published after `seen`, its sequence not `handled`) and hands it to handle(); the stop
// message ends it. Its own timing (runtime/loop_timing.h: runs, rate, deadline misses, the
// period error) goes to the topic spec.loop_topic every 100 runs and at the stop. The topic
// and the histogram are made first, then the loop's allocation count restarts: the loop
// itself allocates nothing.
template <class In, class Out, class Handle>
void ServePaced(const ProxySpec<In, Out>& spec, const std::string& session, const ipc::ShmReader<In>& inputs,
                std::uint64_t seen, std::uint64_t handled, In* msg, double rate_hz, Handle handle) {
  ipc::ShmWriter<LoopTimingStats> loop(ipc::TopicName(session, spec.loop_topic), kLoopTimingLayout, "LoopTimingStats");
  LoopTiming timing(rate_hz);
  const double period_s = 1.0 / rate_hz;
  StartLoopAllocationCount();
  double release_s = MonotonicNowS();
  for (std::uint64_t runs = 1;; ++runs) {
    release_s += period_s;
    SleepUntilS(release_s);
    const double wake_s = MonotonicNowS();
    timing.Record(wake_s, release_s);
    if (wake_s > release_s + period_s) release_s = wake_s;
    std::uint64_t count = 0;
    if (inputs.published() != seen && inputs.Read(msg, nullptr, &count) == ipc::ReadStatus::kOk &&
        msg->sequence != handled) {
      seen = count;
      handled = msg->sequence;
      if (spec.is_stop(*msg)) {
        loop.Write(timing.Stats(), wake_s);
        return;
      }
      handle(*msg);
    }
    if (runs % 100 == 0) loop.Write(timing.Stats(), wake_s);
  }
}

// What every child's main runs: ServePaced at rate_hz when the run is free-running, else the
// lockstep ServeInputs.
template <class In, class Out, class Handle>
void ServeInputsAt(const ProxySpec<In, Out>& spec, const std::string& session, const ipc::ShmReader<In>& inputs,
                   std::uint64_t seen, std::uint64_t handled, In* msg, double rate_hz, Handle handle) {
  if (free_running().enabled && rate_hz > 0.0)
    ServePaced(spec, session, inputs, seen, handled, msg, rate_hz, handle);
  else
    ServeInputs(spec, inputs, seen, handled, msg, handle);
}

}  // namespace alphred::process_link

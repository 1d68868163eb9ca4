// ChildProxy<In, Out>: the parent's side of one loop in its own process, the shape the
// estimator's, the MPC's, the controller's and the planner's proxies share
// (runtime/process_{estimator,mpc,controller,planner}.h): the writer of the child's input
// topic, the fork, the readers of its output and heartbeat topics (the child is stopped and
// its topics removed if attaching fails), one lockstep question and answer, and the stop
// message then Child::Stop(2.0) at the end; and the child's side of the same loop, ServeInputs.
// Start-up and shut-down allocate; Ask, beats, loop_allocations and ServeInputs' polls
// allocate nothing (the 1 kHz path).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "ipc/shm_topic.h"
#include "runtime/heartbeat.h"
#include "runtime/process_link.h"

namespace alphred::process_link {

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
        child_(NewSession(spec.session_prefix),
               {spec.output_topic, spec.heartbeat_topic, more_child_topics[0], more_child_topics[1]}),
        out_(std::make_unique<In>()),
        in_(std::make_unique<Out>()) {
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
  const Out& Ask(std::uint64_t asked, double stamp_s, double* answer_stamp_s = nullptr) {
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

  Child& child() { return child_; }
  const Child& child() const { return child_; }

 private:
  ProxySpec<In, Out> spec_;
  double answer_timeout_s_;
  Child child_;
  std::unique_ptr<ipc::ShmWriter<In>> inputs_;
  std::unique_ptr<ipc::ShmReader<Out>> outputs_;
  std::unique_ptr<ipc::ShmReader<HeartbeatMessage>> heartbeat_;
  std::unique_ptr<In> out_;   // heap: the messages are large (a WorldPlan, an MPC request)
  std::unique_ptr<Out> in_;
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

}  // namespace alphred::process_link

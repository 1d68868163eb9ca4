// What the loops that run as child processes (runtime/process_mpc.h,
// runtime/process_estimator.h, runtime/process_controller.h, app/serve_teleop_process.h)
// share: a fork of the built stack that dies with its parent, a session name for its topics,
// one child's lifecycle (Child: pause, kill, the stop that reaps and removes its topics), an
// attach to the child's topics that fails at once when the child died, and a lockstep wait for
// an answer that never hangs. Start-up and shut-down may allocate; WaitFor allocates nothing
// (the 1 kHz path).
#pragma once

#include <sys/types.h>

#include <array>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <string>

#include "ipc/shm_topic.h"

namespace alphred::process_link {

double MonotonicNowS();
void Nap();   // 20 us: the poll period once the spins are spent
// clock_nanosleep to the absolute CLOCK_MONOTONIC time t_s (MonotonicNowS's clock).
void SleepUntilS(double t_s);

// Free-running loops (`alphred serve --realtime --processes --free-running`, docs/runtime.md
// "Free-running loops"): each child paces itself to CLOCK_MONOTONIC at its own rate and
// serves the latest input it finds (ServeInputsAt); the parent sends without waiting and
// takes the latest answer (ChildProxy::Ask); the HAL-side safety layer's heartbeat and
// staleness timeouts protect the robot. Set before the proxies are made (the children
// inherit it); off (the default): every exchange in lockstep.
struct FreeRunning {
  bool enabled = false;
  double estimator_hz = 0.0, controller_hz = 0.0, mpc_hz = 0.0;   // each child's own rate
};
void SetFreeRunning(const FreeRunning& f);
const FreeRunning& free_running();

// "<prefix><pid>_<n>": the session of one child's topics (ipc::TopicName), unique per run.
std::string NewSession(const char* prefix);

// The children's loops count their own heap allocations after start-up when a test asks
// (tests/testing/allocation_counter.h; STYLE 11 across processes): start() counts from zero
// in the calling process, count() returns the allocations since. Set before the fork (the
// children inherit it); unset (production) the loops report -1, not counted.
struct AllocationProbe {
  void (*start)() = nullptr;
  long (*count)() = nullptr;
};
void SetChildAllocationProbe(AllocationProbe probe);
// In a child, where its loop starts (its topics and buffers made): counting from here on.
void StartLoopAllocationCount();
// In a child: its loop's allocations since StartLoopAllocationCount, or -1 without a probe.
// Published with the loop's heartbeat (HeartbeatMessage::loop_allocations).
std::int64_t LoopAllocations();

// fork() after flushing stdio (nothing buffered is written twice). In the child: dies with
// the parent (PR_SET_PDEATHSIG), ignores SIGINT (the parent ends the run). Returns the pid
// (0 in the child); std::runtime_error naming `what` when fork fails.
pid_t ForkChild(const char* what);

// Polls `done()` (2000 spins, then a nap between polls) until it is true. Every 256 polls
// after the spins: `child` reaped as dead -> *child = -1 and std::runtime_error
// "runtime: the <what> process died"; longer than timeout_s -> "... did not answer in time".
template <class Done>
void WaitFor(Done done, pid_t* child, double timeout_s, const char* what);

// After the stop message was sent: waits up to grace_s for the child to exit, then SIGKILL.
void Reap(pid_t child, double grace_s);
// SIGKILL and reap (a `kill` fault): gone before the next message.
void KillAndReap(pid_t child);

[[noreturn]] void ThrowDied(const char* what);
[[noreturn]] void ThrowLate(const char* what);
bool ReapedDead(pid_t child);   // waitpid WNOHANG: the child has exited

// One child process as its proxy holds it: the pid while it runs, the `stall` fault's
// SIGSTOP / SIGCONT, the `kill` fault's SIGKILL (reaped at once, its pid and time kept for
// summary.json `killed_processes`), and the stop that reaps it and removes the topics it
// wrote (a killed or failed child cannot remove them itself).
class Child {
 public:
  // `session`: its topics' session (ipc::TopicName); `child_topics`: the topics the child
  // writes (string literals, at most 5), removed by Stop().
  Child(std::string session, std::initializer_list<const char*> child_topics);
  ~Child();   // Stop(0): never leaves a process or a segment behind
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  // Forks (ForkChild); returns true in the child.
  bool Fork(const char* what);
  const std::string& session() const { return session_; }
  pid_t pid() const { return pid_; }   // -1: not running (never started, killed, died, stopped)
  pid_t* pid_slot() { return &pid_; }  // for WaitFor, which marks a child found dead
  bool alive() const { return pid_ > 0; }
  bool paused() const { return paused_; }
  pid_t killed_pid() const { return killed_pid_; }   // -1: none
  double killed_s() const { return killed_s_; }      // the stack time given to Kill

  void Kill(double t_s);      // SIGKILL and reap: gone before the next message
  void Pause(bool paused);    // SIGSTOP / SIGCONT
  // After the caller sent its stop message (if alive()): SIGCONT if paused, waits up to
  // grace_s for the child to exit, then SIGKILL; reaps; unlinks the child's topics. Idempotent.
  void Stop(double grace_s);

 private:
  std::string session_;
  std::array<const char*, 5> topics_{};   // string literals (static storage); nullptr: none
  pid_t pid_ = -1;
  pid_t killed_pid_ = -1;
  double killed_s_ = -1.0;
  bool paused_ = false;
};

// A reader of a topic `child` writes (ipc::ShmReader), waiting up to timeout_s for the child to
// make it; a child that exited first is reaped (its pid -1) and std::runtime_error "runtime:
// the <what> process died" at once, not after the timeout.
bool TopicExists(const std::string& topic);
template <class T>
std::unique_ptr<ipc::ShmReader<T>> AttachToChild(Child& child, const char* topic, std::uint32_t layout_version,
                                                 double timeout_s, const char* type_name, const char* what) {
  const std::string name = ipc::TopicName(child.session(), topic);
  const double end = MonotonicNowS() + timeout_s;
  while (!TopicExists(name) && MonotonicNowS() < end) {
    if (ReapedDead(child.pid())) {
      *child.pid_slot() = -1;
      ThrowDied(what);
    }
    Nap();
  }
  const double left_s = end - MonotonicNowS();
  return std::make_unique<ipc::ShmReader<T>>(name, layout_version, left_s > 0.0 ? left_s : 0.0, type_name);
}

template <class Done>
void WaitFor(Done done, pid_t* child, double timeout_s, const char* what) {
  constexpr int kSpins = 2000;
  const double start = MonotonicNowS();
  for (int polls = 0;; ++polls) {
    if (done()) return;
    if (polls < kSpins) continue;
    if ((polls & 255) == 0) {
      if (ReapedDead(*child)) {
        *child = -1;
        ThrowDied(what);
      }
      if (MonotonicNowS() - start > timeout_s) ThrowLate(what);
    }
    Nap();
  }
}

}  // namespace alphred::process_link

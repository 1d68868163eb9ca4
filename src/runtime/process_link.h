// What the loops that run as child processes (runtime/process_mpc.h,
// runtime/process_estimator.h) share: a fork of the built stack that dies with its parent, a
// session name for its topics, a lockstep wait for an answer that never hangs, and a stop
// that reaps. Start-up and shut-down may allocate; WaitFor allocates nothing (the 1 kHz path).
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>

namespace alphred::process_link {

double MonotonicNowS();
void Nap();   // 20 us: the poll period once the spins are spent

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

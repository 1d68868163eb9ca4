// Watches that a loop makes progress (issue 15 item 3): the loop calls Beat() once per tick;
// a thread of the watchdog's own fires `on_stall` once if no beat came for `timeout_s`.
// Bounded inputs remove every hang the issue reproduced; this catches the next one, so a run
// can no longer sit silently on one step forever. Beat() is an atomic store: it allocates
// nothing and never blocks the loop.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>

namespace alphred {

class StepWatchdog {
 public:
  // `on_stall(stalled_s, last_sim_time_s)` runs on the watchdog's thread, at most once. It
  // must not touch what the stalled loop owns; `alphred run` writes a summary that says so and
  // ends the process.
  using OnStall = std::function<void(double stalled_s, double last_sim_time_s)>;

  StepWatchdog(double timeout_s, OnStall on_stall);
  ~StepWatchdog();   // stops and joins the thread
  StepWatchdog(const StepWatchdog&) = delete;
  StepWatchdog& operator=(const StepWatchdog&) = delete;

  void Beat(double sim_time_s) noexcept {
    sim_time_s_.store(sim_time_s, std::memory_order_relaxed);
    beats_.fetch_add(1, std::memory_order_release);
  }
  bool fired() const { return fired_.load(); }

 private:
  void Watch();

  const double timeout_s_;
  const OnStall on_stall_;
  std::atomic<std::uint64_t> beats_{0};
  std::atomic<double> sim_time_s_{0.0};
  std::atomic<bool> fired_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace alphred

#include "runtime/step_watchdog.h"

#include <algorithm>
#include <chrono>
#include <utility>

namespace alphred {

StepWatchdog::StepWatchdog(double timeout_s, OnStall on_stall)
    : timeout_s_(timeout_s), on_stall_(std::move(on_stall)), thread_([this] { Watch(); }) {}

StepWatchdog::~StepWatchdog() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void StepWatchdog::Watch() {
  using Clock = std::chrono::steady_clock;
  // Checked a few times per timeout, so a stall is reported within 1.25 timeouts.
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(std::max(timeout_s_ / 4.0, 1e-3)));
  std::uint64_t seen = beats_.load(std::memory_order_acquire);
  Clock::time_point last_change = Clock::now();
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    wake_.wait_for(lock, period, [this] { return stop_; });
    if (stop_) break;
    const std::uint64_t now_beats = beats_.load(std::memory_order_acquire);
    const Clock::time_point now = Clock::now();
    if (now_beats != seen) {
      seen = now_beats;
      last_change = now;
      continue;
    }
    const double stalled_s = std::chrono::duration<double>(now - last_change).count();
    if (stalled_s >= timeout_s_) {
      fired_.store(true);
      lock.unlock();
      on_stall_(stalled_s, sim_time_s_.load(std::memory_order_relaxed));
      return;
    }
  }
}

}  // namespace alphred

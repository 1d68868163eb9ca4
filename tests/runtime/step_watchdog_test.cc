// StepWatchdog (issue 15 item 3): fires once when the beats stop, never while they come. The
// reference is the test's own clock and beat count; the bounds are generous (a loaded machine
// may delay the watchdog's thread, never make it fire early), and no test asserts a duration.
#include "runtime/step_watchdog.h"

#include <atomic>
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

namespace alphred {
namespace {

using Clock = std::chrono::steady_clock;

TEST(StepWatchdog, FiresOnceAfterTheBeatsStopWithTheLastSimTime) {
  std::atomic<int> calls{0};
  std::atomic<double> stalled{0.0}, last_t{-1.0};
  const auto start = Clock::now();
  StepWatchdog w(0.1, [&](double stalled_s, double t_s) {
    stalled = stalled_s;
    last_t = t_s;
    ++calls;
  });
  for (int k = 1; k <= 50; ++k) {
    w.Beat(0.001 * k);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  // Now the "loop" hangs.
  while (calls == 0 && Clock::now() - start < std::chrono::seconds(30)) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));   // it must not fire again
  EXPECT_EQ(calls, 1);
  EXPECT_TRUE(w.fired());
  EXPECT_GE(stalled, 0.1);             // never early
  EXPECT_DOUBLE_EQ(last_t, 0.050);     // where the loop stood
}

TEST(StepWatchdog, NeverFiresWhileTheLoopBeats) {
  std::atomic<int> calls{0};
  {
    StepWatchdog w(5.0, [&](double, double) { ++calls; });
    const auto start = Clock::now();
    long k = 0;
    while (Clock::now() - start < std::chrono::milliseconds(500)) w.Beat(1e-3 * static_cast<double>(++k));
    EXPECT_FALSE(w.fired());
  }   // destroyed while beating: joins without firing
  EXPECT_EQ(calls, 0);
}

TEST(StepWatchdog, DestroyedBeforeTheTimeoutNeverFires) {
  std::atomic<int> calls{0};
  { StepWatchdog w(3600.0, [&](double, double) { ++calls; }); }   // no beat at all, joins at once
  EXPECT_EQ(calls, 0);
}

}  // namespace
}  // namespace alphred

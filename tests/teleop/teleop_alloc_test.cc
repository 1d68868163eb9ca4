// The real-time runtime's per-tick parts allocate nothing (STYLE 11, issue 14): the teleop
// command source the stack polls every HAL tick (the seqlock read and the safety rules) and
// the HAL-side safety layer's Write / Step, nominal and damping.
#include <gtest/gtest.h>

#include "../testing/allocation_counter.h"
#include "../testing/default_robot.h"
#include "../testing/still_robot.h"
#include "runtime/safety_layer.h"
#include "teleop/teleop_command_source.h"
#include "teleop/teleop_server.h"

namespace alphred {
namespace {

double g_now = 0.0;
double FakeClock() { return g_now; }

TEST(RuntimeAllocation, TeleopPollAndSafetyLayerAllocateNothing) {
  teleop::TeleopServer server(teleop::TeleopServerConfig{});   // not started: its inbox is read as is
  teleop::TeleopCommandSource source(server, teleop::TeleopLimits{}, teleop::TeleopGaitTiming{}, &FakeClock);
  testing::StillRobot robot(testing::DefaultRobot(), ModePoseId::kOmni);
  robot.recording = false;
  SafetyLayer layer(robot, SafetyLayerConfig{});
  BodyState estimate;
  estimate.valid = true;
  layer.WatchAttitude(&estimate);
  hal::JointCommand cmd;
  source.Poll(0.0);   // first touches outside the window
  layer.Write(cmd);
  layer.Step();
  long polls = 0;
  {
    alphred::testing::AllocationWindow window;
    for (int i = 0; i < 2000; ++i) {
      g_now = 1e-3 * i;
      polls += source.Poll(g_now).velocity.vx_mps == 0.0;
      if (i == 1000) layer.EngageEstop(true);   // the damping path too
      estimate.t_s = robot.sensors().t_s;        // a live estimator's (a stale one trips)
      layer.Write(cmd);
      layer.Step();
    }
    EXPECT_EQ(window.count(), 0);
  }
  EXPECT_EQ(polls, 2000);   // nobody connected: the robot holds still throughout
  EXPECT_TRUE(layer.damping());
  // 1 before the window, 1000 commands passed on, then 1000 ticks of damping at Write and at Step.
  EXPECT_EQ(robot.writes, 1 + 1000 + 2 * 1000);
}

}  // namespace
}  // namespace alphred

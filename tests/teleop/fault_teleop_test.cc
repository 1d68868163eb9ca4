// Teleop faults in lockstep (issue 14 item 5; teleop/teleop_timeline_source.h): the MPC trot
// driven by an operator whose frames stop (drop stream: teleop) or whose client dies (kill
// process: teleop). The robot must stop: the command the stack follows is zero within the
// documented 0.5 s (docs/teleop.md "Safety rules"), and the body comes to rest. References:
// the rules' documented limits, the stack's own command, MuJoCo's ground-truth velocity.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "runtime/scenario.h"
#include "runtime/simulation.h"
#include "teleop/teleop_timeline_source.h"

namespace alphred::teleop {
namespace {

constexpr double kFaultT = 3.0;
constexpr double kRestSpeedMps = 0.1;   // "stopped": the trot standing in place sways a little

struct StopFigures {
  double zero_after_s = -1;   // from the fault to the first zero velocity command
  double rest_after_s = -1;   // from the fault to the body below kRestSpeedMps for good
  bool nonzero_later = false;
};

StopFigures Drive(const Fault& fault, TripKind expected) {
  Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/mpc_trot.yaml");
  s.duration_s = 6.0;
  s.faults = {fault};
  TeleopTimelineSource op(s);
  Simulation sim(s, op);
  StopFigures f;
  while (!sim.Done()) {
    sim.Tick();
    const double t = sim.time_s();
    const VelocityCommand& v = sim.stack().command().velocity;
    const bool zero = v.vx_mps == 0.0 && v.vy_mps == 0.0 && v.yaw_rate_radps == 0.0;
    if (t < kFaultT) {
      EXPECT_EQ(op.safety().state() == TeleopState::kActive, true) << "t " << t;
      continue;
    }
    if (zero && f.zero_after_s < 0) f.zero_after_s = t - kFaultT;
    if (!zero && f.zero_after_s >= 0) f.nonzero_later = true;
    const double speed = sim.robot_const().ground_truth()->v_WB_mps.head<2>().norm();
    if (speed < kRestSpeedMps && f.rest_after_s < 0) f.rest_after_s = t - kFaultT;
    if (speed >= kRestSpeedMps) f.rest_after_s = -1;
  }
  EXPECT_FALSE(sim.metrics().fell);
  bool tripped = false;
  for (std::size_t i = 0; i < op.safety().trips(); ++i) tripped = tripped || op.safety().trip(i).kind == expected;
  EXPECT_TRUE(tripped) << ToString(expected);
  EXPECT_GE(f.zero_after_s, 0.0);
  EXPECT_LE(f.zero_after_s, op.safety().limits().stop_after_s + op.safety().limits().period_s);
  EXPECT_FALSE(f.nonzero_later);
  EXPECT_GE(f.rest_after_s, 0.0) << "the body came to rest";
  return f;
}

TEST(TeleopFaults, ClientKilledStopsAtOnce) {
  Fault kill;
  kill.t_s = kFaultT;
  kill.type = FaultType::kKill;
  kill.process = FaultProcess::kTeleop;
  const StopFigures f = Drive(kill, TripKind::kOperatorLost);
  std::printf("teleop client killed at %.1f s: zero command after %.3f s (limit 0.5 s), body at rest (< %.1f m/s) after "
              "%.2f s\n", kFaultT, f.zero_after_s, kRestSpeedMps, f.rest_after_s);
}

TEST(TeleopFaults, FramesDroppedRampThenStopWithinHalfASecond) {
  Fault drop;
  drop.t_s = kFaultT;
  drop.type = FaultType::kDrop;
  drop.stream = FaultStream::kTeleop;
  const StopFigures f = Drive(drop, TripKind::kTeleopTimeout);
  // Ramping, not a jump: the command reaches zero only near 0.5 s.
  EXPECT_GT(f.zero_after_s, 0.4);
  std::printf("teleop frames dropped from %.1f s: ramp from 75 ms, zero command after %.3f s (limit 0.5 s), body at rest "
              "after %.2f s\n", kFaultT, f.zero_after_s, f.rest_after_s);
}

}  // namespace
}  // namespace alphred::teleop

// TeleopSafety's rules (docs/teleop.md "Safety rules") on an explicit timeline: the command
// at each age of the last frame against the closed form of the ramp, the stops, the e-stop
// latch and its reset, request edges and the trip record.
#include "teleop/teleop_safety.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace alphred::teleop {
namespace {

TeleopInput Frame(std::uint32_t seq, double rx_s, float vx, std::uint8_t flags = kFlagDeadman) {
  TeleopInput in;
  in.connection = 1;
  in.has_frame = true;
  in.rx_s = rx_s;
  in.frame.sequence = seq;
  in.frame.vx_mps = vx;
  in.frame.vy_mps = -0.2f;
  in.frame.yaw_rate_radps = 0.3f;
  in.frame.flags = flags;
  return in;
}

TEST(TeleopSafety, NothingConnectedHoldsStill) {
  TeleopSafety s;
  const ControlCommand& c = s.Update(10.0, 0.0, TeleopInput{});
  EXPECT_EQ(s.state(), TeleopState::kNoClient);
  EXPECT_EQ(c.velocity.vx_mps, 0.0);
  TeleopInput connected;
  connected.connection = 1;   // connected, nothing sent yet
  s.Update(10.1, 0.1, connected);
  EXPECT_EQ(s.state(), TeleopState::kNoClient);
  EXPECT_EQ(s.command().velocity.vx_mps, 0.0);
}

TEST(TeleopSafety, LateFramesRampToZeroAndStopAtHalfASecond) {
  const TeleopLimits L;
  TeleopSafety s(L);
  const TeleopInput in = Frame(1, 100.0, 0.8f);
  s.Update(100.01, 0.0, in);
  EXPECT_EQ(s.state(), TeleopState::kActive);
  EXPECT_DOUBLE_EQ(s.command().velocity.vx_mps, static_cast<double>(0.8f));
  EXPECT_DOUBLE_EQ(s.command().velocity.vy_mps, static_cast<double>(-0.2f));
  // Within 3 periods (75 ms): unchanged.
  s.Update(100.07, 0.0, in);
  EXPECT_EQ(s.state(), TeleopState::kActive);
  // Later: linear from 1 at 75 ms to 0 at 500 ms.
  for (double age : {0.1, 0.2, 0.3, 0.45}) {
    s.Update(100.0 + age, 0.0, in);
    EXPECT_EQ(s.state(), TeleopState::kRamping) << age;
    const double scale = (0.5 - age) / (0.5 - 0.075);
    EXPECT_NEAR(s.command().velocity.vx_mps, scale * static_cast<double>(0.8f), 1e-12) << age;
    EXPECT_NEAR(s.command().velocity.yaw_rate_radps, scale * static_cast<double>(0.3f), 1e-12) << age;
  }
  s.Update(100.51, 0.0, in);
  EXPECT_EQ(s.state(), TeleopState::kTimedOut);
  EXPECT_EQ(s.command().velocity.vx_mps, 0.0);
  // A fresh frame resumes.
  s.Update(100.6, 0.0, Frame(2, 100.6, 0.5f));
  EXPECT_EQ(s.state(), TeleopState::kActive);
  EXPECT_DOUBLE_EQ(s.command().velocity.vx_mps, 0.5);
  ASSERT_EQ(s.trips(), 2u);
  EXPECT_EQ(s.trip(0).kind, TripKind::kTeleopLate);
  EXPECT_EQ(s.trip(1).kind, TripKind::kTeleopTimeout);
}

TEST(TeleopSafety, VelocitiesAreClampedToTheLimitsAndNonFiniteReadsZero) {
  TeleopSafety s;
  TeleopInput in = Frame(1, 0.0, 5.0f);
  in.frame.vy_mps = -9.0f;
  in.frame.yaw_rate_radps = std::numeric_limits<float>::quiet_NaN();
  s.Update(0.0, 0.0, in);
  EXPECT_EQ(s.command().velocity.vx_mps, 1.0);
  EXPECT_EQ(s.command().velocity.vy_mps, -0.5);
  EXPECT_EQ(s.command().velocity.yaw_rate_radps, 0.0);
}

TEST(TeleopSafety, ReleasedDeadmanStops) {
  TeleopSafety s;
  s.Update(0.0, 0.0, Frame(1, 0.0, 0.6f));
  s.Update(0.03, 0.03, Frame(2, 0.03, 0.6f, 0));
  EXPECT_EQ(s.state(), TeleopState::kStopped);
  EXPECT_EQ(s.command().velocity.vx_mps, 0.0);
  ASSERT_EQ(s.trips(), 1u);
  EXPECT_EQ(s.trip(0).kind, TripKind::kDeadmanReleased);
  EXPECT_EQ(s.trip(0).t_s, 0.03);
}

TEST(TeleopSafety, EstopLatchesUntilAResetWithTheDeadmanReleased) {
  TeleopSafety s;
  s.Update(0.0, 0.0, Frame(1, 0.0, 0.6f, kFlagDeadman | kFlagEstop));
  EXPECT_EQ(s.state(), TeleopState::kEstop);
  EXPECT_TRUE(s.estop_latched());
  // E-stop released, deadman held: still latched.
  s.Update(0.03, 0.0, Frame(2, 0.03, 0.6f, kFlagDeadman));
  EXPECT_EQ(s.state(), TeleopState::kEstop);
  EXPECT_EQ(s.command().velocity.vx_mps, 0.0);
  // A reset with the deadman held is refused: a reset never starts motion.
  s.Update(0.06, 0.0, Frame(3, 0.06, 0.6f, kFlagDeadman | kFlagReset));
  EXPECT_TRUE(s.estop_latched());
  // The operator going away does not clear it either.
  s.Update(0.09, 0.0, TeleopInput{});
  EXPECT_EQ(s.state(), TeleopState::kEstop);
  // Reset, deadman released: cleared, and the robot stays stopped until the deadman is pressed.
  s.Update(0.12, 0.0, Frame(4, 0.12, 0.6f, kFlagReset));
  EXPECT_FALSE(s.estop_latched());
  EXPECT_EQ(s.state(), TeleopState::kStopped);
  EXPECT_EQ(s.command().velocity.vx_mps, 0.0);
  s.Update(0.15, 0.0, Frame(5, 0.15, 0.6f));
  EXPECT_EQ(s.state(), TeleopState::kActive);
  EXPECT_DOUBLE_EQ(s.command().velocity.vx_mps, static_cast<double>(0.6f));
}

TEST(TeleopSafety, RequestsAreEdgesAndOnlyWhileActive) {
  TeleopSafety s;
  TeleopInput in = Frame(1, 0.0, 0.0f);
  in.frame.gait = 1 + static_cast<std::uint8_t>(GaitType::kTrot);
  EXPECT_TRUE(s.Update(0.0, 0.0, in).gait.requested);
  EXPECT_EQ(s.command().gait.gait, GaitType::kTrot);
  EXPECT_FALSE(s.Update(0.01, 0.0, in).gait.requested);   // the same frame again
  in.frame.sequence = 2;
  EXPECT_FALSE(s.Update(0.02, 0.0, in).gait.requested);   // a new frame, the same gait
  in.frame.sequence = 3;
  in.frame.gait = 1 + static_cast<std::uint8_t>(GaitType::kWalk);
  in.frame.flags = 0;                                      // deadman released: no request
  EXPECT_FALSE(s.Update(0.03, 0.0, in).gait.requested);
  in.frame.sequence = 4;
  in.frame.flags = kFlagDeadman;
  in.frame.mode = 1 + static_cast<std::uint8_t>(LocomotionMode::kDynamic);
  const ControlCommand& c = s.Update(0.04, 0.0, in);
  EXPECT_TRUE(c.gait.requested);
  EXPECT_EQ(c.gait.gait, GaitType::kWalk);
  EXPECT_TRUE(c.mode.requested);
  EXPECT_EQ(c.mode.mode, LocomotionMode::kDynamic);
  EXPECT_EQ(s.requests(), 3u);
}

// The frame names a gait and no times: a request carries the configured ones. A request with
// zero times (what it carried before) made the gait schedule throw mid-run in `serve`, the
// cause of the disabled end-to-end tests' "A twice: stand, then walk".
TEST(TeleopSafety, GaitRequestsCarryTheConfiguredTimes) {
  TeleopSafety s(TeleopLimits{}, TeleopGaitTiming{0.3, 0.2});
  TeleopInput in = Frame(1, 0.0, 0.0f);
  in.frame.gait = 1 + static_cast<std::uint8_t>(GaitType::kWalk);
  const ControlCommand& c = s.Update(0.0, 0.0, in);
  ASSERT_TRUE(c.gait.requested);
  EXPECT_EQ(c.gait.stance_s, 0.3);
  EXPECT_EQ(c.gait.swing_s, 0.2);
  const TeleopGaitTiming defaults;
  EXPECT_GT(defaults.stance_s, 0.0);
  EXPECT_GT(defaults.swing_s, 0.0);
}

TEST(TeleopSafety, OperatorLostIsATripAndStops) {
  TeleopSafety s;
  s.Update(0.0, 0.0, Frame(1, 0.0, 0.6f));
  s.Update(0.01, 1.5, TeleopInput{});
  EXPECT_EQ(s.state(), TeleopState::kNoClient);
  EXPECT_EQ(s.command().velocity.vx_mps, 0.0);
  ASSERT_EQ(s.trips(), 1u);
  EXPECT_EQ(s.trip(0).kind, TripKind::kOperatorLost);
  EXPECT_EQ(s.trip(0).t_s, 1.5);
}

}  // namespace
}  // namespace alphred::teleop

// The key map and the gamepad mapping of docs/teleop.md, against the documented values.
#include "teleop/operator_input.h"

#include <gtest/gtest.h>

namespace alphred::teleop {
namespace {

TEST(OperatorInput, KeyMap) {
  const TeleopLimits L;
  OperatorInput in;
  for (char c : {'w', 'w', 'w'}) EXPECT_TRUE(ApplyKey(&in, c, L));
  EXPECT_DOUBLE_EQ(in.vx_mps, 0.3);
  ApplyKey(&in, 's', L);
  EXPECT_DOUBLE_EQ(in.vx_mps, 0.2);
  ApplyKey(&in, 'a', L);
  EXPECT_DOUBLE_EQ(in.vy_mps, 0.1);
  ApplyKey(&in, 'e', L);
  EXPECT_DOUBLE_EQ(in.yaw_rate_radps, -0.1);
  for (int i = 0; i < 30; ++i) ApplyKey(&in, 'w', L);
  EXPECT_DOUBLE_EQ(in.vx_mps, L.vx_max_mps);   // held at the limit
  ApplyArrow(&in, Arrow::kLeft, L);
  EXPECT_DOUBLE_EQ(in.yaw_rate_radps, 0.0);
  ApplyKey(&in, ' ', L);
  EXPECT_EQ(in.vx_mps, 0.0);
  EXPECT_EQ(in.vy_mps, 0.0);
  EXPECT_FALSE(in.deadman);
  ApplyKey(&in, 'k', L);
  EXPECT_TRUE(in.deadman);
  EXPECT_EQ(in.Frame().flags, kFlagDeadman);
  ApplyKey(&in, 'g', L);
  EXPECT_EQ(in.gait, 1);   // stand
  ApplyKey(&in, 'g', L);
  EXPECT_STREQ(GaitByteName(in.gait), "walk");
  ApplyKey(&in, 'x', L);   // e-stop drops the deadman and cannot be re-armed until reset
  EXPECT_EQ(in.Frame().flags, kFlagEstop);
  ApplyKey(&in, 'k', L);
  EXPECT_FALSE(in.deadman);
  ApplyKey(&in, 'r', L);
  for (int i = 0; i < kResetFrames; ++i) EXPECT_EQ(in.Frame().flags, kFlagReset) << i;
  EXPECT_EQ(in.Frame().flags, 0);
  EXPECT_FALSE(ApplyKey(&in, 'z', L));
  EXPECT_FALSE(in.quit);
  ApplyKey(&in, 3, L);
  EXPECT_TRUE(in.quit);
}

TEST(OperatorInput, GamepadMapping) {
  const TeleopLimits L;
  const GamepadMap map;
  OperatorInput in;
  auto ev = [&](std::uint8_t type, std::uint8_t number, std::int16_t value) {
    JsEvent e;
    e.type = type;
    e.number = number;
    e.value = value;
    ApplyJsEvent(&in, e, map, L);
  };
  ev(kJsAxis, 1, -32767);   // full forward
  EXPECT_DOUBLE_EQ(in.vx_mps, L.vx_max_mps);
  ev(kJsAxis, 1, -16384);   // half: (16384/32767 - 0.1) / 0.9
  EXPECT_NEAR(in.vx_mps, (16384.0 / 32767.0 - 0.1) / 0.9, 1e-12);
  ev(kJsAxis, 1, 3000);     // inside the deadzone
  EXPECT_EQ(in.vx_mps, 0.0);
  ev(kJsAxis, 0, 32767);    // stick right: -y
  EXPECT_DOUBLE_EQ(in.vy_mps, -L.vy_max_mps);
  ev(kJsAxis, 3, -32768);   // right stick full left: turn left, clamped at full scale
  EXPECT_DOUBLE_EQ(in.yaw_rate_radps, L.yaw_rate_max_radps);
  ev(kJsButton | kJsInit, 0, 1);   // an initial state is not a press
  EXPECT_EQ(in.gait, 0);
  ev(kJsButton, 4, 1);
  EXPECT_TRUE(in.deadman);
  ev(kJsButton, 0, 1);
  ev(kJsButton, 0, 0);
  EXPECT_EQ(in.gait, 1);
  ev(kJsButton, 4, 0);
  EXPECT_FALSE(in.deadman);
  ev(kJsButton, 1, 1);   // B: e-stop
  EXPECT_TRUE(in.estop);
  ev(kJsButton, 4, 1);   // the deadman does not arm during an e-stop
  EXPECT_FALSE(in.deadman);
  ev(kJsButton, 7, 1);   // Start: reset
  EXPECT_FALSE(in.estop);
  EXPECT_EQ(in.reset_frames, kResetFrames);
}

}  // namespace
}  // namespace alphred::teleop

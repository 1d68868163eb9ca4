// What the operator asks for, and how the keyboard and the gamepad change it (docs/teleop.md
// "Key map", "Gamepad mapping"). Pure functions of the input, so that both maps are tested
// without a terminal or a device.
#pragma once

#include <cstdint>

#include "teleop/teleop_frame.h"
#include "teleop/teleop_safety.h"

namespace alphred::teleop {

struct OperatorInput {
  double vx_mps = 0, vy_mps = 0, yaw_rate_radps = 0;
  bool deadman = false;
  bool estop = false;
  int reset_frames = 0;       // frames still to send with the reset bit
  std::uint8_t gait = 0;      // frame byte: 0 none, 1 + GaitType
  std::uint8_t mode = 0;      // 0 none, 1 + LocomotionMode
  std::uint8_t planner = 0;   // PlannerChoice
  bool quit = false;

  // The frame to send next (sequence and client time set by the caller); consumes one reset frame.
  TeleopFrame Frame();
};

// Keyboard steps (docs/teleop.md).
inline constexpr double kKeyVelocityStepMps = 0.1;
inline constexpr double kKeyYawStepRadps = 0.1;
inline constexpr int kResetFrames = 10;   // 0.25 s of reset frames at 40 Hz

// Keys as the terminal delivers them: one byte, or an arrow (escape sequences decoded by the caller).
enum class Arrow : std::uint8_t { kNone, kUp, kDown, kLeft, kRight };
// Applies one key; returns false for a key with no meaning. Velocities stay within limits.
bool ApplyKey(OperatorInput* in, char key, const TeleopLimits& limits);
bool ApplyArrow(OperatorInput* in, Arrow arrow, const TeleopLimits& limits);

// The Linux joystick API's event (linux/joystick.h struct js_event), read as raw bytes.
struct JsEvent {
  std::uint32_t time_ms = 0;
  std::int16_t value = 0;
  std::uint8_t type = 0;     // 0x01 button, 0x02 axis, | 0x80 the initial state
  std::uint8_t number = 0;
};
inline constexpr std::uint8_t kJsButton = 0x01, kJsAxis = 0x02, kJsInit = 0x80;

// Gamepad mapping (an Xbox-layout pad on the xpad driver; docs/teleop.md).
struct GamepadMap {
  int axis_vx = 1;              // left stick up/down (up is negative on Linux)
  int axis_vy = 0;              // left stick left/right
  int axis_yaw = 3;             // right stick left/right
  int button_deadman = 4;       // left shoulder (LB): held = deadman
  int button_gait = 0;          // A: next gait
  int button_estop = 1;         // B: e-stop
  int button_mode = 3;          // Y: next mode
  int button_planner = 6;       // Back: next planner
  int button_reset = 7;         // Start: reset a latched e-stop
  double deadzone = 0.1;        // of full scale
};
// Applies one event; the sticks give the full limits at full deflection.
void ApplyJsEvent(OperatorInput* in, const JsEvent& e, const GamepadMap& map, const TeleopLimits& limits);

// For the status line.
const char* GaitByteName(std::uint8_t gait);
const char* ModeByteName(std::uint8_t mode);
const char* PlannerByteName(std::uint8_t planner);

}  // namespace alphred::teleop

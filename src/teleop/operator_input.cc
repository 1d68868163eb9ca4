#include "teleop/operator_input.h"

#include <algorithm>
#include <cmath>

namespace alphred::teleop {
namespace {

void Step(double* v, double dv, double limit) {
  *v = std::clamp(std::round((*v + dv) * 1000.0) / 1000.0, -limit, limit);
}

// 0 (none) -> 1 -> ... -> max -> 1: the next request value.
std::uint8_t Next(std::uint8_t v, std::uint8_t max) { return static_cast<std::uint8_t>(v >= max ? 1 : v + 1); }

double Axis(std::int16_t value, double deadzone) {
  const double a = std::max(-1.0, static_cast<double>(value) / 32767.0);
  if (std::abs(a) < deadzone) return 0.0;
  return (a - std::copysign(deadzone, a)) / (1.0 - deadzone);   // continuous at the deadzone's edge
}

void Estop(OperatorInput* in) {
  in->estop = true;
  in->deadman = false;
}

void Reset(OperatorInput* in) {
  in->estop = false;
  in->deadman = false;
  in->reset_frames = kResetFrames;
}

}  // namespace

TeleopFrame OperatorInput::Frame() {
  TeleopFrame f;
  f.vx_mps = static_cast<float>(vx_mps);
  f.vy_mps = static_cast<float>(vy_mps);
  f.yaw_rate_radps = static_cast<float>(yaw_rate_radps);
  f.gait = gait;
  f.mode = mode;
  f.planner = planner;
  f.flags = static_cast<std::uint8_t>((deadman ? kFlagDeadman : 0) | (estop ? kFlagEstop : 0) | (reset_frames > 0 ? kFlagReset : 0));
  if (reset_frames > 0) --reset_frames;
  return f;
}

bool ApplyKey(OperatorInput* in, char key, const TeleopLimits& L) {
  switch (key) {
    case 'w': Step(&in->vx_mps, kKeyVelocityStepMps, L.vx_max_mps); return true;
    case 's': Step(&in->vx_mps, -kKeyVelocityStepMps, L.vx_max_mps); return true;
    case 'a': Step(&in->vy_mps, kKeyVelocityStepMps, L.vy_max_mps); return true;
    case 'd': Step(&in->vy_mps, -kKeyVelocityStepMps, L.vy_max_mps); return true;
    case 'q': Step(&in->yaw_rate_radps, kKeyYawStepRadps, L.yaw_rate_max_radps); return true;
    case 'e': Step(&in->yaw_rate_radps, -kKeyYawStepRadps, L.yaw_rate_max_radps); return true;
    case ' ': in->vx_mps = in->vy_mps = in->yaw_rate_radps = 0.0; return true;
    case 'k': in->deadman = !in->deadman && !in->estop; return true;
    case 'g': in->gait = Next(in->gait, kMaxGaitByte); return true;
    case 'm': in->mode = Next(in->mode, kMaxModeByte); return true;
    case 'p': in->planner = Next(in->planner, kMaxPlannerByte); return true;
    case 'x': Estop(in); return true;
    case 'r': Reset(in); return true;
    case 3:   // Ctrl-C (the terminal is raw: no SIGINT)
    case 4:   // Ctrl-D
      in->deadman = false;
      in->quit = true;
      return true;
    default: return false;
  }
}

bool ApplyArrow(OperatorInput* in, Arrow arrow, const TeleopLimits& L) {
  switch (arrow) {
    case Arrow::kUp: return ApplyKey(in, 'w', L);
    case Arrow::kDown: return ApplyKey(in, 's', L);
    case Arrow::kLeft: return ApplyKey(in, 'q', L);
    case Arrow::kRight: return ApplyKey(in, 'e', L);
    case Arrow::kNone: return false;
  }
  return false;
}

void ApplyJsEvent(OperatorInput* in, const JsEvent& e, const GamepadMap& map, const TeleopLimits& L) {
  const bool init = e.type & kJsInit;
  const std::uint8_t type = e.type & static_cast<std::uint8_t>(~kJsInit);
  if (type == kJsAxis) {
    const double a = Axis(e.value, map.deadzone);
    if (e.number == map.axis_vx) in->vx_mps = -a * L.vx_max_mps;           // stick up: forward
    else if (e.number == map.axis_vy) in->vy_mps = -a * L.vy_max_mps;      // stick left: +y (left)
    else if (e.number == map.axis_yaw) in->yaw_rate_radps = -a * L.yaw_rate_max_radps;   // left: turn left
    return;
  }
  if (type != kJsButton) return;
  const bool pressed = e.value != 0;
  if (e.number == map.button_deadman) {
    in->deadman = pressed && !in->estop;
    return;
  }
  if (init || !pressed) return;   // the other buttons act on a press, not on the initial state
  if (e.number == map.button_gait) in->gait = Next(in->gait, kMaxGaitByte);
  else if (e.number == map.button_mode) in->mode = Next(in->mode, kMaxModeByte);
  else if (e.number == map.button_planner) in->planner = Next(in->planner, kMaxPlannerByte);
  else if (e.number == map.button_estop) Estop(in);
  else if (e.number == map.button_reset) Reset(in);
}

const char* GaitByteName(std::uint8_t gait) {
  static const char* kNames[] = {"-", "stand", "walk", "trot", "pace", "bound", "amble", "pronk", "flying_trot"};
  return gait <= kMaxGaitByte ? kNames[gait] : "?";
}
const char* ModeByteName(std::uint8_t mode) {
  static const char* kNames[] = {"-", "omni", "dynamic", "caster", "tripod", "biped", "pronk"};
  return mode <= kMaxModeByte ? kNames[mode] : "?";
}
const char* PlannerByteName(std::uint8_t planner) {
  static const char* kNames[] = {"-", "straight_line", "zmp_qp", "nlp"};
  return planner <= kMaxPlannerByte ? kNames[planner] : "?";
}

}  // namespace alphred::teleop

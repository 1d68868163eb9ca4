// TeleopSafety: the operator's frames turned into the command the stack may follow, with the
// rules of issue 14 item 4 for teleop (docs/teleop.md "Safety rules"):
//   - velocities are clamped to TeleopLimits (documented), a non-finite one reads as zero;
//   - a frame older than 3 periods (75 ms at 40 Hz) ramps the velocity linearly to zero,
//     reaching zero when it is stop_after_s (0.5 s) old: kRamping;
//   - no frame for 0.5 s: kTimedOut, zero velocity; deadman released: kStopped, zero;
//   - no operator connected (or connected, nothing received): kNoClient, zero;
//   - e-stop latches kEstop (zero velocity; the HAL damps, serve) until a frame with the reset
//     bit, the e-stop bit clear and the deadman released: a reset never starts motion by
//     itself, the operator presses the deadman again. The latch outlives the connection.
//   - mode / gait / task requests are edges: emitted on the first new frame that carries a
//     value different from the previous one, and only while kActive. The frame names a gait,
//     not its timing: a gait request runs at TeleopGaitTiming (the scenario's `gait:` times,
//     as a bare gait name in the scenario's `commands:` does).
// Every change of state into a stopping state is a trip, kept in a fixed-capacity record.
// Update allocates nothing.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "control/control_command.h"
#include "teleop/teleop_frame.h"

namespace alphred::teleop {

// Documented limits (docs/teleop.md): what the stack's trot follows on ALPHRED-2.
struct TeleopLimits {
  double vx_max_mps = 1.0;
  double vy_max_mps = 0.5;
  double yaw_rate_max_radps = 1.0;
  double period_s = 1.0 / 40.0;   // D 2.3: the teleop loop runs at 40 Hz
  int late_periods = 3;           // older than this many periods: ramp to zero
  double stop_after_s = 0.5;      // older than this: stop
  double late_s() const { return late_periods * period_s; }
  bool InRange(float vx, float vy, float yaw) const {
    return std::abs(vx) <= vx_max_mps && std::abs(vy) <= vy_max_mps && std::abs(yaw) <= yaw_rate_max_radps;
  }
};

// The stance and swing times a teleop gait request runs at (the frame carries none). Both
// must be > 0: a gait schedule with a zero time is refused, and the request would end the run.
struct TeleopGaitTiming {
  double stance_s = 0.25;
  double swing_s = 0.25;
};

// What the server hands the robot side (a seqlock message).
struct TeleopInput {
  TeleopFrame frame;
  double rx_s = 0.0;             // monotonic wall time the frame arrived
  std::uint32_t connection = 0;  // 0: nobody connected; else the connection's number (1, 2, ...)
  bool has_frame = false;        // a valid frame arrived on this connection
};

enum class TripKind : std::uint8_t { kTeleopLate, kTeleopTimeout, kDeadmanReleased, kEstop, kEstopReset, kOperatorLost };
const char* ToString(TripKind k);

struct SafetyTrip {
  double t_s = 0.0;   // the stack's time when it tripped
  TripKind kind = TripKind::kTeleopLate;
  TeleopState from = TeleopState::kNoClient;
};

class TeleopSafety {
 public:
  static constexpr std::size_t kMaxTrips = 1024;
  explicit TeleopSafety(const TeleopLimits& limits = {}, const TeleopGaitTiming& gait_timing = {})
      : limits_(limits), gait_timing_(gait_timing) {}

  // now_s: monotonic wall time (frame ages); t_s: the stack's time (for the trip record).
  const ControlCommand& Update(double now_s, double t_s, const TeleopInput& in);

  TeleopState state() const { return state_; }
  bool estop_latched() const { return estop_; }
  const ControlCommand& command() const { return command_; }
  const TeleopLimits& limits() const { return limits_; }
  std::uint8_t last_gait() const { return last_gait_; }
  std::uint8_t last_mode() const { return last_mode_; }
  std::uint8_t last_planner() const { return last_planner_; }
  // Trips in order; trips() counts all, the first kMaxTrips are kept.
  std::size_t trips() const { return trip_count_; }
  const SafetyTrip& trip(std::size_t i) const { return trips_[i]; }
  std::size_t requests() const { return requests_; }   // mode / gait / task edges emitted

 private:
  void Trip(double t_s, TripKind kind);

  TeleopLimits limits_;
  TeleopGaitTiming gait_timing_;
  TeleopState state_ = TeleopState::kNoClient;
  bool estop_ = false;
  std::uint32_t last_connection_ = 0, last_sequence_ = 0;
  bool seen_frame_ = false;
  std::uint8_t last_gait_ = 0, last_mode_ = 0, last_task_ = 0, last_planner_ = 0;
  ControlCommand command_;
  std::array<SafetyTrip, kMaxTrips> trips_{};
  std::size_t trip_count_ = 0;
  std::size_t requests_ = 0;
};

}  // namespace alphred::teleop

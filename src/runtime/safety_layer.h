// SafetyLayer: the HAL-side safety of issue 14 item 4, a hal::RobotInterface in front of the
// real one (MuJoCo or the robot), so that it acts on whatever reaches the motors, whatever
// the layers above do. Nominally it passes every call through unchanged. It damps the motors
// (kp = 0, kd = damping_kd, q_des = the measured q, no feed-forward: the joints resist motion
// and the robot settles under gravity) when:
//   - the operator's e-stop is latched (EngageEstop; released by the teleop reset);
//   - no new joint command arrived for command_timeout_s (a stalled or dead controller);
//   - a command holds a non-finite value (the command is never passed on);
//   - the estimated |roll| or |pitch| exceeds max_tilt_rad (the robot is falling over).
// The last three latch for the rest of the run. Each trip is counted, timed (HAL time) and
// named. Write and Step allocate nothing.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "estimate/body_state.h"
#include "hal/robot_interface.h"

namespace alphred {

struct SafetyLayerConfig {
  double command_timeout_s = 0.05;   // tens of ms: 35 controller periods at 700 Hz, 12 MPC periods at 250 Hz
  double max_tilt_rad = 0.8;         // ~46 deg: well past any gait's attitude (max |roll| 0.04 rad in mpc_trot)
  double damping_kd = 2.0;           // per motor, N m s / rad
};

enum class HalTripKind : std::uint8_t { kEstop, kCommandTimeout, kNonFiniteCommand, kTilt };
const char* ToString(HalTripKind k);

struct HalTrip {
  double t_s = 0.0;
  HalTripKind kind = HalTripKind::kEstop;
};

class SafetyLayer final : public hal::RobotInterface {
 public:
  static constexpr std::size_t kMaxTrips = 256;
  SafetyLayer(hal::RobotInterface& inner, const SafetyLayerConfig& config) : inner_(inner), config_(config) {}

  // The estimate the tilt trip watches (nullptr: none).
  void WatchAttitude(const BodyState* estimate) { estimate_ = estimate; }
  // Latches / releases the operator's e-stop (teleop's latch, TeleopSafety::estop_latched()).
  void EngageEstop(bool latched);

  double tick_s() const override { return inner_.tick_s(); }
  const hal::SensorFrame& sensors() const override { return inner_.sensors(); }
  void Write(const hal::JointCommand& command) override;
  void Step() override;
  const hal::GroundTruth* ground_truth() const override { return inner_.ground_truth(); }
  const JointVector& applied_torque_nm() const override { return inner_.applied_torque_nm(); }
  int rejected_commands() const override { return inner_.rejected_commands() + non_finite_; }
  const hal::DepthImage* depth_image() const override { return inner_.depth_image(); }

  bool damping() const { return estop_ || latched_; }
  std::size_t trips() const { return trip_count_; }
  const HalTrip& trip(std::size_t i) const { return trips_[i]; }
  const SafetyLayerConfig& config() const { return config_; }

 private:
  void Trip(HalTripKind kind);
  void WriteDamping();

  hal::RobotInterface& inner_;
  SafetyLayerConfig config_;
  const BodyState* estimate_ = nullptr;
  bool estop_ = false, latched_ = false;
  bool any_command_ = false;
  double last_command_s_ = 0.0;
  int non_finite_ = 0;
  hal::JointCommand damping_;
  std::array<HalTrip, kMaxTrips> trips_{};
  std::size_t trip_count_ = 0;
};

}  // namespace alphred

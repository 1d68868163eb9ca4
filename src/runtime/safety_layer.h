// SafetyLayer: the HAL-side safety of issue 14 item 4, a hal::RobotInterface in front of the
// real one (MuJoCo or the robot), so that it acts on whatever reaches the motors, whatever
// the layers above do. Nominally it passes every call through unchanged. It trips when:
//   - the operator's e-stop is latched (EngageEstop; released by the teleop reset);
//   - a loop's heartbeat (runtime/heartbeat.h) is stale: the estimator's or the controller's
//     counter unchanged, or an MPC request unanswered, for longer than that loop's timeout;
//   - the estimate is stale: its sensor frame older than estimate_age_s (a delayed stream);
//   - no new joint command arrived for command_timeout_s (a stalled or dead controller);
//   - a command holds a non-finite value (the command is never passed on);
//   - the estimated |roll| or |pitch| exceeds max_tilt_rad (the robot is falling over).
// Every check runs each HAL tick (1 ms), so the motors damp within one tick of a timeout.
// Damping: kp = 0, kd = damping_kd, q_des = the measured q, no feed-forward: the joints resist
// motion and the robot settles under gravity. The e-stop damps until released. Every other
// trip latches for the rest of the run (until Reset()): damping for damping_s, then with
// safe_sit a safe sit: position targets moving from the measured q to the sit pose (the
// belly on its casters, runtime/safe_sit.h) along a smoothstep no faster than
// sit_speed_radps, on soft gains (sit_kp, damping_kd), so the damping limits every motion;
// then the sit pose is held. Each trip is counted, timed (HAL time) and named. Write and Step
// allocate nothing.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "estimate/body_state.h"
#include "hal/robot_interface.h"
#include "runtime/heartbeat.h"

namespace alphred {

struct SafetyLayerConfig {
  double command_timeout_s = 0.05;   // tens of ms: 35 controller periods at 700 Hz, 12 MPC periods at 250 Hz
  double max_tilt_rad = 0.8;         // ~46 deg: well past any gait's attitude (max |roll| 0.04 rad in mpc_trot)
  double damping_kd = 2.0;           // per motor, N m s / rad
  // Heartbeat timeouts (docs/runtime.md "Heartbeats"): 8 estimator periods at 400 Hz (the
  // issue's 20 ms; the heartbeat is the loop's, one beat per estimate published, so a gap in
  // the sensor stream is the estimate's age below, not a dead estimator), 20 controller periods
  // at 1 kHz (14 at 700 Hz), 10 MPC periods at 250 Hz; the estimate's age: 20 ms latency + a
  // period pass.
  double estimator_timeout_s = 0.02;
  double estimate_age_s = 0.05;
  double controller_timeout_s = 0.02;
  double mpc_timeout_s = 0.04;
  // After a latched trip: damping this long (the motion dies down), then the safe sit.
  bool safe_sit = false;             // needs sit_q_rad (Simulation sets both from the robot model)
  JointVector sit_q_rad = JointVector::Zero();
  double damping_s = 0.3;
  double sit_speed_radps = 0.5;      // the targets' peak speed (smoothstep: 1.5 x the mean)
  double sit_min_s = 1.0;            // never faster than this
  double sit_kp = 40.0;              // per motor, N m / rad: soft, the damping stand's
};

enum class HalTripKind : std::uint8_t {
  kEstop,
  kCommandTimeout,
  kNonFiniteCommand,
  kTilt,
  kEstimatorHeartbeat,
  kControllerHeartbeat,
  kMpcHeartbeat,
  kEstimateStale,
};
const char* ToString(HalTripKind k);

struct HalTrip {
  double t_s = 0.0;
  HalTripKind kind = HalTripKind::kEstop;
};

// What the layer is doing to the motors.
enum class HalSafetyState : std::uint8_t { kNominal, kEstop, kDamping, kSitting, kSat };
const char* ToString(HalSafetyState s);

class SafetyLayer final : public hal::RobotInterface {
 public:
  static constexpr std::size_t kMaxTrips = 256;
  SafetyLayer(hal::RobotInterface& inner, const SafetyLayerConfig& config) : inner_(inner), config_(config) {}

  // The estimate the tilt trip watches (nullptr: none).
  void WatchAttitude(const BodyState* estimate) { estimate_ = estimate; }
  // The loops' heartbeats (nullptr: none). Each loop is watched from its first beat on.
  void WatchHeartbeats(const LoopHeartbeats* beats) { beats_ = beats; }
  // Latches / releases the operator's e-stop (teleop's latch, TeleopSafety::estop_latched()).
  void EngageEstop(bool latched);
  // Releases a latched trip (an operator's explicit reset): commands pass through again.
  void Reset();

  double tick_s() const override { return inner_.tick_s(); }
  const hal::SensorFrame& sensors() const override { return inner_.sensors(); }
  void Write(const hal::JointCommand& command) override;
  void Step() override;
  const hal::GroundTruth* ground_truth() const override { return inner_.ground_truth(); }
  const JointVector& applied_torque_nm() const override { return inner_.applied_torque_nm(); }
  int rejected_commands() const override { return inner_.rejected_commands() + non_finite_; }
  const hal::DepthImage* depth_image() const override { return inner_.depth_image(); }

  bool damping() const { return estop_ || latched_; }
  HalSafetyState state() const;
  double latched_since_s() const { return latched_s_; }   // the latching trip's time
  double sit_start_s() const { return sit_start_s_; }     // -1: no sit begun
  // The last command passed to the robot (what the motors execute).
  const hal::JointCommand& last_passed() const { return passed_; }
  std::size_t trips() const { return trip_count_; }
  const HalTrip& trip(std::size_t i) const { return trips_[i]; }
  const SafetyLayerConfig& config() const { return config_; }

 private:
  void Trip(HalTripKind kind);
  void Latch(HalTripKind kind);
  void CheckHeartbeats(double t);
  void WriteSafe();   // damping or the sit, as the state says
  void Pass(const hal::JointCommand& c);

  // One watched counter: its last value and when the HAL saw it change.
  struct Watch {
    std::uint64_t value = 0;
    double changed_s = 0.0;
    bool seen = false;
    bool Stale(std::uint64_t v, double t, double timeout_s);
  };

  hal::RobotInterface& inner_;
  SafetyLayerConfig config_;
  const BodyState* estimate_ = nullptr;
  const LoopHeartbeats* beats_ = nullptr;
  Watch estimator_, controller_;
  bool estop_ = false, latched_ = false;
  double latched_s_ = -1.0, sit_start_s_ = -1.0, sit_duration_s_ = 0.0;
  JointVector sit_from_q_rad_ = JointVector::Zero();
  bool any_command_ = false;
  double last_command_s_ = 0.0;
  int non_finite_ = 0;
  hal::JointCommand safe_, passed_;
  bool good_magnet_on_ = false;                       // the last finite command's, kept by a trip
  std::array<double, kNumLimbs> good_tool_des_rad_{};
  std::array<HalTrip, kMaxTrips> trips_{};
  std::size_t trip_count_ = 0;
};

}  // namespace alphred

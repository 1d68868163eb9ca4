// MujocoRobot: the HAL implemented on a MuJoCo simulation of the robot in its arena.
//
// Each Step() (one HAL tick, 1 ms) applies due disturbances, turns the held command into
// BEAR module torques (motor-level PD at every physics step when asked), limits them by the
// torque-speed line of each module, integrates physics, and produces sensor readings as the
// robot's sensors would: IMU white noise and bias random walk, quantized encoders, foot
// switches that close above the activation force and report after a delay (D 4.3.5), with
// the faults of sim/contact_switch.h when the scenario asks for them, and the GP2Y0A21YK IR
// ranges of the manipulation end-effectors (sim/ir_range_sensor.h). Each module's torque is
// also clamped to the command's max-torque setting (JointCommand::motor_torque_limit_nm).
// Packages (sim/package.h) are free bodies in the arena; the back magnet latches one that
// rests on the back when commanded (a MuJoCo weld switched through mjModel::eq_active).
// Randomness comes from the scenario seed only: runs are reproducible bit for bit.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "hal/depth_camera_config.h"
#include "hal/robot_interface.h"
#include "hal/sensor_config.h"
#include "model/leg_kinematics.h"
#include "model/robot_model.h"
#include "sim/arena.h"
#include "sim/contact_switch.h"
#include "sim/depth_camera.h"
#include "sim/disturbance.h"
#include "sim/plant_variation.h"
#include "sim/ir_range_sensor.h"
#include "sim/package.h"
#include "sim/terrain.h"

namespace alphred::sim {

struct SimConfig {
  std::vector<TerrainItem> terrain;
  GroundConfig ground;
  hal::SensorConfig sensors;
  hal::DepthCameraConfig camera;           // off by default (scenario `camera:` block)
  std::vector<Disturbance> disturbances;   // sorted by t_s
  unsigned seed = 1;
  // Initial pose: the mode's nominal stance at its base height, settled for 0.3 s
  // under a stiff PD hold so the feet carry the weight at t = 0; or lying on the belly
  // casters with the feet on the ground around the body (`lying`).
  ModePoseId start_pose = ModePoseId::kOmni;
  bool start_lying = false;
  bool settle = true;                      // standing starts: settle on the feet first
  Vec3 start_pos_W_m = Vec3::Zero();       // base x, y; z is added to the pose height
  // Unknown to the controller (sim/plant_variation.h): a point mass on the body, and every
  // leg actuator delivering `actuator_strength` times the torque it is commanded.
  PayloadConfig payload;
  double actuator_strength = 1.0;
  std::vector<PackageConfig> packages;     // scenario `packages:`
};

// A package's state in the world (simulation only: scoring and summary.json `packages`).
struct PackageState {
  std::string name;
  Vec3 pos_W_m = Vec3::Zero();
  Quat q_WP = Quat::Identity();
  bool on_back = false;    // latched by the magnet, or touching the body's top from above
  bool upright = false;    // its z axis within kUprightTiltRad of the world's
};
inline constexpr double kUprightTiltRad = 0.1745329251994330;   // 10 degrees

// The start pose cannot stand where the scenario puts it (feet over a terrain edge, terrain
// through the body): a property of the scenario, reported as such.
class StartPoseError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class MujocoRobot final : public hal::RobotInterface {
 public:
  // Loads the robot (params.mjcf_path) in its arena. Throws std::runtime_error / MujocoError.
  MujocoRobot(const RobotModel& params, const SimConfig& config);
  MujocoRobot(RobotModel&&, const SimConfig&) = delete;   // keeps a reference to the model
  ~MujocoRobot() override;
  MujocoRobot(const MujocoRobot&) = delete;
  MujocoRobot& operator=(const MujocoRobot&) = delete;

  double tick_s() const override { return tick_s_; }
  const hal::SensorFrame& sensors() const override { return sensors_; }
  void Write(const hal::JointCommand& command) override;
  void Step() override;
  const hal::GroundTruth* ground_truth() const override { return &truth_; }
  const JointVector& applied_torque_nm() const override { return applied_tau_; }
  int rejected_commands() const override { return rejected_; }
  const hal::DepthImage* depth_image() const override { return depth_.get(); }

  // Why the physics can no longer be trusted — MuJoCo reset a bad state (its auto-reset
  // sends the robot back to the start and time back to 0), time went backwards, the state
  // became non-finite, or the body left the arena — or nullptr while it can. Once set,
  // Step() no longer integrates: the run must end as a simulation failure.
  const char* failure() const { return failure_; }
  // Height of the surface the robot was set down on (PlaceOnTerrain), m: 0 on the plane.
  double start_ground_height_m() const { return start_ground_height_m_; }

  // The packages now, in scenario order (allocates: for the end of a run, not the loop).
  std::vector<PackageState> PackageStates() const;
  // Index of the package the magnet holds, or -1.
  int latched_package() const { return latched_; }
  // The IR sensor of `limb`, or nullptr where it has none (for tests).
  const IrRangeSensor* ir_sensor(int limb) const { return ir_[limb] ? &*ir_[limb] : nullptr; }

  // The foot switch of `limb` (its fault counters), for tests and reports.
  const ContactSwitch& contact_switch(int limb) const { return switches_[limb]; }

  // Module-output torques of the last tick, per limb (hip yaw, hip pitch, knee motor).
  const JointVector& motor_torque_nm() const { return motor_tau_; }
  // Mechanical power sum_j max(tau_j qd_j, 0) of the last tick, W (for cost of transport).
  double positive_power_w() const { return positive_power_w_; }

  // For rendering and the viewer; planning/control never see these.
  const mjModel* model() const { return m_.get(); }
  mjData* data() { return d_.get(); }
  const mjData* data() const { return d_.get(); }

 private:
  void SetInitialState(const SimConfig& config);
  // Height of the arena's surface (plane or terrain) at world (x, y), by a ray from above.
  double GroundHeightAt(double x_W_m, double y_W_m) const;
  // Lifts the start pose onto the terrain under its feet; throws StartPoseError when the
  // feet or the body would not stand on one level surface.
  void PlaceOnTerrain(const LimbArray3& feet_B_m, double base_height_m, bool lying);
  void Settle(const ModePose& pose, const LegKinematics& kin);
  void ComputeActuation();
  void ApplyDisturbances();
  void ReadSensors();
  void ReadGroundTruth();
  void CheckPhysics();
  void UpdateMagnet();
  // Where package k would sit on the magnet: true when it rests there (within the model's
  // tolerance), upright on the back.
  bool RestsOnBack(int k) const;

  const RobotModel& params_;   // shared, immutable; outlives this
  hal::SensorConfig sensor_config_;
  std::vector<Disturbance> disturbances_;
  std::unique_ptr<mjModel, ModelDeleter> m_;
  std::unique_ptr<mjData, DataDeleter> d_;
  double tick_s_ = 0.001;
  int substeps_ = 1;
  long tick_ = 0;

  // Indices into the MuJoCo model, resolved once by name.
  int body_id_ = -1;
  std::array<int, kNumJoints> qpos_adr_{}, dof_adr_{};
  std::array<int, kNumJoints> actuator_id_{};
  // -1 on a limb without wings.
  std::array<std::array<int, 2>, kNumLimbs> wing_qpos_adr_{{{-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}}};
  std::array<std::array<int, 2>, kNumLimbs> wing_actuator_ = wing_qpos_adr_, wing_geom_ = wing_qpos_adr_,
                                             wing_touch_adr_ = wing_qpos_adr_;
  // The foot switch's force: the foot sphere's touch sensor, plus its wings' where it has them.
  double FootTouchN(int limb) const;
  std::array<int, kNumLimbs> foot_site_{}, foot_geom_{}, touch_adr_{};
  int accel_adr_ = -1, gyro_adr_ = -1;
  // Manipulation tools' servo (-1 on a limb without one) and IR sensors.
  std::array<int, kNumLimbs> tool_actuator_{-1, -1, -1, -1}, tool_qpos_adr_{-1, -1, -1, -1};
  std::array<std::optional<IrRangeSensor>, kNumLimbs> ir_;
  // Packages: config, body, free-joint qpos address, latch weld; the latched one or -1.
  std::vector<PackageConfig> packages_;
  std::vector<int> package_body_, package_qpos_adr_, package_latch_eq_;
  int magnet_site_ = -1, body_geom_ = -1;
  int latched_ = -1;
  std::vector<char> geom_is_body_, geom_is_caster_, geom_is_terrain_;

  hal::JointCommand command_;
  hal::SensorFrame sensors_;
  hal::GroundTruth truth_;
  JointVector applied_tau_ = JointVector::Zero();
  JointVector motor_tau_ = JointVector::Zero();
  double positive_power_w_ = 0.0;
  double actuator_strength_ = 1.0;
  int rejected_ = 0;
  const char* failure_ = nullptr;
  double start_ground_height_m_ = 0.0;
  std::array<int, 3> bad_state_warnings_{};   // mjWARN_BADQPOS, BADQVEL, BADQACC seen so far

  // Sensor models.
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Vec3 gyro_bias_ = Vec3::Zero(), accel_bias_ = Vec3::Zero();
  std::vector<ContactSwitch> switches_;   // one per limb, sized at construction
  std::size_t next_disturbance_ = 0;
  std::size_t active_push_ = SIZE_MAX;
  double push_end_s_ = 0.0;
  // Depth camera (when enabled): its own noise stream, so switching it on leaves the other
  // sensors' readings bit for bit as they were.
  std::unique_ptr<SimDepthCamera> camera_;
  std::unique_ptr<hal::DepthImage> depth_;
  void CaptureDepthIfDue();
};

}  // namespace alphred::sim

// What crosses the hardware interface: sensor readings up, joint commands down.
// Joint-space quantities are ordered limb-major: index 3*i + {0 hip yaw, 1 hip pitch, 2 knee}.
// Torques and gains are at the joints; the HAL maps them through the belt transmission
// (knee motor turns q_hip_pitch + q_knee, D 2) to the BEAR modules and applies their limits.
// The slots of the robot's optional extras (wings, tools, IR sensors, magnet, casters) are fixed-size parts
// of every message; whether the robot has the part is the model's fact (RobotModel::wings(),
// ir_sensors(), casters()): without it a reading keeps its "not fitted" value and a command
// is ignored.
#pragma once

#include <array>
#include <limits>

#include "core/types.h"

namespace alphred::hal {

struct ImuReading {
  Vec3 accel_B_mps2 = Vec3::Zero();   // specific force, body frame (gravity reads +9.81 z at rest)
  Vec3 gyro_B_radps = Vec3::Zero();
};

struct SensorFrame {
  double t_s = 0.0;
  ImuReading imu;
  JointVector q_rad = JointVector::Zero();        // encoders (quantized on a real robot)
  JointVector qd_radps = JointVector::Zero();
  JointVector tau_nm = JointVector::Zero();       // joint torque the actuators applied
  std::array<double, kNumLimbs> wing_rad{};       // foot degree of freedom, 0 stowed (and without wings)
  std::array<bool, kNumLimbs> contact{};          // foot switch (D 4.3.5: ~10 N, delayed)
  // Sharp GP2Y0A21YK range along the pad's normal from its ray origin (IrSensors, D 5.1), as
  // the sensor's voltage converts through its datasheet curve: a new reading every ~38 ms,
  // held in between; within [min_range_m, max_range_m] or -1 (nothing in range, or no sensor
  // on this limb). Closer than the curve's peak (~7 cm) the true distance reads farther
  // (src/sim/ir_range_sensor.h).
  std::array<double, kNumLimbs> ir_range_m{};
  std::array<double, kNumLimbs> tool_rad{};       // manipulation tool servo angle (0 without tools)
  bool magnet_latched = false;                    // the back magnet holds a package
};

// JointCommand::motor_torque_limit_nm's default: finite, above any module's limit.
inline constexpr double kNoTorqueSettingNm = std::numeric_limits<double>::max();

enum class CommandMode {
  kTorque,       // tau = tau_ff
  kPositionPd,   // motor-level PD at the HAL rate: tau_m = kp (theta_d - theta) + kd (thetad_d - thetad) + T^-T tau_ff
};

struct JointCommand {
  CommandMode mode = CommandMode::kTorque;
  JointVector tau_ff_nm = JointVector::Zero();
  JointVector q_des_rad = JointVector::Zero();
  JointVector qd_des_radps = JointVector::Zero();
  JointVector kp_nm_per_rad = JointVector::Zero();     // motor-level gains, per module
  JointVector kd_nms_per_rad = JointVector::Zero();
  std::array<double, kNumLimbs> wing_des_rad{};   // ignored without wings
  // The BEAR's max-torque setting (D 5.2.2 sets it each cycle), per module (hip yaw, hip
  // pitch, knee motor), N m at the module output: the HAL clamps each module's torque to the
  // smaller of this and the module's own torque-speed limit, in both modes (a position command
  // into a box then presses with this torque). Negative acts as 0. The default is no setting
  // beyond the module's own limit.
  JointVector motor_torque_limit_nm = JointVector::Constant(kNoTorqueSettingNm);
  std::array<double, kNumLimbs> tool_des_rad{};   // manipulation tool servo; ignored without tools
  // Hold a package on the back (RobotModel::magnet()): latches when one rests there, releases
  // when false. Ignored without the magnet.
  bool magnet_on = false;
};

// Simulation only: the true state, for ground-truth estimation, logging and scoring. On the
// robot this does not exist; controllers reach it only through the ground-truth estimator.
struct GroundTruth {
  double t_s = 0.0;
  Vec3 p_WB_m = Vec3::Zero();
  Quat q_WB = Quat::Identity();
  Vec3 v_WB_mps = Vec3::Zero();       // world frame
  Vec3 w_B_radps = Vec3::Zero();      // body frame
  LimbArray3 p_WF_m = ZeroLimbArray3();                // foot-sphere centres
  LimbArray3 f_WF_n = ZeroLimbArray3();                // contact force on each foot (from the ground), world frame
  bool body_contact = false;          // the body or a hip touches the ground or terrain
  bool caster_contact = false;        // a caster touches (always false without casters)
};

}  // namespace alphred::hal

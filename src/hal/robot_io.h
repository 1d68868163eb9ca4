// What crosses the hardware interface: sensor readings up, joint commands down.
// Joint-space quantities are ordered limb-major: index 3*i + {0 hip yaw, 1 hip pitch, 2 knee}.
// Torques and gains are at the joints; the HAL maps them through the belt transmission
// (knee motor turns q_hip_pitch + q_knee, D 2) to the BEAR modules and applies their limits.
// The slots of the robot's optional extras (wings, IR sensors, casters) are fixed-size parts
// of every message; whether the robot has the part is the model's fact (RobotModel::wings(),
// ir_sensors(), casters()): without it a reading keeps its "not fitted" value and a command
// is ignored.
#pragma once

#include <array>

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
  // IR range along the tibia from a point 5 cm above the foot centre, through the foot; -1:
  // nothing in range or no IR sensors.
  std::array<double, kNumLimbs> ir_range_m{};
};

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
};

// Simulation only: the true state, for ground-truth estimation, logging and scoring. On the
// robot this does not exist; controllers reach it only through the ground-truth estimator.
struct GroundTruth {
  double t_s = 0.0;
  Vec3 p_WB_m = Vec3::Zero();
  Quat q_WB = Quat::Identity();
  Vec3 v_WB_mps = Vec3::Zero();       // world frame
  Vec3 w_B_radps = Vec3::Zero();      // body frame
  LimbArray3 p_WF_m{};                // foot-sphere centres
  LimbArray3 f_WF_n{};                // contact force on each foot (from the ground), world frame
  bool body_contact = false;          // the body or a hip touches the ground or terrain
  bool caster_contact = false;        // a caster touches (always false without casters)
};

}  // namespace alphred::hal

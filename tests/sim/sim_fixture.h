// What the MuJoCo HAL's tests share: sensors without noise, quantization or contact delay
// (so a reading is the physics' own), and a joint command that holds the current pose on the
// HAL's motor-level PD.
#pragma once

#include "hal/robot_interface.h"
#include "sim/mujoco_robot.h"

namespace alphred::testing {

inline sim::SimConfig QuietSensors() {
  sim::SimConfig c;
  c.sensors.imu_noise = false;
  c.sensors.encoder_quantization = false;
  c.sensors.contact_delay_s = 0.0;
  return c;
}

// Position PD on the measured angles (kp 150 N·m/rad, kd 3 N·m·s/rad).
inline hal::JointCommand HoldPose(const sim::MujocoRobot& robot, bool magnet_on = false) {
  hal::JointCommand c;
  c.mode = hal::CommandMode::kPositionPd;
  c.q_des_rad = robot.sensors().q_rad;
  c.kp_nm_per_rad.setConstant(150.0);
  c.kd_nms_per_rad.setConstant(3.0);
  c.magnet_on = magnet_on;
  return c;
}

}  // namespace alphred::testing

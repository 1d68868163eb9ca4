// The hardware abstraction layer: one interface for the MuJoCo simulation and for the robot.
// Every tick of the motor loop (1 kHz, D 2.3) the caller writes a command and steps.
#pragma once

#include "hal/depth_image.h"
#include "hal/robot_io.h"

namespace alphred::hal {

class RobotInterface {
 public:
  virtual ~RobotInterface() = default;

  // Period of one Step(), seconds (1 ms).
  virtual double tick_s() const = 0;
  // Latest sensor readings (valid until the next Step()).
  virtual const SensorFrame& sensors() const = 0;
  // Command held until the next Write(). Non-finite entries are replaced by a damping
  // command and counted: no non-finite value ever reaches a motor.
  virtual void Write(const JointCommand& command) = 0;
  // Advance one tick: on the robot, wait for the bus cycle; in simulation, integrate physics.
  virtual void Step() = 0;
  // Ground truth where it exists (simulation), else nullptr.
  virtual const GroundTruth* ground_truth() const { return nullptr; }
  // Joint torques actually applied in the last tick (after limits), joint side.
  virtual const JointVector& applied_torque_nm() const = 0;
  // Commands rejected for non-finite values so far.
  virtual int rejected_commands() const = 0;
  // Latest frame of the body-mounted depth camera (valid until the next Step(); a new frame
  // has a larger `sequence`), or nullptr on a robot without one.
  virtual const DepthImage* depth_image() const { return nullptr; }
};

}  // namespace alphred::hal

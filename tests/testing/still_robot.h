// StillRobot: a fake hal::RobotInterface, no simulator behind it, for tests of the stack.
#pragma once

#include <vector>

#include "hal/robot_interface.h"
#include "model/leg_kinematics.h"
#include "model/robot_model.h"

namespace alphred::testing {

// A robot that stands still in a mode's nominal stance: joints at the inverse kinematics of
// the nominal feet, body at the nominal height, level, at rest, every switch closed. It
// records every command written and what time it was written at.
class StillRobot final : public hal::RobotInterface {
 public:
  StillRobot(const RobotModel& params, ModePoseId pose_id) {
    const ModePose& pose = params.mode_pose(pose_id);
    const LegKinematics& kin = params.kinematics();
    for (int i = 0; i < kNumLimbs; ++i) {
      Vec3 q;
      kin.InverseKinematics(i, pose.foot_pos_B_m[i], &q);
      sensors_.q_rad.segment<3>(3 * i) = q;
      sensors_.contact[i] = true;
    }
    sensors_.imu.accel_B_mps2 = Vec3(0, 0, kGravity);
    truth_.p_WB_m = Vec3(0, 0, pose.base_height_m);
    applied_.setZero();
  }
  double tick_s() const override { return 0.001; }
  const hal::SensorFrame& sensors() const override { return sensors_; }
  void Write(const hal::JointCommand& command) override {
    ++writes;
    if (!recording) return;
    commands.push_back(command);
    written_at_s.push_back(sensors_.t_s);
  }
  void Step() override {
    ++ticks_;
    sensors_.t_s = ticks_ * tick_s();
    truth_.t_s = sensors_.t_s;
  }
  const hal::GroundTruth* ground_truth() const override { return &truth_; }
  const JointVector& applied_torque_nm() const override { return applied_; }
  int rejected_commands() const override { return 0; }

  long writes = 0;
  bool recording = true;   // recording allocates: off where allocations are counted
  std::vector<hal::JointCommand> commands;
  std::vector<double> written_at_s;

 private:
  hal::SensorFrame sensors_;
  hal::GroundTruth truth_;
  JointVector applied_;
  long ticks_ = 0;
};

}  // namespace alphred::testing

// The BEAR's max-torque setting in the joint command (JointCommand::motor_torque_limit_nm, the
// setting D 5.2.2 changes every cycle): the MuJoCo HAL clamps each module's torque to it in
// position mode and in torque mode, checked against MuJoCo's own actuator force.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "../testing/default_robot.h"
#include "sim_fixture.h"
#include "../testing/mujoco_fixture.h"
#include "model/robot_model.h"
#include "sim/mujoco_robot.h"
#include "tolerances.h"

namespace alphred::sim {
namespace {

const RobotModel& Params() { return ::alphred::testing::DefaultRobot(); }

double ActuatorForce(const MujocoRobot& robot, const std::string& name) {
  const int a = mj_name2id(robot.model(), mjOBJ_ACTUATOR, name.c_str());
  return robot.data()->actuator_force[a];
}

using ManipTorqueLimitTest = alphred::testing::StrictMujocoTest;

// A position command 1 rad away asks 150 N m of limb 1's hip yaw; the setting caps it.
TEST_F(ManipTorqueLimitTest, PositionModeIsClampedToTheSetting) {
  MujocoRobot robot(Params(), ::alphred::testing::QuietSensors());
  hal::JointCommand c = ::alphred::testing::HoldPose(robot);
  c.q_des_rad[0] += 1.0;    // hip yaw of limb 1: +150 N m asked
  c.q_des_rad[3] -= 1.0;    // hip yaw of limb 2: -150 N m asked
  c.motor_torque_limit_nm[0] = 3.0;   // D 5.2.1's initial clamp torque
  c.motor_torque_limit_nm[3] = 7.5;
  robot.Write(c);
  robot.Step();
  EXPECT_NEAR(ActuatorForce(robot, "limb1_hip_yaw"), 3.0, tol::kTorqueNm);
  EXPECT_NEAR(ActuatorForce(robot, "limb2_hip_yaw"), -7.5, tol::kTorqueNm);
  EXPECT_NEAR(robot.motor_torque_nm()[0], 3.0, tol::kTorqueNm);
}

TEST_F(ManipTorqueLimitTest, TorqueModeIsClampedPerModule) {
  MujocoRobot robot(Params(), ::alphred::testing::QuietSensors());
  hal::JointCommand c;
  c.mode = hal::CommandMode::kTorque;
  // Joint torques whose knee module torque is 20 N m (tau_knee_joint = tau_knee_motor).
  c.tau_ff_nm.segment<3>(6) = Vec3(-20.0, 5.0, 20.0);
  c.motor_torque_limit_nm.segment<3>(6) = Vec3(4.0, 100.0, 2.5);
  robot.Write(c);
  robot.Step();
  const Vec3 tau_m = Params().JointToMotorTorques(Vec3(-20.0, 5.0, 20.0));
  EXPECT_NEAR(ActuatorForce(robot, "limb3_hip_yaw"), -4.0, tol::kTorqueNm);
  EXPECT_NEAR(ActuatorForce(robot, "limb3_hip_pitch"), tau_m[1], tol::kTorqueNm);   // under its setting
  EXPECT_NEAR(ActuatorForce(robot, "limb3_knee"), 2.5, tol::kTorqueNm);
}

// The default is the module's own limit (peak torque at low speed); a negative setting acts as
// 0; a non-finite one rejects the command as any non-finite field does.
TEST_F(ManipTorqueLimitTest, DefaultIsTheActuatorLimitAndBadSettingsAreSafe) {
  MujocoRobot robot(Params(), ::alphred::testing::QuietSensors());
  hal::JointCommand c;
  c.mode = hal::CommandMode::kTorque;
  c.tau_ff_nm[0] = 100.0;
  c.tau_ff_nm[3] = 100.0;
  c.motor_torque_limit_nm[3] = -5.0;
  robot.Write(c);
  robot.Step();
  EXPECT_NEAR(ActuatorForce(robot, "limb1_hip_yaw"), Params().actuator.peak_torque_nm, tol::kTorqueNm);
  EXPECT_NEAR(ActuatorForce(robot, "limb2_hip_yaw"), 0.0, tol::kTorqueNm);
  c.motor_torque_limit_nm[0] = std::numeric_limits<double>::quiet_NaN();
  robot.Write(c);
  robot.Step();
  EXPECT_EQ(robot.rejected_commands(), 1);
  EXPECT_TRUE(robot.applied_torque_nm().allFinite());
}

}  // namespace
}  // namespace alphred::sim

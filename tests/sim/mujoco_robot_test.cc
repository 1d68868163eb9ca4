#include "sim/mujoco_robot.h"

#include <array>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "../testing/default_robot.h"
#include "sim_fixture.h"
#include "../testing/mujoco_fixture.h"
#include "model/leg_kinematics.h"
#include "model/robot_model.h"
#include "sim/arena.h"
#include "tolerances.h"

namespace alphred::sim {
namespace {

using alphred::testing::StrictMujocoTest;

// Loaded once; the robot and estimators keep references to it.
const RobotModel& Params() { return ::alphred::testing::DefaultRobot(); }

// The nominal pose held by the HAL's motor-level PD.
void RunFor(MujocoRobot& robot, const hal::JointCommand& c, double seconds) {
  const long n = std::lround(seconds / robot.tick_s());
  for (long k = 0; k < n; ++k) {
    robot.Write(c);
    robot.Step();
  }
}

using MujocoRobotTest = StrictMujocoTest;

TEST_F(MujocoRobotTest, StandingFeetCarryTheWeight) {
  const RobotModel& p = Params();
  MujocoRobot robot(p, ::alphred::testing::QuietSensors());
  RunFor(robot, ::alphred::testing::HoldPose(robot), 1.0);
  const hal::GroundTruth& x = *robot.ground_truth();
  Vec3 total = Vec3::Zero();
  for (const Vec3& f : x.f_WF_n) total += f;
  // At rest the ground carries the whole weight, upward (closed form m g).
  EXPECT_NEAR(total.z(), p.total_mass_kg * 9.81, tol::kStaticForceFrac * p.total_mass_kg * 9.81);
  EXPECT_NEAR(total.head<2>().norm(), 0.0, tol::kStaticForceFrac * p.total_mass_kg * 9.81);
  for (int i = 0; i < kNumLimbs; ++i) EXPECT_TRUE(robot.sensors().contact[i]) << "limb " << i;
  EXPECT_FALSE(x.body_contact);
}

TEST_F(MujocoRobotTest, ContactSwitchClosesAboveThresholdAfterDelay) {
  const RobotModel& p = Params();
  SimConfig c = ::alphred::testing::QuietSensors();
  c.sensors.contact_delay_s = 0.005;
  c.start_pos_W_m = Vec3(0, 0, 0.05);   // dropped from 5 cm
  c.settle = false;
  MujocoRobot robot(p, c);
  const hal::JointCommand hold = ::alphred::testing::HoldPose(robot);
  long raw_tick = -1, switch_tick = -1;
  for (long k = 0; k < 400 && switch_tick < 0; ++k) {
    robot.Write(hold);
    robot.Step();
    // Reference: MuJoCo's own contact force on limb 1's foot, against the 10 N activation.
    if (raw_tick < 0 && robot.ground_truth()->f_WF_n[0].z() > p.contact_threshold_n) raw_tick = k;
    if (robot.sensors().contact[0]) switch_tick = k;
    if (raw_tick < 0) {
      EXPECT_FALSE(robot.sensors().contact[0]) << "tick " << k;
    }
  }
  ASSERT_GE(raw_tick, 0);
  // The touch sensor and the solver's force can cross 10 N a tick apart; the delay is 5 ticks.
  EXPECT_NEAR(static_cast<double>(switch_tick - raw_tick), 5.0, 1.0);
}

TEST_F(MujocoRobotTest, TouchdownDelayAddsToTheSwitchDelayOnClosing) {
  const RobotModel& p = Params();
  SimConfig c = ::alphred::testing::QuietSensors();
  c.sensors.contact_delay_s = 0.005;
  c.sensors.contact_touchdown_delay_s = 0.010;
  c.start_pos_W_m = Vec3(0, 0, 0.05);   // dropped from 5 cm
  c.settle = false;
  MujocoRobot robot(p, c);
  const hal::JointCommand hold = ::alphred::testing::HoldPose(robot);
  long raw_tick = -1, switch_tick = -1;
  for (long k = 0; k < 400 && switch_tick < 0; ++k) {
    robot.Write(hold);
    robot.Step();
    if (raw_tick < 0 && robot.ground_truth()->f_WF_n[0].z() > p.contact_threshold_n) raw_tick = k;
    if (robot.sensors().contact[0]) switch_tick = k;
  }
  ASSERT_GE(raw_tick, 0);
  ASSERT_GE(switch_tick, 0);
  // 5 ms delay + 10 ms touchdown delay, against MuJoCo's force crossing 10 N (a tick apart).
  EXPECT_NEAR(static_cast<double>(switch_tick - raw_tick), 15.0, 1.0);
}

// The nominal pose with every foot pulled up by `lift_m` in the body frame.
hal::JointCommand Retract(const RobotModel& p, const MujocoRobot& robot, double lift_m) {
  hal::JointCommand c = ::alphred::testing::HoldPose(robot);
  const LegKinematics& kin = p.kinematics();
  const ModePose& pose = p.mode_pose(ModePoseId::kOmni);
  for (int i = 0; i < kNumLimbs; ++i) {
    Vec3 q;
    EXPECT_EQ(kin.InverseKinematics(i, pose.foot_pos_B_m[i] + Vec3(0, 0, lift_m), &q), IkStatus::kOk);
    c.q_des_rad.segment<3>(3 * i) = q;
  }
  return c;
}

TEST_F(MujocoRobotTest, FalseSwitchPulsesOnlyWhileTheFootIsOffTheGround) {
  const RobotModel& p = Params();
  SimConfig c = ::alphred::testing::QuietSensors();
  c.sensors.contact_delay_s = 0.005;
  c.sensors.contact_false_swing_fraction = 1.0;   // every swing
  c.sensors.contact_false_pulse_s = 0.01;
  c.sensors.contact_false_pulse_start_s = {0.01, 0.03};
  MujocoRobot robot(p, c);
  // Standing: no swing, so no pulse, however long.
  RunFor(robot, ::alphred::testing::HoldPose(robot), 1.0);
  for (int i = 0; i < kNumLimbs; ++i) {
    EXPECT_EQ(robot.contact_switch(i).false_pulses(), 0);
    EXPECT_TRUE(robot.sensors().contact[i]);
  }
  // Pull every foot up 12 cm: the feet leave the ground (a swing each) while the body falls
  // the 12 cm back onto them (~150 ms). Each swing gets its pulse, 10-30 ms in, and only
  // while MuJoCo's own contact force on that foot is zero.
  const hal::JointCommand up = Retract(p, robot, 0.12);
  std::array<int, kNumLimbs> pulse_ticks{};
  for (long k = 0; k < 120; ++k) {
    robot.Write(up);
    robot.Step();
    for (int i = 0; i < kNumLimbs; ++i) {
      if (!robot.contact_switch(i).in_false_pulse()) continue;
      ++pulse_ticks[i];
      EXPECT_TRUE(robot.sensors().contact[i]);
      EXPECT_EQ(robot.ground_truth()->f_WF_n[i].norm(), 0.0) << "limb " << i << " tick " << k;
    }
  }
  for (int i = 0; i < kNumLimbs; ++i) {
    // The foot may chatter on the way up (a swing cut short before its pulse starts gets
    // none); the one that lasts gets exactly one.
    EXPECT_GE(robot.contact_switch(i).swings(), 1) << "limb " << i;
    EXPECT_EQ(robot.contact_switch(i).false_pulses(), 1) << "limb " << i;
    EXPECT_EQ(pulse_ticks[i], 10 * robot.contact_switch(i).false_pulses()) << "limb " << i;
  }
}

TEST_F(MujocoRobotTest, ImpulseChangesBodyVelocity) {
  SimConfig c = ::alphred::testing::QuietSensors();
  Disturbance d;
  d.t_s = 0.5;
  d.type = DisturbanceType::kImpulse;
  d.delta_v_W_mps = {0.0, 0.7, 0.0};
  c.disturbances = {d};
  MujocoRobot robot(Params(), c);
  const hal::JointCommand hold = ::alphred::testing::HoldPose(robot);
  RunFor(robot, hold, 0.5 - 0.5 * robot.tick_s());
  const Vec3 before = robot.ground_truth()->v_WB_mps;
  RunFor(robot, hold, robot.tick_s());
  const Vec3 after = robot.ground_truth()->v_WB_mps;
  EXPECT_NEAR(after.y() - before.y(), 0.7, tol::kImpulseMps);
  EXPECT_NEAR(after.x() - before.x(), 0.0, tol::kImpulseMps);
}

TEST_F(MujocoRobotTest, PushAppliesForceForItsDuration) {
  SimConfig c = ::alphred::testing::QuietSensors();
  Disturbance d;
  d.t_s = 0.2;
  d.type = DisturbanceType::kPush;
  d.force_W_n = {0.0, -150.0, 0.0};
  d.duration_s = 0.1;
  c.disturbances = {d};
  MujocoRobot robot(Params(), c);
  const hal::JointCommand hold = ::alphred::testing::HoldPose(robot);
  const int body = mj_name2id(robot.model(), mjOBJ_BODY, "body");
  int ticks_pushed = 0;
  for (int k = 0; k < 500; ++k) {
    robot.Write(hold);
    robot.Step();
    const double fy = robot.data()->xfrc_applied[6 * body + 1];
    if (fy != 0.0) {
      EXPECT_DOUBLE_EQ(fy, -150.0);
      const double t = robot.sensors().t_s;
      EXPECT_GT(t, 0.2 - 1e-9);
      EXPECT_LT(t, 0.3 + 2 * robot.tick_s());
      ++ticks_pushed;
    }
  }
  EXPECT_EQ(ticks_pushed, 100);   // 0.1 s at 1 kHz
}

TEST_F(MujocoRobotTest, TorqueCommandMapsThroughTheBeltAndIsLimited) {
  const RobotModel& p = Params();
  SimConfig c = ::alphred::testing::QuietSensors();
  c.start_pos_W_m = Vec3(0, 0, 1.0);   // in the air: no contact forces
  MujocoRobot robot(p, c);
  hal::JointCommand cmd;
  cmd.mode = hal::CommandMode::kTorque;
  cmd.tau_ff_nm.setZero();
  cmd.tau_ff_nm.segment<3>(0) = Vec3(5.0, 12.0, 4.0);     // within limits
  cmd.tau_ff_nm.segment<3>(3) = Vec3(100.0, 0.0, 0.0);    // hip yaw beyond the peak
  robot.Write(cmd);
  robot.Step();
  // Limb 1: motor torques T^-T tau = (5, 12 - 4, 4); joint torques back through T^T.
  EXPECT_NEAR(robot.motor_torque_nm()[0], 5.0, tol::kTorqueNm);
  EXPECT_NEAR(robot.motor_torque_nm()[1], 8.0, tol::kTorqueNm);
  EXPECT_NEAR(robot.motor_torque_nm()[2], 4.0, tol::kTorqueNm);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(robot.applied_torque_nm()[j], cmd.tau_ff_nm[j], tol::kTorqueNm);
  // MuJoCo's generalized actuator force at the limb's dofs equals T^T tau_motor.
  const mjModel* m = robot.model();
  const int pitch = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "limb1_hip_pitch")];
  const int knee = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "limb1_knee")];
  EXPECT_NEAR(robot.data()->qfrc_actuator[pitch], 12.0, 1e-6);
  EXPECT_NEAR(robot.data()->qfrc_actuator[knee], 4.0, 1e-6);
  // Limb 2's hip yaw saturates at the peak torque (at rest: no speed derating).
  EXPECT_NEAR(robot.motor_torque_nm()[3], p.actuator.peak_torque_nm, tol::kTorqueNm);
}

TEST_F(MujocoRobotTest, MotorLevelPdLaw) {
  const RobotModel& p = Params();
  SimConfig c = ::alphred::testing::QuietSensors();
  c.start_pos_W_m = Vec3(0, 0, 1.0);
  MujocoRobot robot(p, c);
  hal::JointCommand cmd;
  cmd.mode = hal::CommandMode::kPositionPd;
  const JointVector q0 = robot.sensors().q_rad;
  cmd.q_des_rad = q0;
  cmd.q_des_rad.segment<3>(0) += Vec3(0.01, 0.02, -0.03);
  cmd.kp_nm_per_rad.setConstant(100.0);
  cmd.kd_nms_per_rad.setConstant(0.0);
  cmd.tau_ff_nm.segment<3>(0) = Vec3(0.5, 0.25, 0.1);
  robot.Write(cmd);
  robot.Step();
  // At rest: tau_m = kp T (q_des - q) + T^-T tau_ff, with T = [[1,0,0],[0,1,0],[0,1,1]].
  const Vec3 dtheta(0.01, 0.02, 0.02 - 0.03);
  const Vec3 ff(0.5, 0.25 - 0.1, 0.1);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(robot.motor_torque_nm()[j], 100.0 * dtheta[j] + ff[j], 1e-9);
}

TEST_F(MujocoRobotTest, NonFiniteCommandNeverReachesTheMotors) {
  MujocoRobot robot(Params(), ::alphred::testing::QuietSensors());
  hal::JointCommand cmd = ::alphred::testing::HoldPose(robot);
  cmd.tau_ff_nm[4] = std::nan("");
  robot.Write(cmd);
  robot.Step();
  EXPECT_EQ(robot.rejected_commands(), 1);
  EXPECT_TRUE(robot.applied_torque_nm().allFinite());
  for (int a = 0; a < robot.model()->nu; ++a) EXPECT_TRUE(std::isfinite(robot.data()->ctrl[a]));
}

TEST_F(MujocoRobotTest, ImuAtRestReadsGravityAndNoiseHasConfiguredStd) {
  {
    MujocoRobot robot(Params(), ::alphred::testing::QuietSensors());
    RunFor(robot, ::alphred::testing::HoldPose(robot), 3.0);   // the unloaded PD hold sags and settles in ~2 s
    EXPECT_NEAR(robot.sensors().imu.accel_B_mps2.z(), 9.81, 0.05);
    EXPECT_NEAR(robot.sensors().imu.accel_B_mps2.head<2>().norm(), 0.0, 0.05);
    EXPECT_NEAR(robot.sensors().imu.gyro_B_radps.norm(), 0.0, 1e-3);
  }
  SimConfig c = ::alphred::testing::QuietSensors();
  c.sensors.imu_noise = true;
  c.sensors.gyro_bias_walk_radps = 0.0;
  c.sensors.accel_bias_walk_mps2 = 0.0;
  c.start_pos_W_m = Vec3(0, 0, 0.0);
  MujocoRobot robot(Params(), c);
  const hal::JointCommand hold = ::alphred::testing::HoldPose(robot);
  RunFor(robot, hold, 1.0);
  // Gyro noise about the constant bias: the truth is ~0 at rest, so the sample std of the
  // reading minus the true rate is the white-noise std.
  double sum = 0, sum_sq = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    robot.Write(hold);
    robot.Step();
    const double e = robot.sensors().imu.gyro_B_radps.x() - robot.ground_truth()->w_B_radps.x();
    sum += e;
    sum_sq += e * e;
  }
  const double mean = sum / n, std = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_NEAR(std, c.sensors.gyro_noise_radps, tol::kNoiseStdFrac * c.sensors.gyro_noise_radps);
}

TEST_F(MujocoRobotTest, EncodersAreQuantized) {
  SimConfig c = ::alphred::testing::QuietSensors();
  c.sensors.encoder_quantization = true;
  MujocoRobot robot(Params(), c);
  RunFor(robot, ::alphred::testing::HoldPose(robot), 0.2);
  const double res = c.sensors.encoder_resolution_rad;
  const mjModel* m = robot.model();
  const int adr = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "limb2_knee")];
  const double q_true = robot.data()->qpos[adr];
  const double q = robot.sensors().q_rad[5];
  EXPECT_LE(std::abs(q - q_true), res / 2 + 1e-12);
  EXPECT_NEAR(q / res, std::round(q / res), 1e-6);
}

// Without a sensor a limb reads the HAL's "not fitted" -1 (the IR model: manip_ir_test.cc).
TEST_F(MujocoRobotTest, LimbsWithoutAnIrSensorReadMinusOne) {
  MujocoRobot robot(Params(), ::alphred::testing::QuietSensors());
  RunFor(robot, ::alphred::testing::HoldPose(robot), 0.1);
  for (int i = 0; i < kNumLimbs; ++i) {
    if (!Params().ir_sensors()->On(i)) {
      EXPECT_EQ(robot.sensors().ir_range_m[i], -1.0) << i;
    }
  }
}

TEST_F(MujocoRobotTest, StartsLyingOnTheCasters) {
  const RobotModel& p = Params();
  SimConfig c = ::alphred::testing::QuietSensors();
  c.start_lying = true;
  MujocoRobot robot(p, c);
  RunFor(robot, ::alphred::testing::HoldPose(robot), 0.5);
  EXPECT_TRUE(robot.ground_truth()->caster_contact);
  EXPECT_FALSE(robot.ground_truth()->body_contact);
  EXPECT_NEAR(robot.ground_truth()->p_WB_m.z(), p.mode_pose(ModePoseId::kCaster).base_height_m, 0.005);
}

}  // namespace
}  // namespace alphred::sim

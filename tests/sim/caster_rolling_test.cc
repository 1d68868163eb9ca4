// The belly casters roll with the rolling resistance the model documents and swivel freely
// (issue 12 item 1): lying on them with the legs folded up and given a push, the robot
// coasts with the deceleration of F = c_rr m g, a = c_rr g (the closed form of a rolling
// resistance), in the direction it was pushed (a swivelling caster takes no side force), and
// nothing but the casters touches the ground.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "../testing/default_robot.h"
#include "../testing/mujoco_fixture.h"
#include "model/robot_model.h"
#include "sim/mujoco_robot.h"

namespace alphred::sim {
namespace {

using alphred::testing::StrictMujocoTest;
using CasterRolling = StrictMujocoTest;

constexpr double kPushAtS = 0.5;
constexpr double kMeasureFromS = 0.8;   // the balls have spun up to rolling by then
constexpr double kMeasureToS = 2.3;

struct Coast {
  Vec3 v_from_W_mps, v_to_W_mps;
  bool only_casters_touched = true;
};

// Lying on the casters, feet folded 8 cm up, pushed to speed `v_W_mps` at kPushAtS.
Coast CoastAfterPush(const Vec3& v_W_mps) {
  const RobotModel& p = alphred::testing::DefaultRobot();
  SimConfig config;
  config.start_lying = true;
  config.sensors.imu_noise = false;
  Disturbance push;
  push.t_s = kPushAtS;
  push.type = DisturbanceType::kImpulse;
  push.delta_v_W_mps = {v_W_mps.x(), v_W_mps.y(), v_W_mps.z()};
  config.disturbances = {push};
  MujocoRobot robot(p, config);
  hal::JointCommand fold;
  fold.mode = hal::CommandMode::kPositionPd;
  const ModePose& lying = p.mode_pose(ModePoseId::kCaster);
  for (int i = 0; i < kNumLimbs; ++i) {
    Vec3 foot = lying.foot_pos_B_m[i];
    foot.z() += 0.08;
    Vec3 q;
    EXPECT_EQ(p.kinematics().InverseKinematics(i, foot, &q), IkStatus::kOk);
    fold.q_des_rad.segment<3>(3 * i) = q;
  }
  fold.kp_nm_per_rad.setConstant(150.0);
  fold.kd_nms_per_rad.setConstant(3.0);
  Coast out;
  while (robot.ground_truth()->t_s < kMeasureToS) {
    robot.Write(fold);
    robot.Step();
    const hal::GroundTruth& truth = *robot.ground_truth();
    if (truth.t_s > 0.3) {   // the feet have left the ground
      for (int i = 0; i < kNumLimbs; ++i) out.only_casters_touched &= truth.f_WF_n[i].norm() == 0.0;
      out.only_casters_touched &= !truth.body_contact;
    }
    if (std::abs(truth.t_s - kMeasureFromS) < 0.5 * robot.tick_s()) out.v_from_W_mps = truth.v_WB_mps;
  }
  out.v_to_W_mps = robot.ground_truth()->v_WB_mps;
  out.only_casters_touched &= robot.ground_truth()->caster_contact;   // and it rides on them
  return out;
}

TEST_F(CasterRolling, CoastsWithTheDecelerationOfItsRollingResistance) {
  const Casters* casters = alphred::testing::DefaultRobot().casters();
  ASSERT_NE(casters, nullptr);
  const double a_expected = casters->rolling_resistance * kGravity;   // c_rr g
  for (const double speed : {1.0, 2.1}) {
    const Coast c = CoastAfterPush(Vec3(speed, 0.0, 0.0));
    const double a = (c.v_from_W_mps.x() - c.v_to_W_mps.x()) / (kMeasureToS - kMeasureFromS);
    std::printf("coast from %.1f m/s: deceleration %.4f m/s^2, c_rr g %.4f m/s^2 (effective c_rr %.4f)\n", speed, a,
                a_expected, a / kGravity);
    // MuJoCo's soft contact and pyramidal cone make the rolling limit approximate: 15 %.
    EXPECT_NEAR(a, a_expected, 0.15 * a_expected) << "speed " << speed;
    EXPECT_TRUE(c.only_casters_touched) << "speed " << speed;
  }
}

TEST_F(CasterRolling, SwivelsFreelyTheCoastKeepsItsDirection) {
  for (const double heading_deg : {30.0, 90.0, 200.0}) {
    const double a = heading_deg * M_PI / 180.0;
    const Coast c = CoastAfterPush(1.5 * Vec3(std::cos(a), std::sin(a), 0.0));
    const Vec2 v0 = c.v_from_W_mps.head<2>(), v1 = c.v_to_W_mps.head<2>();
    // No side force: the velocity keeps its direction while it loses ~0.2 m/s, to within
    // 3 deg (MuJoCo's pyramidal friction cone is not round: the resistance leans toward its
    // edges, along the contact frame's axes; 1.2-1.7 deg at 30 and 200 deg, 0 along an axis).
    const double turned = std::atan2(v0.x() * v1.y() - v0.y() * v1.x(), v0.dot(v1));
    EXPECT_LT(std::abs(turned), 3.0 * M_PI / 180.0) << "heading " << heading_deg;
    EXPECT_LT(v1.norm(), v0.norm()) << "heading " << heading_deg;
    EXPECT_TRUE(c.only_casters_touched) << "heading " << heading_deg;
  }
}

}  // namespace
}  // namespace alphred::sim

// The HAL-side safety layer over a fake robot: it passes commands through untouched while
// nominal, and damps (kp 0, kd from the config, q_des the measured q, no feed-forward) on an
// e-stop, a command timeout, a non-finite command and a tilt, naming and timing each trip.
#include "runtime/safety_layer.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "../testing/default_robot.h"
#include "../testing/still_robot.h"

namespace alphred {
namespace {

using testing::StillRobot;

hal::JointCommand Command(double tau) {
  hal::JointCommand c;
  c.tau_ff_nm.setConstant(tau);
  return c;
}

void ExpectDamping(const hal::JointCommand& c, const StillRobot& robot, double kd) {
  EXPECT_EQ(c.mode, hal::CommandMode::kPositionPd);
  EXPECT_TRUE(c.tau_ff_nm.isZero());
  EXPECT_TRUE(c.kp_nm_per_rad.isZero());
  EXPECT_TRUE(c.qd_des_radps.isZero());
  EXPECT_TRUE((c.kd_nms_per_rad.array() == kd).all());
  EXPECT_TRUE(c.q_des_rad == robot.sensors().q_rad);
}

class SafetyLayerTest : public ::testing::Test {
 protected:
  const RobotModel& params = testing::DefaultRobot();
  StillRobot robot{params, "omni"};
  SafetyLayerConfig config;
};

TEST_F(SafetyLayerTest, NominalPassesThroughUntouched) {
  SafetyLayer layer(robot, config);
  for (int i = 0; i < 100; ++i) {
    layer.Write(Command(0.01 * i));
    layer.Step();
  }
  ASSERT_EQ(robot.commands.size(), 100u);
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(robot.commands[static_cast<std::size_t>(i)].mode, hal::CommandMode::kTorque);
    EXPECT_TRUE((robot.commands[static_cast<std::size_t>(i)].tau_ff_nm.array() == 0.01 * i).all());
  }
  EXPECT_EQ(layer.trips(), 0u);
  EXPECT_FALSE(layer.damping());
}

TEST_F(SafetyLayerTest, EstopDampsUntilReleased) {
  SafetyLayer layer(robot, config);
  layer.Write(Command(1.0));
  layer.Step();
  layer.EngageEstop(true);
  layer.Write(Command(2.0));   // the controller keeps commanding: not passed on
  ExpectDamping(robot.commands.back(), robot, config.damping_kd);
  layer.Step();                // damping refreshed every tick
  ExpectDamping(robot.commands.back(), robot, config.damping_kd);
  layer.EngageEstop(false);
  layer.Write(Command(3.0));
  EXPECT_TRUE((robot.commands.back().tau_ff_nm.array() == 3.0).all());
  ASSERT_EQ(layer.trips(), 1u);
  EXPECT_EQ(layer.trip(0).kind, HalTripKind::kEstop);
  EXPECT_DOUBLE_EQ(layer.trip(0).t_s, 0.001);
}

TEST_F(SafetyLayerTest, StalledControllerTimesOutIntoDamping) {
  SafetyLayer layer(robot, config);
  layer.Write(Command(1.0));   // at t = 0, then the controller stalls
  int ticks = 0;
  while (!layer.damping() && ticks < 1000) {
    layer.Step();
    ++ticks;
  }
  ASSERT_TRUE(layer.damping());
  ASSERT_EQ(layer.trips(), 1u);
  EXPECT_EQ(layer.trip(0).kind, HalTripKind::kCommandTimeout);
  // The first tick whose time is more than 50 ms after the command: t = 0.051 s.
  EXPECT_NEAR(layer.trip(0).t_s, 0.051, 1e-9);
  ExpectDamping(robot.commands.back(), robot, config.damping_kd);
  layer.Write(Command(1.0));   // a late command does not undo the latch
  ExpectDamping(robot.commands.back(), robot, config.damping_kd);
}

TEST_F(SafetyLayerTest, NonFiniteCommandNeverReachesTheRobot) {
  SafetyLayer layer(robot, config);
  hal::JointCommand bad = Command(1.0);
  bad.q_des_rad[4] = std::numeric_limits<double>::quiet_NaN();
  layer.Write(bad);
  ASSERT_EQ(robot.commands.size(), 1u);
  EXPECT_TRUE(robot.commands[0].q_des_rad.allFinite());
  ExpectDamping(robot.commands[0], robot, config.damping_kd);
  EXPECT_EQ(layer.rejected_commands(), 1);
  ASSERT_EQ(layer.trips(), 1u);
  EXPECT_EQ(layer.trip(0).kind, HalTripKind::kNonFiniteCommand);
}

TEST_F(SafetyLayerTest, TiltBeyondTheTripValueDamps) {
  SafetyLayer layer(robot, config);
  BodyState estimate;
  estimate.valid = true;
  layer.WatchAttitude(&estimate);
  estimate.q_WB = Quat(Eigen::AngleAxisd(0.7, Vec3::UnitX()));   // roll 0.7 < 0.8
  layer.Write(Command(0.0));
  layer.Step();
  EXPECT_FALSE(layer.damping());
  estimate.q_WB = Quat(Eigen::AngleAxisd(-0.85, Vec3::UnitY()));  // pitch -0.85
  layer.Write(Command(0.0));
  layer.Step();
  EXPECT_TRUE(layer.damping());
  ASSERT_EQ(layer.trips(), 1u);
  EXPECT_EQ(layer.trip(0).kind, HalTripKind::kTilt);
}

}  // namespace
}  // namespace alphred

// The HAL-side safety layer over a fake robot: it passes commands through untouched while
// nominal, and damps (kp 0, kd from the config, q_des the measured q, no feed-forward) on an
// e-stop, a command timeout, a non-finite command and a tilt, naming and timing each trip.
#include "runtime/safety_layer.h"

#include <algorithm>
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
  StillRobot robot{params, ModePoseId::kOmni};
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

// Heartbeats: a counter that stops changing trips once the HAL's clock is past its last change
// by more than the timeout (the first such 1 ms tick), and not before; Reset() releases.
TEST_F(SafetyLayerTest, StaleHeartbeatTripsAfterItsTimeoutAndResetReleases) {
  SafetyLayer layer(robot, config);
  LoopHeartbeats beats;
  layer.WatchHeartbeats(&beats);
  double last_change_s = 0.0;
  for (int i = 0; i < 100; ++i) {   // both loops beat every tick until 0.05 s, then the estimator stops
    if (robot.sensors().t_s < 0.05 - 1e-9) {
      ++beats.estimator;
      last_change_s = robot.sensors().t_s;
    }
    ++beats.controller;
    layer.Write(Command(0.0));
    layer.Step();
    if (layer.damping()) break;
  }
  ASSERT_EQ(layer.trips(), 1u);
  EXPECT_EQ(layer.trip(0).kind, HalTripKind::kEstimatorHeartbeat);
  const double timeout_at = last_change_s + config.estimator_timeout_s;   // tripped on the first tick past it
  EXPECT_GT(layer.trip(0).t_s, timeout_at - 1e-9);
  EXPECT_LE(layer.trip(0).t_s, timeout_at + 0.001 + 1e-9);
  ExpectDamping(robot.commands.back(), robot, config.damping_kd);
  layer.Reset();
  ++beats.estimator;
  layer.Write(Command(4.0));
  EXPECT_TRUE((robot.commands.back().tau_ff_nm.array() == 4.0).all());
}

// The MPC is late when a request waits unanswered past its timeout.
TEST_F(SafetyLayerTest, UnansweredMpcRequestTrips) {
  SafetyLayer layer(robot, config);
  LoopHeartbeats beats;
  layer.WatchHeartbeats(&beats);
  beats.mpc_waiting_since_s = 0.0;
  while (!layer.damping() && robot.sensors().t_s < 1.0) {
    layer.Write(Command(0.0));
    layer.Step();
  }
  ASSERT_EQ(layer.trips(), 1u);
  EXPECT_EQ(layer.trip(0).kind, HalTripKind::kMpcHeartbeat);
  EXPECT_GT(layer.trip(0).t_s, config.mpc_timeout_s - 1e-9);
  EXPECT_LE(layer.trip(0).t_s, config.mpc_timeout_s + 0.001 + 1e-9);
}

// With the safe sit: damping for damping_s, then targets from the measured q to the sit pose
// along a smoothstep (q_des = q0 + a(u) (q_sit - q0), a = 3u^2 - 2u^3), on sit_kp.
TEST_F(SafetyLayerTest, SafeSitFollowsASmoothstepToTheSitPose) {
  config.safe_sit = true;
  config.sit_q_rad = robot.sensors().q_rad + JointVector::Constant(0.3);
  SafetyLayer layer(robot, config);
  hal::JointCommand bad = Command(0.0);
  bad.tau_ff_nm[0] = std::numeric_limits<double>::infinity();
  layer.Write(bad);   // latched at t = 0
  const JointVector q0 = robot.sensors().q_rad;   // the still robot does not move
  const double T = std::max(config.sit_min_s, 1.5 * 0.3 / config.sit_speed_radps);
  for (int i = 0; i < 3000; ++i) {
    layer.Step();
    const double t = robot.written_at_s.back();   // the HAL time the layer wrote it at
    const hal::JointCommand& c = robot.commands.back();
    if (t < config.damping_s - 1e-9) {
      EXPECT_TRUE(c.kp_nm_per_rad.isZero()) << t;
      continue;
    }
    const double u = std::clamp((t - layer.sit_start_s()) / T, 0.0, 1.0);
    const double a = u * u * (3 - 2 * u);
    EXPECT_LT((c.q_des_rad - (q0 + a * (config.sit_q_rad - q0))).cwiseAbs().maxCoeff(), 1e-12) << t;
    EXPECT_TRUE((c.kp_nm_per_rad.array() == config.sit_kp).all());
  }
  EXPECT_NEAR(layer.sit_start_s(), config.damping_s, 0.0011);
  EXPECT_EQ(layer.state(), HalSafetyState::kSat);
  EXPECT_TRUE(robot.commands.back().q_des_rad.isApprox(config.sit_q_rad));
}

}  // namespace
}  // namespace alphred

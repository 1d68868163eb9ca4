// A robot that starts over terrain stands on it (issue 15, "a robot that starts above
// terrain"): on a platform it is lifted onto the top; over an edge, or with terrain through
// its body, the start is refused with the reason. References: the platform's height as
// written, and MuJoCo's own contact list and foot positions.
#include <string>

#include <gtest/gtest.h>

#include "../testing/default_robot.h"
#include "../testing/mujoco_fixture.h"
#include "model/robot_model.h"
#include "sim/mujoco_robot.h"

namespace alphred::sim {
namespace {

using alphred::testing::StrictMujocoTest;

const RobotModel& Params() { return alphred::testing::DefaultRobot(); }

TerrainItem Box(double x, double y, double z_top, double sx, double sy) {
  TerrainItem t;
  t.type = TerrainType::kBox;
  t.pos_W_m = {x, y, z_top / 2};
  t.size_m = {sx, sy, z_top};
  return t;
}

using StartOnTerrain = StrictMujocoTest;

// Holds the start pose with a joint PD for `seconds`; returns the base height at the end.
double HeldBaseHeight(MujocoRobot& robot, double seconds) {
  hal::JointCommand hold;
  hold.mode = hal::CommandMode::kPositionPd;
  hold.q_des_rad = robot.sensors().q_rad;
  hold.kp_nm_per_rad.setConstant(150.0);
  hold.kd_nms_per_rad.setConstant(3.0);
  for (int k = 0; k < static_cast<int>(seconds / robot.tick_s()); ++k) {
    robot.Write(hold);
    robot.Step();
  }
  return robot.ground_truth()->p_WB_m.z();
}

TEST_F(StartOnTerrain, StandingOnAPlatformPutsTheFeetOnItsTop) {
  const RobotModel& p = Params();
  for (const bool lying : {false, true}) {
    SimConfig plane, platform;
    plane.start_lying = platform.start_lying = lying;
    platform.terrain = {Box(0, 0, 0.2, 1.5, 1.5)};
    MujocoRobot on_plane(p, plane), on_top(p, platform);
    EXPECT_NEAR(on_top.start_ground_height_m(), 0.2, 1e-9);   // a ray from 1000 m: rounding at 1e-13
    for (int i = 0; i < kNumLimbs; ++i)
      EXPECT_NEAR(on_top.ground_truth()->p_WF_m[i].z(), on_plane.ground_truth()->p_WF_m[i].z() + 0.2, 1e-6)
          << "limb " << i << " lying " << lying;
    EXPECT_GT(on_top.data()->ncon, 0) << "the start pose hovers over the platform";
    // Held for a second it behaves as on the plane, 0.2 m higher (the hold sags alike).
    EXPECT_NEAR(HeldBaseHeight(on_top, 1.0), HeldBaseHeight(on_plane, 1.0) + 0.2, 0.002) << "lying " << lying;
  }
}

TEST_F(StartOnTerrain, OnThePlaneNothingMoves) {
  MujocoRobot robot(Params(), SimConfig{});
  EXPECT_EQ(robot.start_ground_height_m(), 0.0);
}

TEST_F(StartOnTerrain, AnEdgeUnderTheFeetIsRefused) {
  SimConfig c;
  c.terrain = {Box(0.5, 0, 0.2, 0.6, 1.5)};   // under the front feet only
  try {
    MujocoRobot robot(Params(), c);
    ADD_FAILURE() << "started over an edge";
  } catch (const StartPoseError& e) {
    EXPECT_NE(std::string(e.what()).find("not on one level surface"), std::string::npos) << e.what();
  }
}

TEST_F(StartOnTerrain, TerrainThroughTheBodyIsRefused) {
  SimConfig c;
  c.terrain = {Box(0, 0, 0.3, 0.1, 0.1)};   // a post between the feet, into the belly
  try {
    MujocoRobot robot(Params(), c);
    ADD_FAILURE() << "started with a post through the body";
  } catch (const StartPoseError& e) {
    EXPECT_NE(std::string(e.what()).find("under the body"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace alphred::sim

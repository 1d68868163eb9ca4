// A simulator blow-up is a failure, never a result (issue 15 item 2): MuJoCo's bad-state
// auto-reset, non-finite state and a body thrown out of the arena each set
// MujocoRobot::failure(), and the physics stops there. References: MuJoCo's own warning
// counters (mjData::warning) and the state as set.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "../testing/default_robot.h"
#include "../testing/mujoco_fixture.h"
#include "model/robot_model.h"
#include "sim/mujoco_errors.h"
#include "sim/mujoco_robot.h"

namespace alphred::sim {
namespace {

const RobotModel& Params() { return alphred::testing::DefaultRobot(); }

int RootQpos(const MujocoRobot& r) {
  const mjModel* m = r.model();
  return m->jnt_qposadr[m->body_jntadr[mj_name2id(m, mjOBJ_BODY, "body")]];
}

int RootDof(const MujocoRobot& r) {
  const mjModel* m = r.model();
  return m->jnt_dofadr[m->body_jntadr[mj_name2id(m, mjOBJ_BODY, "body")]];
}

// Steps once more and checks that time stood still: nothing after a failure is physics.
void ExpectFrozen(MujocoRobot& robot) {
  const double t = robot.data()->time;
  robot.Step();
  EXPECT_EQ(robot.data()->time, t);
}

TEST(BlowUp, ANormalRunHasNoFailure) {
  InstallMujocoHandlers();
  const int warnings = MujocoWarningCount();
  MujocoRobot robot(Params(), SimConfig{});
  for (int k = 0; k < 500; ++k) robot.Step();
  EXPECT_EQ(robot.failure(), nullptr);
  EXPECT_EQ(MujocoWarningCount(), warnings);
}

TEST(BlowUp, MujocosResetOfABadVelocityIsAFailure) {
  InstallMujocoHandlers();
  MujocoRobot robot(Params(), SimConfig{});
  for (int k = 0; k < 10; ++k) robot.Step();
  const int before = robot.data()->warning[mjWARN_BADQVEL].number;
  robot.data()->qvel[RootDof(robot)] = 1e12;   // past mjMAXVAL: MuJoCo resets the state
  robot.Step();
  EXPECT_GT(robot.data()->warning[mjWARN_BADQVEL].number, before) << "MuJoCo did not see the bad velocity";
  ASSERT_NE(robot.failure(), nullptr);
  EXPECT_NE(std::string(robot.failure()).find("bad velocity"), std::string::npos) << robot.failure();
  ExpectFrozen(robot);
}

TEST(BlowUp, ANonFinitePositionIsAFailure) {
  InstallMujocoHandlers();
  MujocoRobot robot(Params(), SimConfig{});
  robot.Step();
  robot.data()->qpos[RootQpos(robot) + 2] = std::numeric_limits<double>::quiet_NaN();
  robot.Step();
  ASSERT_NE(robot.failure(), nullptr);
  EXPECT_NE(std::string(robot.failure()).find("bad position"), std::string::npos) << robot.failure();
  ExpectFrozen(robot);
}

TEST(BlowUp, LeavingTheArenaIsAFailure) {
  InstallMujocoHandlers();
  MujocoRobot robot(Params(), SimConfig{});
  robot.Step();
  robot.data()->qpos[RootQpos(robot) + 2] = 150.0;   // thrown 150 m up
  robot.Step();
  ASSERT_NE(robot.failure(), nullptr);
  EXPECT_NE(std::string(robot.failure()).find("left the arena"), std::string::npos) << robot.failure();
  ExpectFrozen(robot);
}

}  // namespace
}  // namespace alphred::sim

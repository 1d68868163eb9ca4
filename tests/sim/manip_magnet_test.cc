// The magnet latch on the back (D 6.1): a MuJoCo weld switched through mjModel::eq_active. A
// package resting on the back latches when commanded and then stays with the body under a
// pull of three times its weight; unlatched (or released) the same pull lifts it off.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "../testing/default_robot.h"
#include "sim_fixture.h"
#include "../testing/mujoco_fixture.h"
#include "model/robot_model.h"
#include "sim/arena.h"
#include "sim/mujoco_robot.h"

namespace alphred::sim {
namespace {

const RobotModel& Params() { return ::alphred::testing::DefaultRobot(); }

constexpr double kMassKg = 1.0;

// Lying on the casters with a 30 x 20 x 10 cm box dropped from 2 cm above the back, over the magnet.
SimConfig OnTheBack() {
  SimConfig c;
  c.sensors.imu_noise = false;
  c.start_lying = true;
  const ModePose& caster = Params().mode_pose(ModePoseId::kCaster);
  PackageConfig p;
  p.name = "box";
  p.size_m = {0.30, 0.20, 0.10};
  p.mass_kg = kMassKg;
  // Over the magnet's site (robots/generate.py: 8 cm ahead towards the faced limb).
  const Vec3& site = Params().magnet()->pos_B_m;
  p.pos_W_m = {site.x(), site.y(), caster.base_height_m + site.z() + 0.05 + 0.02};
  c.packages.push_back(p);
  return c;
}

int PackageBody(const MujocoRobot& robot) { return mj_name2id(robot.model(), mjOBJ_BODY, "package_box"); }
int Latch(const MujocoRobot& robot) { return mj_name2id(robot.model(), mjOBJ_EQUALITY, LatchName("box").c_str()); }

// Height of the package above the body origin, m.
double Above(const MujocoRobot& robot) {
  return robot.data()->xpos[3 * PackageBody(robot) + 2] - robot.ground_truth()->p_WB_m.z();
}

void RunFor(MujocoRobot& robot, const hal::JointCommand& c, double seconds, double pull_n = 0.0) {
  robot.data()->xfrc_applied[6 * PackageBody(robot) + 2] = pull_n;
  for (long k = 0; k < std::lround(seconds / robot.tick_s()); ++k) {
    robot.Write(c);
    robot.Step();
  }
}

using ManipMagnetTest = alphred::testing::StrictMujocoTest;

TEST_F(ManipMagnetTest, LatchesOnlyWhenRestingAndCommanded) {
  MujocoRobot robot(Params(), OnTheBack());
  const hal::JointCommand on = ::alphred::testing::HoldPose(robot, true);
  robot.Write(on);
  robot.Step();
  // Still 2 cm up, beyond the 1 cm tolerance: not yet.
  EXPECT_EQ(robot.latched_package(), -1);
  EXPECT_FALSE(robot.model()->eq_active[Latch(robot)]);
  RunFor(robot, on, 0.5);
  EXPECT_EQ(robot.latched_package(), 0);
  EXPECT_TRUE(robot.sensors().magnet_latched);
  EXPECT_TRUE(robot.model()->eq_active[Latch(robot)]);
  const std::vector<PackageState> s = robot.PackageStates();
  ASSERT_EQ(s.size(), 1u);
  EXPECT_TRUE(s[0].on_back);
  EXPECT_TRUE(s[0].upright);
}

TEST_F(ManipMagnetTest, LatchedBoxStaysUnderAPullUnlatchedItLiftsOff) {
  const double pull = 3.0 * kMassKg * 9.81;
  MujocoRobot latched(Params(), OnTheBack()), free(Params(), OnTheBack());
  RunFor(latched, ::alphred::testing::HoldPose(latched, true), 0.5);
  RunFor(free, ::alphred::testing::HoldPose(free, false), 0.5);
  ASSERT_EQ(latched.latched_package(), 0);
  ASSERT_EQ(free.latched_package(), -1);
  // Latched flush on the magnet's face: where it rests unlatched, within the contact's give.
  const double rest = Above(latched);
  EXPECT_NEAR(rest, Params().magnet()->pos_B_m.z() + 0.05, 3e-3);
  EXPECT_NEAR(Above(free), rest, 3e-3);
  RunFor(latched, ::alphred::testing::HoldPose(latched, true), 0.3, pull);
  RunFor(free, ::alphred::testing::HoldPose(free, false), 0.3, pull);
  EXPECT_NEAR(Above(latched), rest, 0.003);   // the weld's softness under 2 m g net
  EXPECT_GT(Above(free), rest + 0.2);         // 2 g up for 0.3 s: ~0.9 m
  // Released, the latched one lifts off too.
  RunFor(latched, ::alphred::testing::HoldPose(latched, false), 0.3, pull);
  EXPECT_EQ(latched.latched_package(), -1);
  EXPECT_GT(Above(latched), rest + 0.2);
  EXPECT_FALSE(latched.PackageStates()[0].on_back);
}

// A non-finite command is rejected but keeps the magnet's state: a bad cycle drops nothing.
TEST_F(ManipMagnetTest, RejectedCommandKeepsTheLatch) {
  MujocoRobot robot(Params(), OnTheBack());
  RunFor(robot, ::alphred::testing::HoldPose(robot, true), 0.5);
  ASSERT_EQ(robot.latched_package(), 0);
  hal::JointCommand bad = ::alphred::testing::HoldPose(robot, true);
  bad.tau_ff_nm[0] = NAN;
  RunFor(robot, bad, 0.01);
  EXPECT_EQ(robot.rejected_commands(), 10);
  EXPECT_EQ(robot.latched_package(), 0);
}

}  // namespace
}  // namespace alphred::sim

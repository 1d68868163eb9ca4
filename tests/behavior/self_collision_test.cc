// Self-collision (issue 12 item 1): the robot's parts touch each other in the simulation
// (robots/generate.py: contype / conaffinity bit 2), so physics says whether a transition is
// clear. Checked here with MuJoCo's own collision detection: two geoms of the robot placed
// into each other do make a contact, and no start pose (every mode's stance, lying on the
// casters) starts in one.
#include <array>
#include <string>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "../testing/default_robot.h"
#include "model/robot_model.h"
#include "sim/mujoco_robot.h"

namespace alphred {
namespace {

// Contacts between two geoms of the robot (neither on the world body).
int SelfContacts(const mjModel* m, const mjData* d, std::string* pairs) {
  int n = 0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (m->geom_bodyid[c.geom1] == 0 || m->geom_bodyid[c.geom2] == 0) continue;
    ++n;
    *pairs += std::string(mj_id2name(m, mjOBJ_GEOM, c.geom1)) + "/" + mj_id2name(m, mjOBJ_GEOM, c.geom2) + " ";
  }
  return n;
}

TEST(SelfCollision, NoStartPoseTouchesItself) {
  const RobotModel& model = testing::DefaultRobot();
  for (const ModePoseId pose : kModePoseIds) {
    const char* mode = ToString(pose);
    for (bool lying : {false, true}) {
      if (lying && pose != ModePoseId::kOmni) continue;
      sim::SimConfig c;
      c.start_pose = pose;
      c.start_lying = lying;
      sim::MujocoRobot robot(model, c);
      mj_forward(robot.model(), robot.data());
      std::string pairs;
      EXPECT_EQ(SelfContacts(robot.model(), robot.data(), &pairs), 0) << mode << (lying ? " lying" : "") << ": " << pairs;
    }
  }
}

TEST(SelfCollision, NeighbouringThighsSwungTogetherCollide) {
  // Limb 1's and limb 2's hips yawed towards each other (limbs 90 degrees apart, +-92 degree
  // range): their femurs cross, and MuJoCo reports the contact.
  const RobotModel& model = testing::DefaultRobot();
  sim::SimConfig c;
  c.settle = false;
  sim::MujocoRobot robot(model, c);
  const mjModel* m = robot.model();
  mjData* d = robot.data();
  const int yaw1 = mj_name2id(m, mjOBJ_JOINT, "limb1_hip_yaw"), yaw2 = mj_name2id(m, mjOBJ_JOINT, "limb2_hip_yaw");
  ASSERT_GE(yaw1, 0);
  ASSERT_GE(yaw2, 0);
  d->qpos[m->jnt_qposadr[yaw1]] = 1.3;    // 75 degrees towards limb 2 (counter-clockwise)
  d->qpos[m->jnt_qposadr[yaw2]] = -1.3;   // and limb 2 towards limb 1: the femurs cross
  mj_forward(m, d);
  std::string pairs;
  EXPECT_GT(SelfContacts(m, d, &pairs), 0);
  EXPECT_NE(pairs.find("limb1"), std::string::npos) << pairs;
  EXPECT_NE(pairs.find("limb2"), std::string::npos) << pairs;
}

}  // namespace
}  // namespace alphred

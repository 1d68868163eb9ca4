// task/tip_margin.h against MuJoCo's own composite: the robot's CoM (mj_comPos's subtree_com of
// the base, the model's every body) at random joint angles, and the caster polygon's margin
// from that CoM and MuJoCo's caster ball positions, with a box's mass added at a point.
#include "task/tip_margin.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include <mujoco/mujoco.h>

#include "../testing/default_robot.h"
#include "../testing/mujoco_fixture.h"
#include "tolerances.h"

namespace alphred::task {
namespace {

using test::kMujocoInertiaTol;

class TipMargin : public testing::StrictMujocoTest {};

TEST_F(TipMargin, RobotComAndCasterMarginAreMujocosAtRandomJointAngles) {
  const RobotModel& robot = testing::DefaultRobot();
  char error[1000] = "";
  alphred::testing::ModelPtr m(mj_loadXML(robot.mjcf_path.c_str(), nullptr, error, sizeof(error)));
  ASSERT_NE(m, nullptr) << error;
  alphred::testing::DataPtr d(mj_makeData(m.get()));
  const int root = mj_name2id(m.get(), mjOBJ_JOINT, "root");
  const int base = m->jnt_bodyid[root];
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Casters& casters = *robot.casters();
  double worst_com = 0.0, worst_margin = 0.0, worst_mass = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    mj_resetData(m.get(), d.get());
    const int rq = m->jnt_qposadr[root];
    for (int k = 0; k < 3; ++k) d->qpos[rq + k] = 0.0;
    d->qpos[rq + 3] = 1.0;   // level, at the origin: B is the world
    std::array<Vec3, kNumLimbs> q;
    for (int i = 0; i < kNumLimbs; ++i) {
      const std::string name = robot.limbs[i].name;
      q[i] = Vec3(1.6 * u(rng), 1.6 * u(rng), 2.9 * u(rng));
      d->qpos[m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, (name + "_hip_yaw").c_str())]] = q[i][0];
      d->qpos[m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, (name + "_hip_pitch").c_str())]] = q[i][1];
      d->qpos[m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, (name + "_knee").c_str())]] = q[i][2];
    }
    mj_kinematics(m.get(), d.get());
    mj_comPos(m.get(), d.get());
    const Vec3 com_mj(d->subtree_com[3 * base], d->subtree_com[3 * base + 1], d->subtree_com[3 * base + 2]);
    double mass = 0.0;
    const Vec3 com = RobotComB(robot, q, &mass);
    worst_mass = std::max(worst_mass, std::abs(mass - m->body_subtreemass[base]));
    worst_com = std::max(worst_com, (com - com_mj).head<2>().norm());   // the ground point (tip_margin.h)
    // A box somewhere around the body; the margin from MuJoCo's CoM and its caster balls.
    const double box_kg = 3.0 * std::abs(u(rng));
    const Vec3 p_box(0.7 * u(rng), 0.7 * u(rng), 0.2);
    const Vec3 all = (m->body_subtreemass[base] * com_mj + box_kg * p_box) / (m->body_subtreemass[base] + box_kg);
    double ref = std::numeric_limits<double>::infinity();
    for (int k = 0; k < casters.count; ++k) {
      const std::string a = casters.geom_prefix + std::to_string(k + 1), b = casters.geom_prefix + std::to_string((k + 1) % casters.count + 1);
      const int ga = mj_name2id(m.get(), mjOBJ_GEOM, a.c_str()), gb = mj_name2id(m.get(), mjOBJ_GEOM, b.c_str());
      ASSERT_GE(ga, 0);
      ASSERT_GE(gb, 0);
      const Vec2 pa(d->geom_xpos[3 * ga], d->geom_xpos[3 * ga + 1]), pb(d->geom_xpos[3 * gb], d->geom_xpos[3 * gb + 1]);
      const Vec2 e = (pb - pa).normalized();
      ref = std::min(ref, Vec2(-e.y(), e.x()).dot(all.head<2>() - pa));
    }
    worst_margin = std::max(worst_margin, std::abs(CasterTipMarginM(robot, q, p_box, box_kg) - ref));
  }
  std::printf("[figure] tip margin: 200 random poses, robot CoM's ground point off MuJoCo's subtree CoM's by %.2e m at most, mass by %.2e kg, "
              "caster margin with a box by %.2e m\n", worst_com, worst_mass, worst_margin);
  EXPECT_LT(worst_mass, kMujocoInertiaTol);
  EXPECT_LT(worst_com, kMujocoInertiaTol);
  EXPECT_LT(worst_margin, kMujocoInertiaTol);
}

// The closed form on the square of four balls on a ring of radius r: a point mass far out
// along an edge's normal moves the whole CoM by m_box d / (M + m_box); the margin is r cos 45
// minus that, at the heading between two balls.
TEST(TipMarginClosedForm, ABoxOutInFrontMovesTheCoMToTheFrontEdge) {
  const RobotModel& robot = testing::DefaultRobot();
  std::array<Vec3, kNumLimbs> q{};
  for (Vec3& qi : q) qi = Vec3(0.0, -0.5, 1.0);
  double M = 0.0;
  const Vec3 c = RobotComB(robot, q, &M);
  const Vec2 n(std::sqrt(0.5), std::sqrt(0.5));   // between the balls at 0 and 90 deg
  const double r = robot.casters()->ring_radius_m;
  for (const double box_kg : {0.0, 1.0, 3.0}) {
    const Vec3 p_box(0.6 * n.x(), 0.6 * n.y(), 0.1);
    const Vec2 all = (M * c.head<2>() + box_kg * p_box.head<2>()) / (M + box_kg);
    // The edge nearest the heading is the one between balls 0 and 1 whenever the CoM lies ahead.
    const double front = r * std::sqrt(0.5) - n.dot(all);
    EXPECT_LE(CasterTipMarginM(robot, q, p_box, box_kg), front + 1e-12);
    if (box_kg > 0.0) {
      EXPECT_NEAR(CasterTipMarginM(robot, q, p_box, box_kg), front, 1e-12);
    }
  }
}

}  // namespace
}  // namespace alphred::task

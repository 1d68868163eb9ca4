// The omni <-> dynamic transitions (FootReposition, D 2.1) in closed loop on MuJoCo, on the
// EKF: at every physics tick the true CoM (MuJoCo's subtree CoM of the whole robot) lies
// inside the convex hull of the true contact points (MuJoCo's contacts carrying load), and
// the margin the machine reports from the estimate is near the true one. Then the failure
// path: a push with a foot up fails the step, the foot goes back, and the robot returns to
// omni saying why.
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "behavior/support_polygon.h"
#include "core/config_error.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred {
namespace {

const std::string kSource = ALPHRED_SOURCE_DIR;

// MuJoCo's truth: the CoM's margin inside the hull of the robot's loaded contact points.
double TrueMargin(const mjModel* m, const mjData* d) {
  SupportPoints pts;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (m->geom_bodyid[c.geom1] != 0 && m->geom_bodyid[c.geom2] != 0) continue;   // robot-robot
    mjtNum f[6];
    mj_contactForce(m, d, i, f);
    if (f[0] < 1.0) continue;   // touching, not carrying
    if (pts.count < kMaxSupportPoints) pts.Add(Vec2(c.pos[0], c.pos[1]));
  }
  return SupportMargin(pts, Vec2(d->subtree_com[3], d->subtree_com[4]));   // body 1: the robot's root
}

// Contacts between two of the robot's own geoms (robots/generate.py collides them).
int SelfContacts(const mjModel* m, const mjData* d) {
  int n = 0;
  for (int i = 0; i < d->ncon; ++i)
    n += m->geom_bodyid[d->contact[i].geom1] != 0 && m->geom_bodyid[d->contact[i].geom2] != 0 ? 1 : 0;
  return n;
}

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(QuasiStaticTransition, OmniToDynamicAndBackKeepTheTrueCoMInsideTheSupportAtEveryTick) {
  Simulation sim(LoadScenario(kSource + "/scenarios/mode_omni_dynamic.yaml"));
  double true_min = std::numeric_limits<double>::infinity();
  int ticks = 0, self_contacts = 0;
  while (!sim.Done()) {
    sim.Tick();
    // The quasi-static part of a transition: the mode reports a support margin (the wait for
    // rest before the exit steps is the trot standing down, on two feet at times).
    const auto* mode = dynamic_cast<const ModeBehavior*>(&sim.stack().machine().controller());
    if (mode == nullptr || !std::isfinite(mode->progress().support_margin_m)) continue;
    const double margin = TrueMargin(sim.robot().model(), sim.robot().data());
    self_contacts += SelfContacts(sim.robot().model(), sim.robot().data());
    true_min = std::min(true_min, margin);
    ++ticks;
    ASSERT_GT(margin, 0.0) << "t = " << sim.time_s();
  }
  EXPECT_FALSE(sim.metrics().fell);
  EXPECT_GT(ticks, 5000);   // both transitions were watched
  EXPECT_EQ(self_contacts, 0);   // no part of the robot met another (the model collides them)
  const ModeMachine& machine = sim.stack().machine();
  ASSERT_EQ(machine.transitions_size(), 2);
  for (int i = 0; i < 2; ++i) {
    const TransitionRecord& r = machine.transitions()[i];
    EXPECT_TRUE(r.ok) << i << ": " << r.reason;
    EXPECT_GT(r.min_support_margin_m, 0.0) << i;
    // The estimate's margin (body origin, kinematic feet) against MuJoCo's (whole-robot CoM,
    // contact points): within the limbs' CoM offset and the estimator's error.
    EXPECT_NEAR(r.min_support_margin_m, true_min, 0.03) << i;
  }
  EXPECT_EQ(machine.transitions()[0].to, MachineState::kDynamic);
  EXPECT_EQ(machine.state(), MachineState::kOmni);
}

TEST(QuasiStaticTransition, APushWithAFootUpFailsTheStepAndTheRobotReturnsToOmni) {
  // A diagonal push towards the lifted front-left foot while it is in the air (its lift
  // begins at 1.8 s): the step fails, the foot goes back where it stood, the feet walk back
  // to omni's pose and the machine records why.
  const std::string path = Write("push.yaml", "robot: " + kSource + "/robots/alphred2\n"
                                              "duration_s: 16.0\nmode: omni\ncontroller: mpc\nestimator: ekf\n"
                                              "commands: [{t: 0.0}, {t: 1.0, mode: dynamic}]\n"
                                              "disturbances: [{t: 2.2, type: impulse, delta_v: [0.5, 0.5, 0.0]}]\n");
  Simulation sim(LoadScenario(path));
  while (!sim.Done()) sim.Tick();
  EXPECT_FALSE(sim.metrics().fell);
  const ModeMachine& machine = sim.stack().machine();
  ASSERT_EQ(machine.transitions_size(), 1);
  const TransitionRecord& r = machine.transitions()[0];
  EXPECT_EQ(r.to, MachineState::kDynamic);
  EXPECT_FALSE(r.ok);
  EXPECT_GT(std::string(r.reason).size(), 0u);
  EXPECT_EQ(machine.state(), MachineState::kOmni);
  EXPECT_EQ(sim.controller().name(), std::string("mpc"));   // omni's controller holds the robot
  // Back in omni's stance: every foot within 3 cm of the pose (body frame, from the joints).
  const ModePose& omni = sim.params().mode_pose(ModePoseId::kOmni);
  for (int i = 0; i < kNumLimbs; ++i) {
    const Vec3 p_BF = sim.params().kinematics().FootPosition(i, sim.robot_const().sensors().q_rad.segment<3>(3 * i));
    EXPECT_LT((p_BF - omni.foot_pos_B_m[i]).head<2>().norm(), 0.03) << "limb " << i;
  }
}

TEST(QuasiStaticTransition, AModeThisBuildDoesNotHaveIsALoadErrorNamingTheKey) {
  const std::string path = Write("no_mode.yaml", "robot: " + kSource + "/robots/alphred2\n"
                                                 "duration_s: 3.0\nmode: omni\ncontroller: mpc\n"
                                                 "commands: [{t: 0.0}, {t: 1.0, mode: pronk}]\n");
  const Scenario s = LoadScenario(path);
  try {
    Simulation sim(s);
    GTEST_SKIP() << "this build has a pronk mode";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "commands[1].mode");
    EXPECT_EQ(std::string(e.what()), path + ": commands[1].mode: mode 'pronk' is not available in this build");
  }
}

}  // namespace
}  // namespace alphred

// The unmodelled payload and actuator strength (sim/plant_variation.h) against MuJoCo itself:
// the payload folded into the body must give the mass matrix MuJoCo's compiler gives the same
// point mass as a welded child body; the strength must scale the force MuJoCo applies.
#include "sim/plant_variation.h"

#include <array>
#include <cmath>
#include <memory>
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

using alphred::testing::StrictMujocoTest;
using PlantVariationTest = StrictMujocoTest;

// A free body whose own inertia is not diagonal in the body frame (so the principal-axis
// rotation is exercised), optionally with the payload as a welded child body.
std::string FreeBodyXml(bool payload_as_child) {
  std::string xml = R"(<mujoco><compiler autolimits="true" angle="radian"/><worldbody>
    <body name="b" pos="0 0 1"><freejoint/>
      <inertial pos="0.02 -0.01 0.03" mass="2.5" fullinertia="0.05 0.04 0.03 0.004 -0.003 0.002"/>
      <geom type="sphere" size="0.05" contype="0" conaffinity="0" mass="0"/>)";
  if (payload_as_child)
    xml += R"(<body name="p" pos="0.12 0.05 -0.07"><inertial pos="0 0 0" mass="1.7" diaginertia="1e-12 1e-12 1e-12"/></body>)";
  xml += "</body></worldbody></mujoco>";
  return xml;
}

struct Loaded {
  std::unique_ptr<mjModel, ModelDeleter> m;
  std::unique_ptr<mjData, DataDeleter> d;
};

Loaded Load(const std::string& xml) {
  std::unique_ptr<mjVFS> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  mj_makeEmptyFileVFS(vfs.get(), "m.xml", static_cast<int>(xml.size()));
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs->filedata[vfs->nfile - 1]));
  char err[512] = "";
  mjModel* m = mj_loadXML("m.xml", vfs.get(), err, sizeof(err));
  mj_deleteVFS(vfs.get());
  EXPECT_NE(m, nullptr) << err;
  return {std::unique_ptr<mjModel, ModelDeleter>(m), std::unique_ptr<mjData, DataDeleter>(mj_makeData(m))};
}

std::array<mjtNum, 36> MassMatrixAt(const mjModel* m, mjData* d) {
  // An arbitrary orientation, so every inertia term shows in the world-frame mass matrix.
  const mjtNum quat[4] = {0.8, 0.3, -0.4, 0.33};
  mjtNum unit[4];
  mju_copy4(unit, quat);
  mju_normalize4(unit);
  for (int k = 0; k < 4; ++k) d->qpos[3 + k] = unit[k];
  mj_forward(m, d);
  std::array<mjtNum, 36> full{};
  mj_fullM(m, full.data(), d->qM);
  return full;
}

TEST_F(PlantVariationTest, FoldedPointMassGivesTheMassMatrixOfAWeldedChildBody) {
  Loaded folded = Load(FreeBodyXml(false));
  Loaded child = Load(FreeBodyXml(true));
  ASSERT_TRUE(folded.m && child.m);
  const int b = mj_name2id(folded.m.get(), mjOBJ_BODY, "b");
  AddPointMassToBody(folded.m.get(), b, 1.7, Vec3(0.12, 0.05, -0.07));
  mj_setConst(folded.m.get(), folded.d.get());
  EXPECT_NEAR(mj_getTotalmass(folded.m.get()), mj_getTotalmass(child.m.get()), 1e-12);
  const std::array<mjtNum, 36> M_folded = MassMatrixAt(folded.m.get(), folded.d.get());
  const std::array<mjtNum, 36> M_child = MassMatrixAt(child.m.get(), child.d.get());
  for (int k = 0; k < 36; ++k) EXPECT_NEAR(M_folded[k], M_child[k], 1e-9) << "entry " << k;
  // The subtree centre of mass as MuJoCo computes it, world frame.
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(folded.d->subtree_com[3 * b + k], child.d->subtree_com[3 * b + k], 1e-12);
}

TEST_F(PlantVariationTest, ZeroPayloadLeavesTheBodyAlone) {
  Loaded a = Load(FreeBodyXml(false));
  Loaded ref = Load(FreeBodyXml(false));
  const int b = mj_name2id(a.m.get(), mjOBJ_BODY, "b");
  AddPointMassToBody(a.m.get(), b, 0.0, Vec3(0.3, 0.0, 0.0));
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(a.m->body_ipos[3 * b + k], ref.m->body_ipos[3 * b + k]);
    EXPECT_EQ(a.m->body_inertia[3 * b + k], ref.m->body_inertia[3 * b + k]);
  }
  EXPECT_EQ(a.m->body_mass[b], ref.m->body_mass[b]);
}

const RobotModel& Robot() { return ::alphred::testing::DefaultRobot(); }

SimConfig Quiet() {
  SimConfig c = ::alphred::testing::QuietSensors();
  c.settle = false;
  return c;
}

TEST_F(PlantVariationTest, RobotCarriesThePayloadTheControllerIsNotTold) {
  SimConfig c = Quiet();
  const MujocoRobot nominal(Robot(), c);
  c.payload.mass_kg = 2.0;
  c.payload.offset_B_m = Vec3(0.05, 0.0, 0.1);
  const MujocoRobot loaded(Robot(), c);
  EXPECT_NEAR(mj_getTotalmass(loaded.model()), mj_getTotalmass(nominal.model()) + 2.0, 1e-12);
  // MuJoCo's own subtree mass of the root follows (mj_setConst ran).
  const int body = mj_name2id(loaded.model(), mjOBJ_BODY, "body");
  EXPECT_NEAR(loaded.model()->body_subtreemass[body], nominal.model()->body_subtreemass[body] + 2.0, 1e-12);
}

TEST_F(PlantVariationTest, ActuatorStrengthScalesTheTorqueMuJoCoApplies) {
  SimConfig c = Quiet();
  MujocoRobot nominal(Robot(), c);
  c.actuator_strength = 0.85;
  MujocoRobot weak(Robot(), c);
  hal::JointCommand cmd;
  cmd.mode = hal::CommandMode::kTorque;
  for (int k = 0; k < kNumJoints; ++k) cmd.tau_ff_nm[k] = 0.1 * (k % 3 + 1) * ((k % 2) ? 1.0 : -1.0);
  for (MujocoRobot* r : {&nominal, &weak}) {
    r->Write(cmd);
    r->Step();
  }
  // Same state and the same commanded ctrl in both; MuJoCo maps ctrl to joint space
  // (qfrc_actuator, through gear and the knee belt's tendon) in each model.
  mjData* dn = nominal.data();
  mjData* dw = weak.data();
  for (int a = 0; a < nominal.model()->nu; ++a) dw->ctrl[a] = dn->ctrl[a];
  for (int k = 0; k < nominal.model()->nq; ++k) dw->qpos[k] = dn->qpos[k];
  for (int k = 0; k < nominal.model()->nv; ++k) dw->qvel[k] = dn->qvel[k];
  mj_forward(nominal.model(), dn);
  mj_forward(weak.model(), dw);
  double largest = 0.0;
  const mjModel* m = nominal.model();
  int legs = 0;
  for (int v = 0; v < m->nv; ++v) {
    // The leg joints only: the wings' and the tools' servos are not leg actuators and keep
    // their gain (the base's free joint gets no actuator force at all).
    const char* joint = mj_id2name(m, mjOBJ_JOINT, m->dof_jntid[v]);
    const std::string j = joint == nullptr ? "" : joint;
    const auto ends_with = [&](const char* suffix) {
      const std::string x(suffix);
      return j.size() >= x.size() && j.compare(j.size() - x.size(), x.size(), x) == 0;
    };
    if (!(ends_with("_hip_yaw") || ends_with("_hip_pitch") || ends_with("_knee"))) continue;
    ++legs;
    EXPECT_NEAR(dw->qfrc_actuator[v], 0.85 * dn->qfrc_actuator[v], 1e-12) << "dof " << v;
    largest = std::max(largest, std::abs(dn->qfrc_actuator[v]));
  }
  EXPECT_GT(largest, 0.05);   // the command reached the joints
  EXPECT_EQ(legs, kNumJoints);
  // The HAL reports the commanded torque, as a motor with a wrong torque constant would.
  EXPECT_EQ(weak.applied_torque_nm(), nominal.applied_torque_nm());
}

}  // namespace
}  // namespace alphred::sim

// D (5.1) and its inverse against a MuJoCo static contact: a yaw lever of length L (the hip
// yaw axis to the pad, task/clamp_force.h) carries a pad of the tools' pad_radius_m, holds a
// yaw torque tau against a fixed rigid box face whose normal is at alpha to the lever's force,
// and settles; MuJoCo's own mj_contactForce gives the pad-face normal force F.
//
// What MuJoCo must give at rest (qvel = qacc = 0): its friction rows are soft velocity
// constraints with no position term, so their reference acceleration is 0 at rest and their
// force R f_t = aref_t = 0 vanishes; the pad's force is then normal to the face, and the
// lever's moment balance tau = F L cos(alpha) is the kNormalContact reading,
// F = tau / (L cos alpha). D (5.1) as printed (kLeverProjection, F = tau cos(alpha) / L, the
// pad sticking and the lever's whole force along t) is the same at alpha = 0 and below it by
// cos^2(alpha) otherwise: MuJoCo's static check tells the two readings apart, and says which
// one its simulated clamp obeys (docs/manipulation_estimators.md "Clamp force").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <mujoco/mujoco.h>

#include "../testing/default_robot.h"
#include "../testing/mujoco_fixture.h"
#include "../testing/mujoco_from_string.h"
#include "task/clamp_force.h"

namespace alphred::task {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Settled {
  double normal_n = 0.0;   // sum of the pad-face contacts' normal forces (mj_contactForce)
  double q_rad = 0.0;      // the lever's yaw at rest (0 at first touch)
  double qvel_radps = 0.0;
  int contacts = 0;
};

// A lever along +x of length lever_m about the world z axis, a sphere pad of radius pad_m at
// its end, and a fixed box whose face of outward normal -n touches the pad at yaw 0, with
// n = (-sin alpha, cos alpha, 0) (the pad's motion per positive yaw is t = +y: t . n = cos alpha).
// condim 1: frictionless; 3: friction 1 (the pad may stick while it settles).
std::string ModelXml(double lever_m, double pad_m, double alpha_rad, int condim) {
  const double h = 0.05;   // the box's half thickness along n
  const double cx = lever_m - (pad_m + h) * std::sin(alpha_rad), cy = (pad_m + h) * std::cos(alpha_rad);
  char xml[2048];
  std::snprintf(xml, sizeof(xml), R"(<mujoco>
  <option timestep="0.001" gravity="0 0 0"/>
  <worldbody>
    <body name="lever">
      <joint name="yaw" type="hinge" axis="0 0 1" damping="0.3"/>
      <geom type="capsule" fromto="0 0 0 %.9f 0 0" size="0.01" contype="0" conaffinity="0" mass="0.5"/>
      <geom name="pad" type="sphere" pos="%.9f 0 0" size="%.9f" condim="%d" friction="1 0.005 0.0001" mass="0.06"/>
    </body>
    <geom name="face" type="box" pos="%.9f %.9f 0" euler="0 0 %.9f" size="0.2 %.9f 0.2" condim="%d" friction="1 0.005 0.0001"/>
  </worldbody>
  <actuator><motor name="tau" joint="yaw" gear="1"/></actuator>
</mujoco>)",
                lever_m, lever_m, pad_m, condim, cx, cy, alpha_rad / kDeg, h, condim);
  return xml;
}

Settled Settle(double lever_m, double pad_m, double alpha_rad, int condim, double tau_nm) {
  std::string error;
  test::ModelPtr m = test::LoadModelFromString(ModelXml(lever_m, pad_m, alpha_rad, condim), &error);
  EXPECT_NE(m, nullptr) << error;
  Settled s;
  if (!m) return s;
  test::DataPtr d(mj_makeData(m.get()));
  const int pad = mj_name2id(m.get(), mjOBJ_GEOM, "pad"), face = mj_name2id(m.get(), mjOBJ_GEOM, "face");
  d->ctrl[0] = tau_nm;
  for (int k = 0; k < 6000; ++k) mj_step(m.get(), d.get());   // 6 s: the damped lever at rest
  mj_forward(m.get(), d.get());
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (!((con.geom1 == pad && con.geom2 == face) || (con.geom1 == face && con.geom2 == pad))) continue;
    mjtNum f[6];
    mj_contactForce(m.get(), d.get(), c, f);   // contact frame: f[0] along the normal
    s.normal_n += f[0];
    ++s.contacts;
  }
  s.q_rad = d->qpos[0];
  s.qvel_radps = d->qvel[0];
  return s;
}

class ClampForceContact : public testing::StrictMujocoTest {};

TEST_F(ClampForceContact, StaticPadForceIsTheLeverBalanceOfD51) {
  const RobotModel& robot = testing::DefaultRobot();
  ASSERT_NE(robot.tools(), nullptr);
  const double pad_m = robot.tools()->pad_radius_m;
  double worst_normal = 0.0, worst_inverse = 0.0;
  int checked = 0;
  for (const int condim : {1, 3}) {
    for (const double lever_m : {0.35, 0.6}) {
      for (const double alpha_deg : {0.0, 20.0, 40.0, 60.0}) {
        for (const double tau_nm : {3.0, 8.0, 15.0}) {
          const double alpha = alpha_deg * kDeg;
          const Settled s = Settle(lever_m, pad_m, alpha, condim, tau_nm);
          ASSERT_EQ(s.contacts, 1) << "lever " << lever_m << " alpha " << alpha_deg;
          // At rest: the damping's torque 0.3 qvel is far below 1e-6 of tau.
          ASSERT_LT(std::abs(s.qvel_radps), 1e-6);
          // The model's clamp geometry (L and alpha as built; MJCF euler is in degrees).
          ClampGeometry g;
          g.status = ClampStatus::kOk;
          g.lever_m = lever_m;
          // The lever turned by q into the face: alpha changes by -q (t turns with the lever).
          const double alpha_rest = alpha - s.q_rad;
          g.cos_alpha = std::cos(alpha);
          g.alpha_rad = alpha;
          // Tolerance from the model's approximations: the formula is evaluated at the nominal
          // alpha, the lever rests at alpha - q (q = the penetration / (L cos alpha), ~1e-3
          // rad): a relative |cos(alpha - q) / cos(alpha) - 1| <= tan(alpha) |q| + q^2; plus
          // 1e-4 for the soft solver's residual at rest.
          const double tol = std::tan(alpha) * std::abs(s.q_rad) + s.q_rad * s.q_rad + 1e-4;
          const double f_normal = ClampForce(g, tau_nm, ClampForceModel::kNormalContact).value;
          const double f_lever = ClampForce(g, tau_nm, ClampForceModel::kLeverProjection).value;
          EXPECT_NEAR(s.normal_n / f_normal, 1.0, tol)
              << "condim " << condim << " L " << lever_m << " alpha " << alpha_deg << " tau " << tau_nm
              << " F " << s.normal_n << " alpha at rest " << alpha_rest / kDeg;
          // D (5.1) as printed: equal at alpha = 0, low by cos^2(alpha) otherwise.
          EXPECT_NEAR(s.normal_n * g.cos_alpha * g.cos_alpha / f_lever, 1.0, tol);
          // The inverse: the torque limit that yields MuJoCo's F is the torque held.
          const double tau_back = YawTorqueForClampForce(g, s.normal_n, ClampForceModel::kNormalContact).value;
          EXPECT_NEAR(tau_back / tau_nm, 1.0, tol);
          const double tau_lever = YawTorqueForClampForce(g, s.normal_n * g.cos_alpha * g.cos_alpha,
                                                          ClampForceModel::kLeverProjection).value;
          EXPECT_NEAR(tau_lever / tau_nm, 1.0, tol);
          worst_normal = std::max(worst_normal, std::abs(s.normal_n / f_normal - 1.0));
          worst_inverse = std::max(worst_inverse, std::abs(tau_back / tau_nm - 1.0));
          ++checked;
        }
      }
    }
  }
  std::printf("[figure] clamp (5.1) vs MuJoCo static pad contact (mj_contactForce), %d cases (friction 0 and 1, "
              "L 0.35/0.6 m, alpha 0-60 deg, tau 3-15 N m): F = tau/(L cos a) to %.1e relative, inverse to %.1e; "
              "D (5.1) as printed is low by cos^2(a)\n",
              checked, worst_normal, worst_inverse);
}

}  // namespace
}  // namespace alphred::task

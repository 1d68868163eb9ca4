// The pad's collision shape (robots/generate.py, MJCF <limb>_pad_contact) against a box face in
// MuJoCo itself: a flush pad must meet the face at several points spread over the pad, with the
// pressure centre (the normal forces' centre, mj_contactForce) where the pad's moment balance
// puts it. MuJoCo 2.2.2 meets a cylinder (the visual disc, <limb>_pad) and a box at one point,
// which sits on the rim: a held box then pitches and slides, an empty one rolls on the two rims
// (docs/manipulation.md "The pad's contact").
//
// The model: the robot's pad geom, copied from the robot's own MJCF (type, pos, quat, size,
// condim), on its passive hinge (stiffness and damping from the MJCF) on a carriage that a motor
// pushes with F along the pad's normal onto a fixed box face turned by beta about the hinge
// axis; gravity off. At rest the hinge's spring holds k phi, so the pressure centre sits
// k phi / F off the hinge's line along the face, and on the pad's centre across it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <mujoco/mujoco.h>

#include "../testing/default_robot.h"
#include "../testing/mujoco_fixture.h"
#include "../testing/mujoco_from_string.h"
#include "core/types.h"

namespace alphred::task {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct PadGeom {
  int type = -1;
  double pos[3]{}, quat[4]{}, size[3]{};
  int condim = 3;
  double stiffness = 0.0, damping = 0.0, armature = 0.0;   // the passive hinge about T's x
  bool tilt = false;                                       // the rubber's tilt hinge about T's z
  double tilt_stiffness = 0.0, tilt_damping = 0.0, tilt_armature = 0.0, tilt_range = 0.0, tilt_pos[3]{};
};

PadGeom FromRobot(const mjModel* m, const std::string& geom, const std::string& joint, const std::string& tilt_joint) {
  PadGeom p;
  const int g = mj_name2id(m, mjOBJ_GEOM, geom.c_str());
  const int j = mj_name2id(m, mjOBJ_JOINT, joint.c_str());
  const int jt = tilt_joint.empty() ? -1 : mj_name2id(m, mjOBJ_JOINT, tilt_joint.c_str());
  if (jt >= 0) {
    p.tilt = true;
    p.tilt_stiffness = m->jnt_stiffness[jt];
    p.tilt_damping = m->dof_damping[m->jnt_dofadr[jt]];
    p.tilt_armature = m->dof_armature[m->jnt_dofadr[jt]];
    p.tilt_range = m->jnt_range[2 * jt + 1];
    for (int k = 0; k < 3; ++k) p.tilt_pos[k] = m->jnt_pos[3 * jt + k];
  }
  if (g < 0 || j < 0) return p;
  p.type = m->geom_type[g];
  for (int k = 0; k < 3; ++k) p.pos[k] = m->geom_pos[3 * g + k], p.size[k] = m->geom_size[3 * g + k];
  for (int k = 0; k < 4; ++k) p.quat[k] = m->geom_quat[4 * g + k];
  p.condim = m->geom_condim[g];
  p.stiffness = m->jnt_stiffness[j];
  p.damping = m->dof_damping[m->jnt_dofadr[j]];
  p.armature = m->dof_armature[m->jnt_dofadr[j]];
  return p;
}

struct Settled {
  int contacts = 0;
  double normal_n = 0.0;
  Vec3 centre_F = Vec3::Zero();   // pressure centre in the face's frame: x along the face, z up
  Vec3 pad_F = Vec3::Zero();      // the pad geom's centre in the face's frame
  double spread_x_m = 0.0, spread_z_m = 0.0;   // the contacts' extent along the face
  double phi_rad = 0.0;           // the pad's hinge at rest
  double theta_rad = 0.0;         // its tilt hinge at rest
  double qvel = 0.0;
};

// The pad body's frame as in the robot with the tool upright: its x (the hinge) along world z,
// its y (the pad's normal, `side` = +1 or -1) along world y, its z along -x. The face: a box
// whose face of outward normal -side y passes 1 mm in front of the pad at beta = 0, turned by
// beta about z and tilted by tilt about x (a face the pad's normal meets tilted, as when the
// body leans on its casters).
Settled Settle(const PadGeom& p, double side, double beta_rad, double force_n, double tilt_rad) {
  const double h = 0.05;
  const double face_y = side * (2 * p.size[1] + 0.001);   // the box pad's face at side * thickness
  const double dy = side * h;
  char tilt_joint[512] = "";
  if (p.tilt)
    std::snprintf(tilt_joint, sizeof(tilt_joint),
                  R"(<joint name="tilt" type="hinge" pos="%.9g %.9g %.9g" axis="0 0 1" stiffness="%.9g" damping="%.9g" armature="%.9g" limited="true" range="%.9g %.9g"/>)",
                  p.tilt_pos[0], p.tilt_pos[1], p.tilt_pos[2], p.tilt_stiffness, p.tilt_damping, p.tilt_armature, -p.tilt_range, p.tilt_range);
  char xml[4096];
  const char* type = p.type == mjGEOM_BOX ? "box" : p.type == mjGEOM_CYLINDER ? "cylinder" : "sphere";
  std::snprintf(xml, sizeof(xml), R"(<mujoco>
  <compiler angle="radian"/>
  <option timestep="0.0005" gravity="0 0 0"/>
  <worldbody>
    <body name="carriage">
      <joint name="push" type="slide" axis="0 1 0" damping="20"/>
      <geom type="sphere" size="0.005" contype="0" conaffinity="0" mass="0.2"/>
      <body name="pad" xyaxes="0 0 1 0 1 0">
        <joint name="hinge" type="hinge" axis="1 0 0" stiffness="%.9g" damping="%.9g" armature="%.9g"/>
        %s
        <geom name="pad" type="%s" pos="%.9g %.9g %.9g" quat="%.9g %.9g %.9g %.9g" size="%.9g %.9g %.9g" condim="%d" friction="1 0.01 0.0001" mass="0.02"/>
      </body>
    </body>
    <body name="face_frame" pos="0 %.9f 0" euler="%.9f 0 %.9f">
      <geom name="face" type="box" pos="0 %.9f 0" size="0.2 %.9f 0.2" condim="%d" friction="1 0.01 0.0001" priority="2" solref="0.01 1"/>
    </body>
  </worldbody>
  <actuator><motor name="f" joint="push" gear="%.1f"/></actuator>
</mujoco>)",
                p.stiffness, p.damping, p.armature, tilt_joint, type, p.pos[0], p.pos[1], p.pos[2], p.quat[0], p.quat[1], p.quat[2],
                p.quat[3], p.size[0], p.size[1], p.size[2], p.condim, face_y, tilt_rad, beta_rad, dy, h, p.condim, side);
  std::string error;
  test::ModelPtr m = test::LoadModelFromString(xml, &error);
  EXPECT_NE(m, nullptr) << error;
  Settled s;
  if (!m) return s;
  test::DataPtr d(mj_makeData(m.get()));
  const int pad = mj_name2id(m.get(), mjOBJ_GEOM, "pad"), face = mj_name2id(m.get(), mjOBJ_GEOM, "face");
  const int frame = mj_name2id(m.get(), mjOBJ_BODY, "face_frame");
  d->ctrl[0] = force_n;
  for (int k = 0; k < 8000; ++k) mj_step(m.get(), d.get());   // 4 s: at rest
  mj_forward(m.get(), d.get());
  const Vec3 o_W(d->xpos[3 * frame], d->xpos[3 * frame + 1], d->xpos[3 * frame + 2]);
  Mat3 R_WF;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R_WF(r, c) = d->xmat[9 * frame + 3 * r + c];
  double lo_x = 1e9, hi_x = -1e9, lo_z = 1e9, hi_z = -1e9;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (!((con.geom1 == pad && con.geom2 == face) || (con.geom1 == face && con.geom2 == pad))) continue;
    mjtNum f[6];
    mj_contactForce(m.get(), d.get(), c, f);
    const Vec3 p_F = R_WF.transpose() * (Vec3(con.pos[0], con.pos[1], con.pos[2]) - o_W);
    s.centre_F += f[0] * p_F;
    s.normal_n += f[0];
    lo_x = std::min(lo_x, p_F.x()), hi_x = std::max(hi_x, p_F.x());
    lo_z = std::min(lo_z, p_F.z()), hi_z = std::max(hi_z, p_F.z());
    ++s.contacts;
  }
  if (s.normal_n > 0.0) s.centre_F /= s.normal_n;
  s.spread_x_m = s.contacts > 0 ? hi_x - lo_x : 0.0;
  s.spread_z_m = s.contacts > 0 ? hi_z - lo_z : 0.0;
  s.pad_F = R_WF.transpose() * (Vec3(d->geom_xpos[3 * pad], d->geom_xpos[3 * pad + 1], d->geom_xpos[3 * pad + 2]) - o_W);
  s.phi_rad = d->qpos[1];
  s.theta_rad = p.tilt ? d->qpos[2] : 0.0;
  s.qvel = 0.0;
  for (int k = 0; k < m->nv; ++k) s.qvel += std::abs(d->qvel[k]);
  return s;
}

double box_half(const PadGeom& p) { return p.size[0]; }

class PadContact : public testing::StrictMujocoTest {};

// The robot's pad geometry: the contact box is on the pad's body, its outer face is the disc's
// face (pad_face_m, the plane the grasp solver puts on the box), it lies inside the disc, and
// the disc itself no longer collides.
TEST_F(PadContact, ContactBoxIsTheDiscsFaceInscribed) {
  const RobotModel& robot = testing::DefaultRobot();
  ASSERT_NE(robot.tools(), nullptr);
  char error[1000] = "";
  test::ModelPtr m(mj_loadXML(robot.mjcf_path.c_str(), nullptr, error, sizeof(error)));
  ASSERT_NE(m, nullptr) << error;
  const ManipulationTools& t = *robot.tools();
  for (const int limb : robot.roles.manipulation) {
    const std::string n = robot.limbs[limb].name;
    const int box = mj_name2id(m.get(), mjOBJ_GEOM, (n + "_pad_contact").c_str());
    const int disc = mj_name2id(m.get(), mjOBJ_GEOM, (n + "_pad").c_str());
    ASSERT_GE(box, 0) << n;
    ASSERT_GE(disc, 0) << n;
    EXPECT_EQ(m->geom_type[box], mjGEOM_BOX);
    EXPECT_EQ(m->geom_bodyid[box], m->geom_bodyid[disc]);
    EXPECT_EQ(m->geom_contype[disc] | m->geom_conaffinity[disc], 0);
    EXPECT_NE(m->geom_contype[box] | m->geom_conaffinity[box], 0);
    EXPECT_EQ(m->geom_condim[box], 4);   // torsional friction: the servo's torque reaches the box
    // Axis-aligned in the pad body; thickness along y; the outer face at side * thickness from
    // the hinge (the pad body's origin), as the disc's.
    EXPECT_NEAR(std::abs(m->geom_quat[4 * box]), 1.0, 1e-12);
    EXPECT_NEAR(2 * m->geom_size[3 * box + 1], t.pad_thickness_m, 1e-12);
    EXPECT_NEAR(m->geom_pos[3 * box + 1] + t.pad_side[limb] * m->geom_size[3 * box + 1], t.pad_side[limb] * t.pad_thickness_m,
                1e-12);
    EXPECT_LE(std::hypot(m->geom_size[3 * box], m->geom_size[3 * box + 2]), t.pad_radius_m + 1e-12);
    // The rubber's tilt: a hinge on the pad's body about T's z through the face's centre.
    const int tilt = mj_name2id(m.get(), mjOBJ_JOINT, (n + "_pad_tilt").c_str());
    ASSERT_GE(tilt, 0) << n;
    EXPECT_EQ(m->jnt_bodyid[tilt], m->geom_bodyid[box]);
    EXPECT_NEAR(m->jnt_axis[3 * tilt + 2], 1.0, 1e-12);
    EXPECT_NEAR(m->jnt_pos[3 * tilt + 1], t.pad_side[limb] * t.pad_thickness_m, 1e-12);
    EXPECT_TRUE(m->jnt_limited[tilt]);
    EXPECT_GT(m->geom_size[3 * box], 0.5 * t.pad_radius_m);
  }
}

TEST_F(PadContact, FlushPadMeetsTheFaceAtSeveralPointsCentredOnThePad) {
  const RobotModel& robot = testing::DefaultRobot();
  char error[1000] = "";
  test::ModelPtr rm(mj_loadXML(robot.mjcf_path.c_str(), nullptr, error, sizeof(error)));
  ASSERT_NE(rm, nullptr) << error;
  const ManipulationTools& t = *robot.tools();
  double worst_centre = 0.0;
  int fewest = 1000, cases = 0;
  for (const int limb : robot.roles.manipulation) {
    const std::string n = robot.limbs[limb].name;
    const PadGeom box = FromRobot(rm.get(), n + "_pad_contact", n + "_pad", n + "_pad_tilt");
    ASSERT_EQ(box.type, mjGEOM_BOX) << n;
    ASSERT_TRUE(box.tilt) << n;
    const double side = t.pad_side[limb];
    for (const double beta_deg : {0.0, 10.0, -25.0}) {
      for (const double tilt_rad : {0.0, 0.02, -0.05}) {
        for (const double force_n : {4.5, 15.0, 35.0}) {
          const Settled s = Settle(box, side, beta_deg * kDeg, force_n, tilt_rad);
          const std::string what = n + " beta " + std::to_string(beta_deg) + " tilt " + std::to_string(tilt_rad) + " F " +
                                   std::to_string(force_n);
          ASSERT_LT(s.qvel, 1e-4) << what;
          EXPECT_GE(s.contacts, 3) << what;
          // The carriage pushes along the pad's normal at beta = 0: the face takes F over the
          // cosine between the push and the face's normal.
          const double normal_n = force_n / (std::cos(beta_deg * kDeg) * std::cos(tilt_rad));
          EXPECT_NEAR(s.normal_n, normal_n, 1e-3 * normal_n) << what;
          // Spread over the pad: along the face and up it, at least the pad's half side.
          EXPECT_GT(s.spread_x_m, box.size[0]) << what;
          EXPECT_GT(s.spread_z_m, box.size[2]) << what;
          // Flush: the hinges turned with the face (their springs' moments are small against F a).
          EXPECT_NEAR(std::abs(s.phi_rad), std::abs(beta_deg) * kDeg, 2e-3) << what;
          // (the face's normal after MJCF's euler x-y-z: z component cos(beta) sin(tilt)).
          EXPECT_NEAR(std::abs(s.theta_rad), std::asin(std::cos(beta_deg * kDeg) * std::abs(std::sin(tilt_rad))), 2e-3)
              << what;
          // Pressure centre: each hinge's spring moment k angle balanced by F times the centre's
          // offset from that hinge's line (flush, the normal's line through the pad's centre
          // passes through both hinges), to 0.3 mm.
          const double expect_x = box.stiffness * std::abs(s.phi_rad) / s.normal_n;
          const double expect_z = box.tilt_stiffness * std::abs(s.theta_rad) / s.normal_n;
          const double dz = std::abs(s.centre_F.z() - s.pad_F.z()), dx = std::abs(s.centre_F.x() - s.pad_F.x());
          EXPECT_NEAR(dz, expect_z, 3e-4) << what;
          EXPECT_NEAR(dx, expect_x, 3e-4) << what;
          worst_centre = std::max(worst_centre, std::hypot(dz - expect_z, dx - expect_x));
          fewest = std::min(fewest, s.contacts);
          ++cases;
        }
      }
    }
  }
  // Why both: the disc as collider meets a face at one point; the box without the tilt hinge
  // (D's one passive joint) meets a face tilted by 0.02 rad at one edge.
  const int limb = robot.roles.manipulation[1];
  const std::string n = robot.limbs[limb].name;
  const PadGeom disc = FromRobot(rm.get(), n + "_pad", n + "_pad", "");
  ASSERT_EQ(disc.type, mjGEOM_CYLINDER);
  const Settled d = Settle(disc, t.pad_side[limb], 10.0 * kDeg, 15.0, 0.0);
  EXPECT_LT(d.contacts, 3);
  const double disc_off = std::hypot(d.centre_F.x() - d.pad_F.x(), d.centre_F.z() - d.pad_F.z());
  const PadGeom rigid = FromRobot(rm.get(), n + "_pad_contact", n + "_pad", "");
  const Settled r = Settle(rigid, t.pad_side[limb], 0.0, 15.0, 0.02);
  EXPECT_LT(r.contacts, 3);
  const double rigid_off = std::hypot(r.centre_F.x() - r.pad_F.x(), r.centre_F.z() - r.pad_F.z());
  std::printf("[figure] pad contact (box %.2f x %.2f cm on two passive hinges): %d cases (faces turned 0, 10, -25 deg, "
              "tilted 0, 0.02, -0.05 rad; 4.5, 15, 35 N), fewest contacts %d, pressure centre within %.3f mm of the "
              "hinges' moment balance; the disc as collider: %d contact(s) (face turned 10 deg), %.1f mm off the pad's "
              "centre; the box on one hinge, face tilted 0.02 rad: %d contact(s), %.1f mm off\n",
              200 * box_half(rigid), 200 * box_half(rigid), cases, fewest, 1e3 * worst_centre, d.contacts, 1e3 * disc_off,
              r.contacts, 1e3 * rigid_off);
}

}  // namespace
}  // namespace alphred::task

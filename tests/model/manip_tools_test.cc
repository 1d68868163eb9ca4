// The manipulation end-effectors (D 5.1, Fig. 5.2) as RobotModel describes them, against the
// compiled MJCF: the tools sit on the manipulation pair, the tibia link of robot.yaml is the
// tibia body together with its tools (MuJoCo's own composite, at any tool angle for the mass
// and CoM), the pads face each other when both hip yaws turn to the faced limb, and the IR
// ray leaves where IrSensors says, along the pad's normal.
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "model/robot_model.h"
#include "testing/mujoco_fixture.h"
#include "tolerances.h"

namespace alphred {
namespace {

class ManipToolsTest : public test::MujocoTest {
 protected:
  Vec3 Xpos(int b) const { return Vec3(data_->xpos + 3 * b); }
  Mat3 Xmat(const mjtNum* m) const {
    Mat3 R;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R(r, c) = m[3 * r + c];
    return R;
  }
  // Mass, CoM (world) and inertia about it (world axes) of bodies b..: MuJoCo's per-body values.
  void Composite(const std::vector<int>& bodies, double* m, Vec3* com, Mat3* I) const {
    *m = 0;
    *com = Vec3::Zero();
    for (int b : bodies) {
      *m += model_->body_mass[b];
      *com += model_->body_mass[b] * Vec3(data_->xipos + 3 * b);
    }
    *com /= *m;
    I->setZero();
    for (int b : bodies) {
      const Mat3 R = Xmat(data_->ximat + 9 * b);
      const Vec3 d = Vec3(data_->xipos + 3 * b) - *com;
      *I += R * Vec3(model_->body_inertia + 3 * b).asDiagonal() * R.transpose() +
            model_->body_mass[b] * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
    }
  }
};

TEST_F(ManipToolsTest, ToolsAreOnTheManipulationPairOnly) {
  const RobotModel p = LoadRobotModel(test::RobotDir("alphred2"));
  Load(p.mjcf_path);
  ASSERT_NE(p.tools(), nullptr);
  const ManipulationTools& t = *p.tools();
  for (int i = 0; i < kNumLimbs; ++i) {
    const bool pair = i == p.roles.manipulation[0] || i == p.roles.manipulation[1];
    EXPECT_EQ(t.On(i), pair) << i;
    EXPECT_EQ(mj_name2id(model_.get(), mjOBJ_BODY, (p.limbs[i].name + "_tool").c_str()) >= 0, pair) << i;
    EXPECT_EQ(p.ir_sensors()->On(i), pair) << i;
    if (!pair) continue;
    const std::string n = p.limbs[i].name;
    const int pad = mj_name2id(model_.get(), mjOBJ_GEOM, (n + "_pad").c_str());
    ASSERT_GE(pad, 0);
    EXPECT_EQ(model_->geom_type[pad], mjGEOM_CYLINDER);
    EXPECT_NEAR(model_->geom_size[3 * pad], t.pad_radius_m, 1e-12);
    EXPECT_NEAR(2 * model_->geom_size[3 * pad + 1], t.pad_thickness_m, 1e-12);
    const int tool = JointId(n + "_tool"), padj = JointId(n + "_pad");
    EXPECT_NEAR(model_->jnt_range[2 * tool], t.range.lo_rad, 1e-12);
    EXPECT_NEAR(model_->jnt_range[2 * tool + 1], t.range.hi_rad, 1e-12);
    EXPECT_NEAR(model_->jnt_range[2 * padj], t.pad_range.lo_rad, 1e-12);
    // The servo turns about the tibia's y (the pitch axis), the pad about T's x: perpendicular.
    EXPECT_NEAR(model_->jnt_axis[3 * tool + 1], 1.0, 1e-12);
    EXPECT_NEAR(model_->jnt_axis[3 * padj + 0], 1.0, 1e-12);
    const int act = mj_name2id(model_.get(), mjOBJ_ACTUATOR, (n + "_tool").c_str());
    EXPECT_NEAR(model_->actuator_forcerange[2 * act + 1], t.torque_nm, 1e-12);
  }
}

// The tibia link (robot.yaml links.tibia) is MuJoCo's tibia, tool and pad together: mass and
// CoM at any tool angle (their CoM is on the servo axis), the inertia at tool angle 0.
TEST_F(ManipToolsTest, TibiaLinkIsTheTibiaWithItsTools) {
  for (const std::string robot : {"alphred2", "alphred2_heavy_feet"}) {
    const RobotModel p = LoadRobotModel(test::RobotDir(robot));
    Load(p.mjcf_path);
    for (int i = 0; i < kNumLimbs; ++i) {
      if (!p.tools()->On(i)) continue;
      const std::string n = p.limbs[i].name;
      const int tib = BodyId(n + "_tibia");
      const std::vector<int> parts = {tib, BodyId(n + "_tool"), BodyId(n + "_pad")};
      for (const double angle : {0.0, 1.2, -2.0}) {
        mj_resetData(model_.get(), data_.get());
        data_->qpos[QposAddress(n + "_tool")] = angle;
        mj_forward(model_.get(), data_.get());
        double m;
        Vec3 com_W;
        Mat3 I_W;
        Composite(parts, &m, &com_W, &I_W);
        const Mat3 R = Xmat(data_->xmat + 9 * tib);
        const Vec3 com_T = R.transpose() * (com_W - Xpos(tib));
        EXPECT_NEAR(m, p.tibia.mass_kg, test::kMassTolKg) << robot << " " << n;
        EXPECT_LT((com_T - p.tibia.com_m).norm(), test::kFkTolM) << robot << " " << n << " angle " << angle;
        if (angle != 0.0) continue;
        const Mat3 I_T = R.transpose() * I_W * R;
        EXPECT_LT((I_T - Mat3(p.tibia.inertia_kgm2.asDiagonal())).cwiseAbs().maxCoeff(), test::kMassTolKg)
            << robot << " " << n << "\n" << I_T;
      }
    }
  }
}

// Turn both tool limbs' hip yaw so their legs point at the faced limb's angle: each pad's
// outward normal points at the other pad (D 5.3: the two side limbs clamp the box between them).
TEST_F(ManipToolsTest, PadsFaceEachOtherTurnedToTheFacedLimb) {
  const RobotModel p = LoadRobotModel(test::RobotDir("alphred2"));
  Load(p.mjcf_path);
  const ManipulationTools& t = *p.tools();
  const double a_f = p.limbs[t.faced_limb].limb_angle_rad;
  mj_resetData(model_.get(), data_.get());
  for (int i : p.roles.manipulation)
    data_->qpos[QposAddress(p.limbs[i].name + "_hip_yaw")] = std::remainder(a_f - p.limbs[i].limb_angle_rad, 2 * M_PI);
  mj_forward(model_.get(), data_.get());
  Vec3 face[2], normal[2];
  for (int k = 0; k < 2; ++k) {
    const int i = p.roles.manipulation[k];
    const int tool = BodyId(p.limbs[i].name + "_tool");
    const Mat3 R = Xmat(data_->xmat + 9 * tool);
    face[k] = Xpos(tool) + R * t.PadFaceCentreT(i);
    normal[k] = R * Vec3(0, t.pad_side[i], 0);   // outward from the pad's face
    // The pad's face in MuJoCo: the geom's far end along its axis.
    const int g = mj_name2id(model_.get(), mjOBJ_GEOM, (p.limbs[i].name + "_pad").c_str());
    const Mat3 Rg = Xmat(data_->geom_xmat + 9 * g);
    const Vec3 far = Vec3(data_->geom_xpos + 3 * g) + model_->geom_size[3 * g + 1] * Rg.col(2) *
                                                          (Rg.col(2).dot(normal[k]) > 0 ? 1.0 : -1.0);
    EXPECT_LT((far - face[k]).norm(), 1e-9) << i;
  }
  for (int k = 0; k < 2; ++k) {
    const Vec3 to_other = (face[1 - k] - face[k]).normalized();
    EXPECT_GT(normal[k].dot(to_other), 0.99) << k;
  }
}

TEST_F(ManipToolsTest, IrRayStartsRecessedBehindThePadAlongItsNormal) {
  const RobotModel p = LoadRobotModel(test::RobotDir("alphred2"));
  Load(p.mjcf_path);
  const ManipulationTools& t = *p.tools();
  const IrSensors& ir = *p.ir_sensors();
  for (int i : p.roles.manipulation) {
    const int site = mj_name2id(model_.get(), mjOBJ_SITE, (p.limbs[i].name + "_ir").c_str());
    ASSERT_GE(site, 0);
    EXPECT_EQ(model_->site_bodyid[site], BodyId(p.limbs[i].name + "_tool"));
    const Vec3 o = ir.OriginT(t.pad_side[i], t.pad_face_m);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(model_->site_pos[3 * site + k], o[k], 1e-12);
    // The site's z axis (the ray) is T's pad_side y: quaternion rotating z onto it.
    mjtNum mat[9];
    mju_quat2Mat(mat, model_->site_quat + 4 * site);
    EXPECT_NEAR(mat[5], t.pad_side[i], 1e-9);   // row y, column z
    // Recess measured along the ray from the origin to the face's plane.
    EXPECT_NEAR(t.pad_side[i] * (t.PadFaceCentreT(i).y() - o.y()), ir.recess_m, 1e-12);
  }
}

}  // namespace
}  // namespace alphred

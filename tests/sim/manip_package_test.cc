// Packages (sim/package.h): a package's mass, centre of mass and inertia in MuJoCo equal the
// uniform box's closed form, D (5.2); each clamped face's force-deflection in a MuJoCo static
// check equals its closed form x = max(F - F_y, 0) / k.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "../testing/default_robot.h"
#include "../testing/mujoco_fixture.h"
#include "model/robot_model.h"
#include "sim/arena.h"
#include "sim/mujoco_robot.h"

namespace alphred::sim {
namespace {

const RobotModel& Params() { return ::alphred::testing::DefaultRobot(); }

PackageConfig Box4(double mass_kg, double yaw_deg) {
  PackageConfig p;
  p.name = "box4";
  p.size_m = {0.31, 0.215, 0.14};   // D Table 5.1, box 4
  p.mass_kg = mass_kg;
  p.pos_W_m = {1.5, 0.3, 0.07};
  p.yaw_deg = yaw_deg;
  return p;
}

using ManipPackageTest = alphred::testing::StrictMujocoTest;

TEST_F(ManipPackageTest, MassAndInertiaAreTheUniformBox) {
  for (const double mass : {0.3, 2.0, 5.0}) {
    for (const double yaw_deg : {0.0, 30.0}) {
      const PackageConfig p = Box4(mass, yaw_deg);
      std::unique_ptr<mjModel, ModelDeleter> m(LoadArena(Params().mjcf_path, {}, GroundConfig{}, {p}));
      std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m.get()));
      mj_forward(m.get(), d.get());
      const int root = mj_name2id(m.get(), mjOBJ_BODY, PackageBodyName(p.name).c_str());
      ASSERT_GE(root, 0);
      double total = 0.0;
      Vec3 com = Vec3::Zero();
      for (int b = 0; b < m->nbody; ++b) {
        if (m->body_rootid[b] != root) continue;
        total += m->body_mass[b];
        com += m->body_mass[b] * Vec3(d->xipos + 3 * b);
      }
      com /= total;
      Mat3 I = Mat3::Zero();
      for (int b = 0; b < m->nbody; ++b) {
        if (m->body_rootid[b] != root) continue;
        Mat3 R;
        for (int r = 0; r < 9; ++r) R(r / 3, r % 3) = d->ximat[9 * b + r];
        const Vec3 r = Vec3(d->xipos + 3 * b) - com;
        I += R * Vec3(m->body_inertia + 3 * b).asDiagonal() * R.transpose() +
             m->body_mass[b] * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
      }
      // Closed form, D (5.2), turned by the yaw.
      const double x = 0.31, y = 0.215, z = 0.14;
      const Vec3 I_P(mass * (y * y + z * z) / 12, mass * (x * x + z * z) / 12, mass * (x * x + y * y) / 12);
      const Mat3 Rz = Eigen::AngleAxisd(yaw_deg * M_PI / 180, Vec3::UnitZ()).toRotationMatrix();
      EXPECT_NEAR(total, mass, 1e-12);
      EXPECT_LT((com - Vec3(1.5, 0.3, 0.07)).norm(), 1e-12);
      EXPECT_LT((I - Rz * I_P.asDiagonal() * Rz.transpose()).cwiseAbs().maxCoeff(), 1e-12 * mass) << "\n" << I;
    }
  }
}

// Squeeze the two faces with F each (equal and opposite, along P's y) on a package on the
// ground, the robot standing 1.5 m away; read the faces' slide joints when static.
double FaceDeflectionM(double squeeze_n, const PackageConfig& p) {
  SimConfig c;
  c.sensors.imu_noise = false;
  c.packages.push_back(p);
  MujocoRobot robot(Params(), c);
  const mjModel* m = robot.model();
  mjData* d = robot.data();
  const std::string n = PackageBodyName(p.name);
  const int face_p = mj_name2id(m, mjOBJ_BODY, (n + "_face_p").c_str());
  const int face_n = mj_name2id(m, mjOBJ_BODY, (n + "_face_n").c_str());
  const double yaw = p.yaw_deg * M_PI / 180;
  const Vec3 y_W(-std::sin(yaw), std::cos(yaw), 0.0);
  for (int k = 0; k < 3; ++k) {
    d->xfrc_applied[6 * face_p + k] = -squeeze_n * y_W[k];
    d->xfrc_applied[6 * face_n + k] = squeeze_n * y_W[k];
  }
  hal::JointCommand hold;
  hold.mode = hal::CommandMode::kPositionPd;
  hold.q_des_rad = robot.sensors().q_rad;
  hold.kp_nm_per_rad.setConstant(150.0);
  hold.kd_nms_per_rad.setConstant(3.0);
  for (int k = 0; k < 1500; ++k) {
    robot.Write(hold);
    robot.Step();
  }
  const double q_p = d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, (n + "_face_p").c_str())]];
  const double q_n = d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, (n + "_face_n").c_str())]];
  EXPECT_NEAR(q_p, q_n, 1e-6);   // symmetric squeeze
  EXPECT_LT(std::abs(d->qvel[m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, (n + "_face_p").c_str())]]), 1e-6);
  return -q_p;   // inward positive
}

TEST_F(ManipPackageTest, FaceForceDeflectionIsThePreloadedSpring) {
  PackageConfig p = Box4(2.0, 20.0);
  p.face_stiffness_npm = 2000.0;
  p.face_yield_n = 15.0;
  for (const double f : {25.0, 35.0, 45.0}) {
    const double closed = (f - p.face_yield_n) / p.face_stiffness_npm;
    EXPECT_NEAR(FaceDeflectionM(f, p), closed, 1e-6) << f;
  }
  // Below the yield force the face stays put (within the travel limit's softness).
  EXPECT_LT(std::abs(FaceDeflectionM(10.0, p)), 2e-4);
  EXPECT_LT(std::abs(FaceDeflectionM(0.0, p)), 2e-4);
}

// A face pushed in to its full travel is still what a pad meets: a ray along -y (and +y) at
// points over the whole face (1 cm inside its edges) hits the plate, not the core. With the
// core's collision box just behind the plates, a pad met the core 4 mm in (the plate's thickness)
// and the face stopped yielding at F_y + 4 mm k (23 N at the defaults), far short of its travel.
TEST_F(ManipPackageTest, AFacePushedToItsFullTravelIsStillTheOutermostSurface) {
  for (const double width : {0.215, 0.31}) {
    PackageConfig p = Box4(2.0, 0.0);
    p.size_m = {0.31, width, 0.14};
    std::unique_ptr<mjModel, ModelDeleter> m(LoadArena(Params().mjcf_path, {}, GroundConfig{}, {p}));
    std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m.get()));
    const std::string n = PackageBodyName(p.name);
    for (const char* face : {"_face_p", "_face_n"})
      d->qpos[m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, (n + face).c_str())]] = -kFaceTravelM;
    mj_forward(m.get(), d.get());
    const int core = mj_name2id(m.get(), mjOBJ_GEOM, n.c_str());
    const int plate_p = mj_name2id(m.get(), mjOBJ_GEOM, (n + "_face_p").c_str());
    const int plate_n = mj_name2id(m.get(), mjOBJ_GEOM, (n + "_face_n").c_str());
    ASSERT_GE(core, 0);
    int hits = 0;
    for (double x = -0.145; x <= 0.1451; x += 0.029) {
      for (double z = 0.01; z <= 0.1301; z += 0.02) {
        for (const int side : {1, -1}) {
          const mjtNum from[3] = {1.5 + x, 0.3 + side * 0.5, z};
          const mjtNum dir[3] = {0.0, -static_cast<double>(side), 0.0};
          int geom = -1;
          const mjtNum dist = mj_ray(m.get(), d.get(), from, dir, nullptr, 1, -1, &geom);
          ASSERT_GT(dist, 0.0);
          EXPECT_EQ(geom, side > 0 ? plate_p : plate_n) << "width " << width << " x " << x << " z " << z << " side " << side;
          EXPECT_NEAR(dist, 0.5 - (0.5 * width - kFaceTravelM), 1e-9);
          ++hits;
        }
      }
    }
    EXPECT_GT(hits, 100);
  }
}

}  // namespace
}  // namespace alphred::sim

// D (5.1) and its inverse against the virtual work of the pad's yaw motion, by finite
// differences of the leg's forward kinematics (F . dx = tau dq1), on random poses of every
// limb; and against MuJoCo's own Jacobian (mj_applyFT) on the robot's MJCF: a force F n at the
// foot site needs the yaw torque that YawTorqueForClampForce says.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "../testing/default_robot.h"
#include "../testing/mujoco_fixture.h"
#include "task/clamp_force.h"
#include "tolerances.h"

namespace alphred::task {
namespace {

using test::kFdRelTol;
using test::kFdStep;

Mat3 RotY(double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); }
Mat3 RotZ(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }

// A pad point rigidly on the tibia: the foot centre plus o_T in the tibia's frame
// (R_BT = R_BL Rz(q1) Ry(q2 + q3), the frame of model/leg_kinematics.h).
Vec3 PadPoint(const LegKinematics& kin, int limb, const Vec3& q, const Vec3& o_T) {
  return kin.FootPosition(limb, q) + kin.R_BL(limb) * RotZ(q[0]) * RotY(q[1] + q[2]) * o_T;
}

struct Pose {
  int limb;
  Vec3 q, o_T, n_B;
};

Pose RandomPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Pose p;
  p.limb = static_cast<int>(rng() % kNumLimbs);
  p.q = Vec3(1.4 * u(rng), 1.4 * u(rng), 0.3 + 2.5 * std::abs(u(rng)));
  p.o_T = Vec3(0.03 * u(rng), 0.05 * u(rng), 0.03 * u(rng));
  p.n_B = Vec3(u(rng), u(rng), 0.5 * u(rng)).normalized();
  return p;
}

TEST(ClampForce, BothModelsObeyTheVirtualWorkOfTheYawMotion) {
  const LegKinematics& kin = testing::DefaultRobot().kinematics();
  std::mt19937 rng(51);
  int checked = 0;
  for (int n = 0; n < 2000; ++n) {
    const Pose p = RandomPose(rng);
    const Vec3 P = PadPoint(kin, p.limb, p.q, p.o_T);
    const ClampGeometry g = ComputeClampGeometry(kin, p.limb, P, p.n_B);
    if (g.status != ClampStatus::kOk) continue;
    // dx/dq1 by central differences of the forward kinematics.
    Vec3 qp = p.q, qm = p.q;
    qp[0] += kFdStep;
    qm[0] -= kFdStep;
    const Vec3 dx = (PadPoint(kin, p.limb, qp, p.o_T) - PadPoint(kin, p.limb, qm, p.o_T)) / (2 * kFdStep);
    const double tau = 0.5 + 5.0 * std::abs(std::uniform_real_distribution<double>(0, 1)(rng));
    ASSERT_NEAR(g.lever_m, dx.norm(), kFdRelTol * dx.norm());
    EXPECT_EQ(g.press_sign, dx.dot(p.n_B) >= 0 ? 1.0 : -1.0);
    // Normal contact: the pad pushes only along n, F |n . dx| = |tau|.
    const ClampResult f_n = ClampForce(g, tau, ClampForceModel::kNormalContact);
    ASSERT_EQ(f_n.status, ClampStatus::kOk);
    EXPECT_NEAR(f_n.value * std::abs(p.n_B.dot(dx)), tau, kFdRelTol * tau);
    // Lever projection (D (5.1) as printed): the force along dx doing the work, f = tau dx / |dx|^2,
    // and its normal part.
    const Vec3 f_lever = tau * dx / dx.squaredNorm();
    const ClampResult f_l = ClampForce(g, -tau, ClampForceModel::kLeverProjection);   // |tau| is used
    ASSERT_EQ(f_l.status, ClampStatus::kOk);
    EXPECT_NEAR(f_l.value, std::abs(f_lever.dot(p.n_B)), kFdRelTol * f_l.value + 1e-12);
    // The inverses give the torque back, and the virtual work's torque for a wanted force.
    const double F = 40.0;
    EXPECT_NEAR(YawTorqueForClampForce(g, F, ClampForceModel::kNormalContact).value, F * std::abs(p.n_B.dot(dx)),
                kFdRelTol * F * dx.norm());
    EXPECT_NEAR(YawTorqueForClampForce(g, F, ClampForceModel::kLeverProjection).value,
                F * dx.squaredNorm() / std::abs(p.n_B.dot(dx)), kFdRelTol * F / g.cos_alpha);
    EXPECT_NEAR(YawTorqueForClampForce(g, f_l.value, ClampForceModel::kLeverProjection).value, tau, 1e-9 * tau);
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(ClampForce, RejectsAlphaNearNinetyDegreesAndPadsOnTheAxis) {
  const RobotModel& robot = testing::DefaultRobot();
  const LegKinematics& kin = robot.kinematics();
  const int limb = robot.roles.manipulation[0];
  const Vec3 q(0.4, 0.3, 1.2);
  const Vec3 P = kin.FootPosition(limb, q);
  Vec3 r = P - kin.p_BH(limb);
  r.z() = 0.0;
  const Vec3 radial = r.normalized();
  const Vec3 t = Vec3::UnitZ().cross(radial);
  // The face normal along the lever: the yaw torque cannot press (alpha = 90 deg).
  EXPECT_EQ(ComputeClampGeometry(kin, limb, P, radial).status, ClampStatus::kAlphaTooLarge);
  // 81 deg: over the 80 deg default; 79 deg: accepted, with cos(alpha) as built.
  const auto at = [&](double deg) {
    const double a = deg * std::numbers::pi / 180.0;
    return ComputeClampGeometry(kin, limb, P, (std::cos(a) * t + std::sin(a) * radial).normalized());
  };
  EXPECT_EQ(at(81.0).status, ClampStatus::kAlphaTooLarge);
  const ClampGeometry g79 = at(79.0);
  ASSERT_EQ(g79.status, ClampStatus::kOk);
  EXPECT_NEAR(g79.cos_alpha, std::cos(79.0 * std::numbers::pi / 180.0), 1e-12);
  EXPECT_EQ(ClampForce(at(81.0), 3.0, ClampForceModel::kLeverProjection).value, 0.0);
  // alpha = 0: both readings agree, F = tau / L.
  const ClampGeometry g0 = at(0.0);
  EXPECT_NEAR(ClampForce(g0, 3.0, ClampForceModel::kLeverProjection).value, 3.0 / g0.lever_m, 1e-12);
  EXPECT_NEAR(ClampForce(g0, 3.0, ClampForceModel::kNormalContact).value, 3.0 / g0.lever_m, 1e-12);
  // A pad on the yaw axis, a normal that is not unit, a NaN.
  EXPECT_EQ(ComputeClampGeometry(kin, limb, kin.p_BH(limb) + Vec3(0, 0, -0.2), t).status, ClampStatus::kPadOnYawAxis);
  EXPECT_EQ(ComputeClampGeometry(kin, limb, P, 2.0 * t).status, ClampStatus::kInvalidInput);
  EXPECT_EQ(ComputeClampGeometry(kin, limb, Vec3(NAN, 0, 0), t).status, ClampStatus::kInvalidInput);
  EXPECT_EQ(ClampForce(g0, NAN, ClampForceModel::kNormalContact).status, ClampStatus::kInvalidInput);
  EXPECT_EQ(YawTorqueForClampForce(g0, -1.0, ClampForceModel::kNormalContact).status, ClampStatus::kInvalidInput);
}

// MuJoCo's static check: the joint torques that hold a force F n on the foot site are
// -J^T (F n) (mj_applyFT's generalized force, negated); the hip-yaw entry is the torque the
// normal-contact reading asks for.
class ClampForceMujoco : public testing::StrictMujocoTest {};

TEST_F(ClampForceMujoco, YawTorqueMatchesMujocosJacobianAtTheFootSite) {
  const RobotModel& robot = testing::DefaultRobot();
  char error[1000] = "";
  mjModel* m = mj_loadXML(robot.mjcf_path.c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(m, nullptr) << error;
  mjData* d = mj_makeData(m);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int checked = 0;
  double worst = 0.0;
  for (int n = 0; n < 200; ++n) {
    const int limb = robot.roles.manipulation[n % 2];
    const std::string name = robot.limbs[limb].name;
    const Vec3 q(1.4 * u(rng), 1.2 * u(rng), 0.3 + 2.5 * std::abs(u(rng)));
    mj_resetData(m, d);
    const int joints[3] = {mj_name2id(m, mjOBJ_JOINT, (name + "_hip_yaw").c_str()),
                           mj_name2id(m, mjOBJ_JOINT, (name + "_hip_pitch").c_str()),
                           mj_name2id(m, mjOBJ_JOINT, (name + "_knee").c_str())};
    for (int j = 0; j < 3; ++j) d->qpos[m->jnt_qposadr[joints[j]]] = q[j];
    mj_kinematics(m, d);
    mj_comPos(m, d);   // mj_applyFT's Jacobian reads subtree_com
    const int base = m->jnt_bodyid[mj_name2id(m, mjOBJ_JOINT, "root")];
    const Vec3 p_WB(d->xpos[3 * base], d->xpos[3 * base + 1], d->xpos[3 * base + 2]);
    Mat3 R_WB;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R_WB(r, c) = d->xmat[9 * base + 3 * r + c];
    const int site = mj_name2id(m, mjOBJ_SITE, (name + "_foot").c_str());
    const Vec3 p_W(d->site_xpos[3 * site], d->site_xpos[3 * site + 1], d->site_xpos[3 * site + 2]);
    const Vec3 n_B = Vec3(u(rng), u(rng), 0.3 * u(rng)).normalized();
    const ClampGeometry g = ComputeClampGeometry(robot.kinematics(), limb, R_WB.transpose() * (p_W - p_WB), n_B);
    if (g.status != ClampStatus::kOk) continue;
    const double F = 30.0;
    // The box pushes back on the pad: -F n (world frame for MuJoCo).
    const Vec3 f_W = -F * (R_WB * n_B);
    double force[3] = {f_W.x(), f_W.y(), f_W.z()}, torque[3] = {0, 0, 0};
    double point[3] = {p_W.x(), p_W.y(), p_W.z()};
    std::vector<mjtNum> qfrc(m->nv, 0.0);
    mj_applyFT(m, d, force, torque, point, m->site_bodyid[site], qfrc.data());
    const double tau_yaw = -qfrc[m->jnt_dofadr[joints[0]]];   // what the actuator must add
    const double ours = YawTorqueForClampForce(g, F, ClampForceModel::kNormalContact).value;
    EXPECT_NEAR(std::abs(tau_yaw), ours, 1e-9);
    worst = std::max(worst, std::abs(std::abs(tau_yaw) - ours));
    EXPECT_EQ(tau_yaw >= 0 ? 1.0 : -1.0, g.press_sign);
    ++checked;
  }
  EXPECT_GT(checked, 100);
  std::printf("[figure] clamp (5.1) inverse, normal contact, vs MuJoCo mj_applyFT on %d poses: max |diff| %.1e N m\n",
              checked, worst);
  mj_deleteData(d);
  mj_deleteModel(m);
}

}  // namespace
}  // namespace alphred::task

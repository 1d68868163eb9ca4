// The mass estimators of task/mass_estimator.h: (1) on a known pose against torques written in
// closed form from the leg's geometry (lever arms of the weight about the hip-pitch and knee
// axes, of the clamp force about the yaw axis); (2) on the robot's MJCF, with the joint torques
// that hold point masses (the box's weight, shared by the feet) and the clamp forces still
// computed by MuJoCo (qfrc_bias for the limbs' gravity, mj_applyFT for the forces), noise added.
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
#include "task/mass_estimator.h"
#include "tolerances.h"

namespace alphred::task {
namespace {

using test::kExactTol;
using test::kMassRelTol;

// The joint-side torques that hold limb `limb` at q (body level, B = W attitude) with the box
// pressing down m g / 2 at the foot and back with F along the pitch axis (alpha = 0):
//   yaw:   F rho s      (rho = l0 + l1 cos q2 + l2 cos(q2 + q3), the lever; s = +1 for n = t)
//   pitch: -(m g / 2)(l1 cos q2 + l2 cos(q2 + q3))     (the weight's horizontal arm)
//   knee:  -(m g / 2) l2 cos(q2 + q3)
Vec3 ClosedFormLoadTorques(const LinkLengths& l, const Vec3& q, double m, double F, double s) {
  const double arm_knee = l.tibia_m * std::cos(q[1] + q[2]);
  const double arm_pitch = l.femur_m * std::cos(q[1]) + arm_knee;
  const double rho = l.yaw_to_pitch_m + arm_pitch;
  const double w = 0.5 * m * kGravity;
  return Vec3(F * rho * s, -w * arm_pitch, -w * arm_knee);
}

GripperLimbSample Sample(const RobotModel& robot, const LegDynamics& dyn, int limb, const Vec3& q, const Vec3& tau_load,
                         double s, const Vec3& g_B) {
  const LegKinematics& kin = robot.kinematics();
  GripperLimbSample out;
  out.limb = limb;
  out.q_rad = q;
  out.tau_nm = dyn.Gravity(limb, q, g_B) + tau_load;
  out.J_BP = kin.Jacobian(limb, q);
  // t = d p / d q1 direction: the limb frame's y turned by q1.
  out.n_B = s * (kin.R_BL(limb) * Vec3(-std::sin(q[0]), std::cos(q[0]), 0.0));
  return out;
}

TEST(MassEstimator, KnownPoseClosedForm) {
  const RobotModel& robot = testing::DefaultRobot();
  const LegDynamics dyn(robot);
  const Vec3 g_B(0, 0, -kGravity);
  const auto [a, b] = robot.roles.manipulation;
  const Vec3 qa(0.9, 0.4, 1.1), qb(-0.9, 0.4, 1.1);
  for (double m : {0.0, 0.5, 2.0, 3.0}) {
    const double F = 35.0;
    const std::array<GripperLimbSample, 2> limbs{
        Sample(robot, dyn, a, qa, ClosedFormLoadTorques(robot.link_lengths, qa, m, F, 1.0), 1.0, g_B),
        Sample(robot, dyn, b, qb, ClosedFormLoadTorques(robot.link_lengths, qb, m, F, -1.0), -1.0, g_B)};
    const MassEstimate pitch = HipPitchMassEstimate(dyn, limbs, g_B, F);
    ASSERT_EQ(pitch.status, MassEstimateStatus::kOk);
    EXPECT_NEAR(pitch.mass_kg, m, kExactTol);
    EXPECT_NEAR(pitch.residual_rms_nm, 0.0, kExactTol);
    for (bool split : {false, true}) {
      const MassEstimate ls = LeastSquaresMassEstimate(dyn, limbs, g_B, split);
      ASSERT_EQ(ls.status, MassEstimateStatus::kOk);
      EXPECT_NEAR(ls.mass_kg, m, kExactTol);
      EXPECT_NEAR(ls.clamp_force_n, F, 1e-8);
      EXPECT_NEAR(ls.residual_rms_nm, 0.0, kExactTol);
      if (split && m > 0) {
        EXPECT_NEAR(ls.weight_split, 0.0, kExactTol);
      }
    }
  }
}

TEST(MassEstimator, DegenerateAndInvalidInputs) {
  const RobotModel& robot = testing::DefaultRobot();
  const LegDynamics dyn(robot);
  const Vec3 g_B(0, 0, -kGravity);
  const auto [a, b] = robot.roles.manipulation;
  // Feet straight under the hip-pitch axes (q2 = 90 deg, q3 = 0): the weight has no moment
  // about the pitch or knee axes.
  const Vec3 q(0.5, std::numbers::pi / 2, 0.0);
  const std::array<GripperLimbSample, 2> limbs{
      Sample(robot, dyn, a, q, ClosedFormLoadTorques(robot.link_lengths, q, 2.0, 30.0, 1.0), 1.0, g_B),
      Sample(robot, dyn, b, q, ClosedFormLoadTorques(robot.link_lengths, q, 2.0, 30.0, 1.0), 1.0, g_B)};
  EXPECT_EQ(HipPitchMassEstimate(dyn, limbs, g_B, 30.0).status, MassEstimateStatus::kDegeneratePose);
  EXPECT_EQ(LeastSquaresMassEstimate(dyn, limbs, g_B, false).status, MassEstimateStatus::kDegeneratePose);
  auto bad = limbs;
  bad[1].tau_nm.x() = NAN;
  EXPECT_EQ(HipPitchMassEstimate(dyn, bad, g_B, 30.0).status, MassEstimateStatus::kInvalidInput);
  EXPECT_EQ(LeastSquaresMassEstimate(dyn, bad, g_B, true).status, MassEstimateStatus::kInvalidInput);
  bad = limbs;
  bad[0].limb = 7;
  EXPECT_EQ(LeastSquaresMassEstimate(dyn, bad, g_B, true).status, MassEstimateStatus::kInvalidInput);
}

// MuJoCo's statics of the real robot: the torques that hold the pose with the box's weight at
// the two manipulation feet (shares 1/2 +- s) and the clamp forces along the line between them.
class MassEstimatorMujoco : public testing::StrictMujocoTest {};

TEST_F(MassEstimatorMujoco, RecoversPointMassesFromMujocosStaticTorquesWithNoise) {
  const RobotModel& robot = testing::DefaultRobot();
  const LegDynamics dyn(robot);
  char error[1000] = "";
  mjModel* m = mj_loadXML(robot.mjcf_path.c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(m, nullptr) << error;
  mjData* d = mj_makeData(m);
  const int base = m->jnt_bodyid[mj_name2id(m, mjOBJ_JOINT, "root")];
  const int root_q = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "root")];
  std::mt19937 rng(2026);
  std::normal_distribution<double> noise(0.0, 0.1);   // N m per sample, on every joint
  constexpr int kPauseSamples = 200;                  // a 0.2 s pause at 1 kHz, averaged
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int cases = 0;
  double worst_ls = 0.0, worst_hp = 0.0, worst_f = 0.0;
  for (double mass : {0.5, 1.0, 2.0, 3.0}) {
    for (int trial = 0; trial < 3; ++trial) {
      const double F = 20.0 + 20.0 * std::abs(u(rng)), split = trial == 2 ? 0.08 : 0.0;
      mj_resetData(m, d);
      // Lying on the belly, tilted a little.
      const Eigen::Quaterniond quat(Eigen::AngleAxisd(0.05 * u(rng), Vec3::UnitX()) *
                                    Eigen::AngleAxisd(0.05 * u(rng), Vec3::UnitY()) *
                                    Eigen::AngleAxisd(u(rng), Vec3::UnitZ()));
      d->qpos[root_q + 2] = 0.1;
      d->qpos[root_q + 3] = quat.w();
      d->qpos[root_q + 4] = quat.x();
      d->qpos[root_q + 5] = quat.y();
      d->qpos[root_q + 6] = quat.z();
      std::array<Vec3, 2> q;
      std::array<std::array<int, 3>, 2> dof;
      std::array<int, 2> site;
      for (int k = 0; k < 2; ++k) {
        const int limb = robot.roles.manipulation[k];
        const std::string name = robot.limbs[limb].name;
        q[k] = Vec3(0.3 * u(rng) + (k == 0 ? 0.8 : -0.8), 0.2 + 0.4 * std::abs(u(rng)), 0.8 + 0.8 * std::abs(u(rng)));
        const char* joints[3] = {"_hip_yaw", "_hip_pitch", "_knee"};
        for (int j = 0; j < 3; ++j) {
          const int id = mj_name2id(m, mjOBJ_JOINT, (name + joints[j]).c_str());
          d->qpos[m->jnt_qposadr[id]] = q[k][j];
          dof[k][j] = m->jnt_dofadr[id];
        }
        site[k] = mj_name2id(m, mjOBJ_SITE, (name + "_foot").c_str());
      }
      mj_forward(m, d);   // qfrc_bias at rest: gravity only
      Mat3 R_WB;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) R_WB(r, c) = d->xmat[9 * base + 3 * r + c];
      std::array<Vec3, 2> p_W;
      for (int k = 0; k < 2; ++k)
        p_W[k] = Vec3(d->site_xpos[3 * site[k]], d->site_xpos[3 * site[k] + 1], d->site_xpos[3 * site[k] + 2]);
      // The faces: normal to the line between the pads, horizontal.
      Vec3 n0 = p_W[1] - p_W[0];
      n0.z() = 0.0;
      n0.normalize();
      const std::array<Vec3, 2> n_W{n0, -n0};
      std::vector<mjtNum> qfrc(m->nv, 0.0);
      const double weight = mass * kGravity;
      for (int k = 0; k < 2; ++k) {
        const double share = k == 0 ? 0.5 + split : 0.5 - split;
        const Vec3 f = Vec3(0, 0, -share * weight) - F * n_W[k];   // on the pad
        double force[3] = {f.x(), f.y(), f.z()}, torque[3] = {0, 0, 0};
        double point[3] = {p_W[k].x(), p_W[k].y(), p_W[k].z()};
        mj_applyFT(m, d, force, torque, point, m->site_bodyid[site[k]], qfrc.data());
      }
      const Vec3 g_B = R_WB.transpose() * Vec3(0, 0, -kGravity);
      std::array<GripperLimbSample, 2> limbs;
      for (int k = 0; k < 2; ++k) {
        const int limb = robot.roles.manipulation[k];
        limbs[k].limb = limb;
        limbs[k].q_rad = q[k];
        limbs[k].J_BP = robot.kinematics().Jacobian(limb, q[k]);
        limbs[k].n_B = R_WB.transpose() * n_W[k];
        Vec3 mean = Vec3::Zero();
        for (int s = 0; s < kPauseSamples; ++s)
          for (int j = 0; j < 3; ++j) mean[j] += d->qfrc_bias[dof[k][j]] - qfrc[dof[k][j]] + noise(rng);
        limbs[k].tau_nm = mean / kPauseSamples;
      }
      const MassEstimate ls = LeastSquaresMassEstimate(dyn, limbs, g_B, split != 0.0);
      ASSERT_EQ(ls.status, MassEstimateStatus::kOk);
      EXPECT_NEAR(ls.mass_kg, mass, kMassRelTol * mass) << "least squares, F " << F << " split " << split;
      EXPECT_NEAR(ls.clamp_force_n, F, 0.05 * F);
      worst_ls = std::max(worst_ls, std::abs(ls.mass_kg - mass) / mass);
      worst_f = std::max(worst_f, std::abs(ls.clamp_force_n - F) / F);
      if (split == 0.0) {
        const MassEstimate hp = HipPitchMassEstimate(dyn, limbs, g_B, F);
        ASSERT_EQ(hp.status, MassEstimateStatus::kOk);
        worst_hp = std::max(worst_hp, std::abs(hp.mass_kg - mass) / mass);
        EXPECT_NEAR(hp.mass_kg, mass, kMassRelTol * mass) << "hip pitch, F " << F;
      } else {
        EXPECT_NEAR(ls.weight_split, split, 0.02);
      }
      ++cases;
    }
  }
  EXPECT_EQ(cases, 12);
  std::printf("[figure] mass on MuJoCo statics, 0.5-3 kg, noise 0.1 N m x 200 samples: least squares max error %.2f %%"
              " (clamp force %.2f %%), hip pitch max error %.2f %%\n",
              100 * worst_ls, 100 * worst_f, 100 * worst_hp);
  mj_deleteData(d);
  mj_deleteModel(m);
}

}  // namespace
}  // namespace alphred::task

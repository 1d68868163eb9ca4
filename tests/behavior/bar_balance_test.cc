// BarBalance against closed forms: a body at rest over two bars (four end points) gets its
// weight split by the lever rule along the bars; the wrench equals the PD's within the
// regularization's bias; the friction pyramid holds under a large horizontal demand; and the
// stance torques are the virtual work of the contact wrench (finite differences of the
// foot's position and the tibia's attitude along the MJCF's joint chain).
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "behavior/bar_balance.h"
#include "core/so3.h"

namespace alphred {
namespace {

const RobotModel& Model() {
  static const RobotModel model = LoadRobotModel(ALPHRED_SOURCE_DIR "/robots/alphred2");
  return model;
}

// Two bars of half span h, centred at (+-a, 0), lying along y.
BalanceContacts Rectangle(double a, double h) {
  BalanceContacts c;
  c.Add(0, Vec3(a, -h, 0));
  c.Add(0, Vec3(a, h, 0));
  c.Add(2, Vec3(-a, -h, 0));
  c.Add(2, Vec3(-a, h, 0));
  return c;
}

TEST(BarBalance, SplitsTheWeightByTheLeverRuleAlongTheBars) {
  BarBalance bal(Model());
  const double a = 0.3, h = 0.1025, d = 0.04;
  BalanceState x;
  x.c_W_m = Vec3(0.0, d, 0.4);
  BalanceTarget ref;
  ref.c_ref_W_m = x.c_W_m;
  LimbArray3 feet{Vec3(a, 0, 0.02), Vec3::Zero(), Vec3(-a, 0, 0.02), Vec3::Zero()};
  const BalanceResult& r = bal.Solve(x, ref, Rectangle(a, h), {1, 1, 1, 1}, feet);
  ASSERT_TRUE(r.ok);
  const double mg = Model().total_mass_kg * kGravity;
  // Lever rule per bar (each carries mg / 2 by symmetry): ends at -h and +h.
  const double f_lo = mg / 4 * (1 - d / h), f_hi = mg / 4 * (1 + d / h);
  EXPECT_NEAR(r.f_W_n[0].z(), f_lo, 0.3);
  EXPECT_NEAR(r.f_W_n[1].z(), f_hi, 0.3);
  EXPECT_NEAR(r.f_W_n[2].z(), f_lo, 0.3);
  EXPECT_NEAR(r.f_W_n[3].z(), f_hi, 0.3);
  // Per foot: the force and its moment about the foot centre.
  EXPECT_NEAR(r.F_W_n[0].z(), mg / 2, 0.3);
  const Vec3 M0 = (Vec3(a, -h, 0) - feet[0]).cross(r.f_W_n[0]) + (Vec3(a, h, 0) - feet[0]).cross(r.f_W_n[1]);
  EXPECT_LT((r.M_W_nm[0] - M0).norm(), 1e-9);
}

TEST(BarBalance, KeepsEveryForceInsideTheFrictionPyramid) {
  BarBalanceConfig cfg;
  BarBalance bal(Model(), cfg);
  BalanceState x;
  x.c_W_m = Vec3(0.0, 0.0, 0.4);
  x.v_W_mps = Vec3(2.0, -1.5, 0.0);   // a large push: the PD asks for more than friction gives
  BalanceTarget ref;
  ref.c_ref_W_m = Vec3(0.0, 0.0, 0.4);
  LimbArray3 feet{};
  const BalanceResult& r = bal.Solve(x, ref, Rectangle(0.3, 0.1), {1, 1, 1, 1}, feet);
  ASSERT_TRUE(r.ok);
  for (int k = 0; k < 4; ++k) {
    const Vec3& f = r.f_W_n[k];
    EXPECT_LE(std::abs(f.x()), cfg.mu * f.z() + 1e-6);
    EXPECT_LE(std::abs(f.y()), cfg.mu * f.z() + 1e-6);
    EXPECT_GE(f.z(), cfg.fz_min_n - 1e-6);
  }
}

TEST(BarBalance, UnloadedLimbCarriesNothing) {
  BarBalance bal(Model());
  BalanceState x;
  x.c_W_m = Vec3(0.0, 0.0, 0.4);
  BalanceTarget ref;
  ref.c_ref_W_m = x.c_W_m;
  LimbArray3 feet{};
  const BalanceResult& r = bal.Solve(x, ref, Rectangle(0.3, 0.1), {1, 1, 0, 1}, feet);
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.F_W_n[2].norm(), 0.0, 1e-6);
}

// tau . dq = -(F . dp + M . dtheta) for a small joint motion (virtual work).
TEST(BarBalance, StanceTorqueIsTheVirtualWorkOfTheContactWrench) {
  const RobotModel& m = Model();
  BarBalance bal(m);
  BalanceState x;
  x.c_W_m = Vec3(0.02, -0.01, 0.4);
  BalanceTarget ref;
  ref.c_ref_W_m = Vec3(0.0, 0.0, 0.4);
  const int limb = m.roles.biped_stance[0];
  const Vec3 q(0.1, 0.5, 1.2);
  const Vec3 foot_B = m.kinematics().FootPosition(limb, q);
  LimbArray3 feet{};
  feet[limb] = foot_B;
  BalanceContacts c;
  c.Add(limb, foot_B + Vec3(0.05, -0.09, -0.02));
  c.Add(limb, foot_B + Vec3(-0.05, 0.09, -0.02));
  bal.Solve(x, ref, c, {1, 1, 1, 1}, feet);
  const Mat3 R_WB = Mat3::Identity();
  const Vec3 tau = bal.StanceTorque(limb, q, R_WB);
  auto R_tib = [&](const Vec3& qq) {
    return Mat3(Eigen::AngleAxisd(m.limbs[limb].limb_angle_rad + qq[0], Vec3::UnitZ()) *
                Eigen::AngleAxisd(qq[1] + qq[2], Vec3::UnitY()));
  };
  const double eps = 1e-6;
  for (int j = 0; j < 3; ++j) {
    Vec3 dq = Vec3::Zero();
    dq[j] = eps;
    const Vec3 dp = (m.kinematics().FootPosition(limb, q + dq) - m.kinematics().FootPosition(limb, q - dq)) / (2 * eps);
    const Vec3 dth = Log(R_tib(q - dq).transpose() * R_tib(q + dq)) / (2 * eps);
    const Vec3 dth_B = R_tib(q) * dth;
    const double expected = -(bal.result().F_W_n[limb].dot(dp) + bal.result().M_W_nm[limb].dot(dth_B));
    EXPECT_NEAR(tau[j], expected, 1e-5) << "joint " << j;
  }
}

}  // namespace
}  // namespace alphred

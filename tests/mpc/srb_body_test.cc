// The MPC's rigid body set per request (MpcInput::body, what MpcStance::SetBody sends): an MPC
// built for the robot and handed a heavier body at run time plans the same forces as an MPC
// constructed with that body's mass and inertia from the start; and the inertia with products
// (a package off the body's axes) enters the model as its exact inverse.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include <Eigen/LU>

#include "mpc/mpc_solver.h"
#include "mpc_test_util.h"
#include "mpc_tolerances.h"

namespace alphred::mpc {
namespace {

// A body 2 kg heavier with another (diagonal) inertia: what the payload code would hand over
// for a box centred over the CoM.
SrbParams HeavierBody(const MpcConfig& config) {
  SrbParams b = RobotSrbParams(config);
  b.mass_kg += 2.0;
  b.inertia_kgm2 += Vec3(0.05, 0.07, 0.03);
  return b;
}

// The same body as a config: mass and inertia as given, no yaw reduction on top.
MpcConfig ConfigWithBody(MpcConfig config, const SrbParams& b) {
  config.mass_kg = b.mass_kg;
  config.inertia_kgm2 = b.inertia_kgm2;
  config.reduce_yaw_inertia = false;
  return config;
}

class SrbBodyCase : public ::testing::TestWithParam<MpcForm> {};

TEST_P(SrbBodyCase, BodySetAtRunTimePlansAsAnMpcBuiltWithIt) {
  const RobotModel robot = testing::TestRobot();
  const LegDynamics dyn(robot);
  MpcConfig config = MakeMpcConfig(robot);
  config.form = GetParam();
  config.deadline_us = 1e12;
  const SrbParams body = HeavierBody(config);
  Mpc with_robot(config);
  Mpc built_with_body(ConfigWithBody(config, body));
  // The first MPC has planned for the robot alone before (its warm start is the robot's).
  for (int n = 0; n < 3; ++n) {
    const MpcInput before = testing::TrotInput(robot, &dyn, config, 0.01 * n, 0.1);
    ASSERT_EQ(with_robot.Solve(before).status, MpcStatus::kOk);
  }
  double worst = 0.0;
  for (int n = 0; n < 5; ++n) {
    MpcInput input = testing::TrotInput(robot, &dyn, config, 0.05 + 0.02 * n, n % 2 ? 0.5 : 0.0);
    const MpcResult reference = built_with_body.Solve(input);
    input.body_from_input = true;
    input.body = body;
    const MpcResult set = with_robot.Solve(input);
    ASSERT_EQ(set.status, MpcStatus::kOk);
    ASSERT_EQ(reference.status, MpcStatus::kOk);
    double max_diff = 0.0;
    for (int k = 0; k < set.horizon; ++k)
      for (int i = 0; i < kNumLimbs; ++i) max_diff = std::max(max_diff, (set.f_pred[k][i] - reference.f_pred[k][i]).cwiseAbs().maxCoeff());
    EXPECT_LE(max_diff, 1e-9) << "step " << n;
    worst = std::max(worst, max_diff);
  }
  std::printf("[figure] MPC (%s) with the body set per request vs built with it: max force difference %.1e N\n",
              std::string(ToString(config.form)).c_str(), worst);
  // The body's weight shows: standing forces sum to (m + 2 kg) g, not m g.
  MpcInput stand = testing::TrotInput(robot, &dyn, config, 0.05, 0.0);
  double fz_robot = 0.0, fz_body = 0.0;
  const MpcResult r0 = with_robot.Solve(stand);
  stand.body_from_input = true;
  stand.body = body;
  const MpcResult r1 = with_robot.Solve(stand);
  for (int i = 0; i < kNumLimbs; ++i) {
    fz_robot += r0.f_W[i].z();
    fz_body += r1.f_W[i].z();
  }
  EXPECT_GT(fz_body - fz_robot, 0.5 * 2.0 * kGravity);
}

INSTANTIATE_TEST_SUITE_P(Forms, SrbBodyCase, ::testing::Values(MpcForm::kDirect, MpcForm::kIndirect));

TEST(SrbBody, RobotAloneIsTheConfigsBodyBitForBit) {
  const RobotModel robot = testing::TestRobot();
  const MpcConfig config = MakeMpcConfig(robot);
  MpcInput input;
  const SrbParams a = RequestSrbParams(config, input);
  EXPECT_EQ(a.mass_kg, config.mass_kg);
  EXPECT_EQ(a.inertia_kgm2, Vec3(config.inertia_kgm2.x(), config.inertia_kgm2.y(), config.EffectiveYawInertia()));
  EXPECT_EQ(a.inertia_products_kgm2, Vec3::Zero());
}

TEST(SrbBody, ProductsOfInertiaEnterAsTheExactInverse) {
  SrbParams p;
  p.mass_kg = 20.0;
  p.inertia_kgm2 = Vec3(0.95, 1.45, 0.8);
  p.inertia_products_kgm2 = Vec3(0.01, -0.04, 0.02);
  const double yaw = 0.7;
  const SrbLinearization lin = Linearize(p, yaw);
  // I_W built independently: the yaw rotation of the full matrix written out here.
  Mat3 I_B;
  I_B << 0.95, 0.01, -0.04, 0.01, 1.45, 0.02, -0.04, 0.02, 0.8;
  const Mat3 Rz = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  EXPECT_LT((lin.I_W_inv * (Rz * I_B * Rz.transpose()) - Mat3::Identity()).cwiseAbs().maxCoeff(), testing::kModelTol);
  // And a body that is not a body: rejected by the validity check and by IsFinite.
  SrbBody bad{p, Vec3::Zero()};
  EXPECT_TRUE(IsValidSrbBody(bad));
  bad.params.inertia_products_kgm2 = Vec3(2.0, 0.0, 0.0);   // |Ixy| > sqrt(Ixx Iyy): not positive definite
  EXPECT_FALSE(IsValidSrbBody(bad));
  bad.params = p;
  bad.params.mass_kg = 0.0;
  EXPECT_FALSE(IsValidSrbBody(bad));
  MpcInput input;
  input.body_from_input = true;
  input.body.mass_kg = 0.0;
  input.body.inertia_kgm2 = p.inertia_kgm2;
  EXPECT_FALSE(IsFinite(input, 1));
}

}  // namespace
}  // namespace alphred::mpc

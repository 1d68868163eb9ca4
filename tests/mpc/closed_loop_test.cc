// Closed loop without MuJoCo: the MPC's first-stage forces drive the SRB plant (SrbStep,
// re-linearized at the true yaw and CoM every 1 ms, massless legs) for 2 s. Converging to
// the command checks the signs of every term (forces, moments, gravity, reference, yaw).
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "mpc/mpc_solver.h"
#include "mpc_test_util.h"
#include "mpc_tolerances.h"

namespace alphred::mpc {
namespace {

struct LoopOutcome {
  Vec3 mean_v_last_half_s = Vec3::Zero();   // mean world velocity over the last 0.5 s
  double mean_z_last_half_s = 0.0;
  double max_abs_roll_pitch = 0.0;
  double mean_yaw_rate_last_half_s = 0.0;
  long failures = 0;
};

LoopOutcome RunLoop(MpcForm form, SyntheticGaitKind kind, const ReferenceCommand& cmd, double push_vy) {
  const RobotModel robot = testing::TestRobot();
  const LegDynamics dyn(robot);
  MpcConfig config = MakeMpcConfig(robot);
  config.form = form;
  config.deadline_us = 1e9;
  SyntheticGaitParams gp;
  gp.kind = kind;
  SyntheticGait gait(robot, config, gp, &dyn);
  Mpc mpc(config);
  const SrbParams plant{config.mass_kg,
                        Vec3(config.inertia_kgm2.x(), config.inertia_kgm2.y(),
                             config.EffectiveYawInertia()),
                        config.gravity_mps2};
  StateVec x = testing::StandingState(cmd.height_m);
  x[kVel + 1] = push_vy;
  const double dt_ctrl = 0.004, dt_plant = 0.001, duration = 2.0;
  LoopOutcome out;
  int samples = 0;
  MpcInput input;
  MpcResult r;
  for (int s = 0; s * dt_ctrl < duration - 1e-9; ++s) {
    const double t = s * dt_ctrl;
    gait.Fill(t, x, cmd, &input);
    mpc.Solve(input, &r);
    for (int sub = 0; sub < 4; ++sub) {
      ContactArray stance;
      for (int i = 0; i < kNumLimbs; ++i) stance[i] = gait.InStance(i, t + sub * dt_plant);
      LimbArray3 f = r.f_W;
      for (int i = 0; i < kNumLimbs; ++i) {
        if (!stance[i]) f[i].setZero();   // the plant's own contacts decide
      }
      x = SrbStep(plant, x, stance, input.p_WF[0], f, dt_plant);
    }
    out.max_abs_roll_pitch =
        std::max(out.max_abs_roll_pitch, x.segment<2>(kTheta).cwiseAbs().maxCoeff());
    if (t >= duration - 0.5) {
      out.mean_v_last_half_s += x.segment<3>(kVel);
      out.mean_z_last_half_s += x[kPos + 2];
      out.mean_yaw_rate_last_half_s += x[kOmega + 2];
      ++samples;
    }
  }
  out.mean_v_last_half_s /= samples;
  out.mean_z_last_half_s /= samples;
  out.mean_yaw_rate_last_half_s /= samples;
  out.failures = r.total_failures;
  return out;
}

class ClosedLoop : public ::testing::TestWithParam<MpcForm> {};

TEST_P(ClosedLoop, StandingRecoversFromALateralPush) {
  ReferenceCommand cmd;
  const LoopOutcome o = RunLoop(GetParam(), SyntheticGaitKind::kStand, cmd, 0.3);
  EXPECT_EQ(o.failures, 0);
  EXPECT_LE(o.mean_v_last_half_s.head<2>().norm(), testing::kClosedLoopVelTol);
  EXPECT_NEAR(o.mean_z_last_half_s, cmd.height_m, testing::kClosedLoopHeightTol);
  EXPECT_LE(o.max_abs_roll_pitch, 0.2);
}

TEST_P(ClosedLoop, TrotConvergesToTheCommandedVelocity) {
  ReferenceCommand cmd;
  cmd.velocity.vx_mps = 0.4;
  const LoopOutcome o = RunLoop(GetParam(), SyntheticGaitKind::kTrot, cmd, 0.0);
  EXPECT_EQ(o.failures, 0);
  EXPECT_NEAR(o.mean_v_last_half_s.x(), 0.4, testing::kClosedLoopVelTol);
  EXPECT_NEAR(o.mean_v_last_half_s.y(), 0.0, testing::kClosedLoopVelTol);
  EXPECT_NEAR(o.mean_z_last_half_s, cmd.height_m, testing::kClosedLoopHeightTol);
  EXPECT_LE(o.max_abs_roll_pitch, 0.2);
}

TEST_P(ClosedLoop, TrotTurnsAtTheCommandedYawRate) {
  ReferenceCommand cmd;
  cmd.velocity.vx_mps = 0.2;
  cmd.velocity.yaw_rate_radps = 0.5;
  const LoopOutcome o = RunLoop(GetParam(), SyntheticGaitKind::kTrot, cmd, 0.0);
  EXPECT_EQ(o.failures, 0);
  EXPECT_NEAR(o.mean_yaw_rate_last_half_s, 0.5, 0.1);
  EXPECT_NEAR(o.mean_v_last_half_s.head<2>().norm(), 0.2, testing::kClosedLoopVelTol);
}

INSTANTIATE_TEST_SUITE_P(Forms, ClosedLoop,
                         ::testing::Values(MpcForm::kDirect, MpcForm::kIndirect),
                         [](const auto& info) { return std::string(ToString(info.param)); });

}  // namespace
}  // namespace alphred::mpc

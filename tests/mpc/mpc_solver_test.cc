// Mpc::Solve: agreement with IPOPT on the same QP, the standing closed form, failure handling.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <tuple>

#include "core/config_error.h"
#include "mpc/mpc_solver.h"
#include "mpc_test_util.h"
#include "mpc_tolerances.h"
#include "qp/qp_solver.h"
#include "testing/ipopt.h"

namespace alphred::mpc {
namespace {

using testing::StandingState;
using testing::TestRobot;
using testing::TrotInput;

// (form, swing dynamics, joint-space swing predictions, lateral push m/s, time s)
using Case = std::tuple<MpcForm, bool, bool, double, double>;

class MpcVsIpopt : public ::testing::TestWithParam<Case> {};

TEST_P(MpcVsIpopt, FirstStageForcesMatch) {
  ALPHRED_SKIP_WITHOUT_IPOPT();
  const auto [form, swing, joint_space, push, t] = GetParam();
  const RobotModel robot = TestRobot();
  const LegDynamics dyn(robot);
  MpcConfig config = MakeMpcConfig(robot);
  config.form = form;
  config.swing_dynamics = swing;
  config.deadline_us = 1e9;   // a loaded test machine must not turn this into a fallback
  const MpcInput input = TrotInput(robot, joint_space ? &dyn : nullptr, config, t, push);
  Mpc mpc(config);
  const MpcResult r = mpc.Solve(input);
  ASSERT_EQ(r.status, MpcStatus::kOk) << ToString(r.status) << " qp " << qp::ToString(r.qp_status);
  auto ipopt = qp::MakeStagewiseQpSolver(qp::QpBackendKind::kIpopt);
  auto ref = std::make_unique<qp::StagewiseSolution>();
  const qp::QpResult q = ipopt->Solve(mpc.qp(), *ref);
  ASSERT_EQ(q.status, qp::QpStatus::kConverged);
  int col = 0;
  for (int i = 0; i < kNumLimbs; ++i) {
    if (!input.contact[0][i]) {
      EXPECT_EQ(r.f_W[i].norm(), 0.0) << "swing foot " << i;
      continue;
    }
    EXPECT_LE((r.f_W[i] - ref->u[0].segment<3>(col)).cwiseAbs().maxCoeff(),
              testing::kForceVsIpoptTol) << "foot " << i;
    col += 3;
  }
  // The predicted trajectory is the QP's.
  for (int k = 0; k <= config.horizon; ++k) {
    EXPECT_LE((r.x_pred[k] - StateVec(ref->x[k])).cwiseAbs().maxCoeff(), 1e-4) << "stage " << k;
  }
  if (push > 0.5) {
    // A 0.7 m/s push needs more lateral force than the pyramid gives: the interior-point
    // path (not the unconstrained shortcut) was exercised.
    EXPECT_GT(r.iterations, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Forms, MpcVsIpopt,
    ::testing::Values(Case{MpcForm::kDirect, false, false, 0.0, 0.1},
                      Case{MpcForm::kDirect, true, false, 0.0, 0.1},
                      Case{MpcForm::kDirect, true, true, 0.0, 0.37},
                      Case{MpcForm::kDirect, true, true, 0.7, 0.2},
                      Case{MpcForm::kIndirect, false, false, 0.0, 0.1},
                      Case{MpcForm::kIndirect, true, false, 0.0, 0.1},
                      Case{MpcForm::kIndirect, true, true, 0.0, 0.37},
                      Case{MpcForm::kIndirect, true, true, 0.7, 0.2}));

// Standing, reference = state: the forces hold the weight (sum f = m g e_z, sum d x f = 0,
// the closed form of a state that stays at its reference) and stay in the pyramid. The
// closed form is the optimum only in the limit alpha -> 0: the last stage's forces move
// x_N by just T^2 / (2 m) per N, so alpha |u|^2 pulls them down (to f_min with D's
// alpha = 1e-6; IPOPT agrees) and the earlier stages compensate, the first one pushing
// ~1 N less than m g (kAlphaForceSagTol). With alpha = 1e-8 the first stage's sum is within
// 1e-4 N of m g (kStandingForceSumTol). Below ~1e-9 the force distribution is resolved by
// alpha alone and the conditioning takes over.
void CheckStanding(double alpha, double sum_tol) {
  const RobotModel robot = TestRobot();
  for (MpcForm form : {MpcForm::kDirect, MpcForm::kIndirect}) {
    MpcConfig config = MakeMpcConfig(robot);
    config.form = form;
    config.deadline_us = 1e9;
    config.weights.force = alpha;
    SyntheticGaitParams stand;
    stand.kind = SyntheticGaitKind::kStand;
    SyntheticGait gait(robot, config, stand, nullptr);
    MpcInput input;
    const StateVec x0 = StandingState();
    gait.Fill(0.0, x0, ReferenceCommand{}, &input);
    for (int k = 1; k <= config.horizon; ++k) {
      ASSERT_LE((input.x_ref[k] - x0).cwiseAbs().maxCoeff(), 1e-15);
    }
    Mpc mpc(config);
    const MpcResult r = mpc.Solve(input);
    ASSERT_EQ(r.status, MpcStatus::kOk);
    Vec3 sum = Vec3::Zero(), moment = Vec3::Zero();
    for (int i = 0; i < kNumLimbs; ++i) {
      const Vec3& f = r.f_W[i];
      sum += f;
      moment += (input.p_WF[0][i] - x0.segment<3>(kPos)).cross(f);
      EXPECT_LE(std::abs(f.x()) - config.mu * f.z(), testing::kPyramidTol);
      EXPECT_LE(std::abs(f.y()) - config.mu * f.z(), testing::kPyramidTol);
      EXPECT_GE(f.z(), config.f_min_n - testing::kPyramidTol);
      EXPECT_LE(f.z(), config.f_max_n + testing::kPyramidTol);
    }
    EXPECT_NEAR(sum.z(), config.mass_kg * config.gravity_mps2, sum_tol) << ToString(form);
    EXPECT_LE(sum.z(), config.mass_kg * config.gravity_mps2 + testing::kStandingForceSumTol);
    EXPECT_NEAR(sum.x(), 0.0, testing::kStandingForceSumTol);
    EXPECT_NEAR(sum.y(), 0.0, testing::kStandingForceSumTol);
    EXPECT_LE(moment.cwiseAbs().maxCoeff(), testing::kMomentBalanceTol);
  }
}

TEST(Mpc, StandingForcesCarryTheWeight) { CheckStanding(1e-8, testing::kStandingForceSumTol); }

TEST(Mpc, StandingForcesWithTable41Alpha) { CheckStanding(1e-6, testing::kAlphaForceSagTol); }

MpcInput StandingInput(const MpcConfig& config, const RobotModel& robot) {
  SyntheticGaitParams stand;
  stand.kind = SyntheticGaitKind::kStand;
  SyntheticGait gait(robot, config, stand, nullptr);
  MpcInput input;
  ReferenceCommand cmd;
  cmd.velocity.vx_mps = 0.2;   // a moving plan, so that shifting it is visible
  gait.Fill(0.0, StandingState(), cmd, &input);
  return input;
}

TEST(Mpc, NonFiniteStateFallsBackToTheShiftedPlan) {
  const RobotModel robot = TestRobot();
  MpcConfig config = MakeMpcConfig(robot);
  config.deadline_us = 1e9;
  config.max_consecutive_failures = 3;
  Mpc mpc(config);
  const MpcInput good = StandingInput(config, robot);
  const MpcResult first = mpc.Solve(good);
  ASSERT_EQ(first.status, MpcStatus::kOk);
  EXPECT_EQ(first.safety, SafetyState::kNominal);

  MpcInput bad = good;
  bad.x0[kOmega] = std::nan("");
  MpcResult prev = first;
  for (int n = 1; n <= 4; ++n) {
    const MpcResult r = mpc.Solve(bad);
    EXPECT_EQ(r.status, MpcStatus::kInvalidInput);
    EXPECT_TRUE(r.from_previous);
    EXPECT_TRUE(r.has_forces);
    EXPECT_EQ(r.consecutive_failures, n);
    EXPECT_EQ(r.total_failures, n);
    // Shifted by one stage, forces and states.
    for (int i = 0; i < kNumLimbs; ++i) {
      EXPECT_EQ(r.f_W[i], prev.f_pred[1][i]) << "failure " << n << " foot " << i;
    }
    for (int k = 0; k < config.horizon; ++k) EXPECT_EQ(r.x_pred[k], prev.x_pred[k + 1]);
    for (int k = 0; k + 1 < config.horizon; ++k) EXPECT_EQ(r.f_pred[k], prev.f_pred[k + 1]);
    EXPECT_EQ(r.safety, n >= 3 ? SafetyState::kSafeStand : SafetyState::kFallback) << n;
    for (int k = 0; k <= config.horizon; ++k) EXPECT_TRUE(r.x_pred[k].allFinite());
    prev = r;
  }
  // A good cycle clears the count but not the latch; ResetSafety() does.
  const MpcResult again = mpc.Solve(good);
  EXPECT_EQ(again.status, MpcStatus::kOk);
  EXPECT_EQ(again.consecutive_failures, 0);
  EXPECT_EQ(again.total_failures, 4);
  EXPECT_EQ(again.safety, SafetyState::kSafeStand);
  mpc.ResetSafety();
  EXPECT_EQ(mpc.Solve(good).safety, SafetyState::kNominal);
}

TEST(Mpc, FailureWithoutAPlanGivesNoForces) {
  const RobotModel robot = TestRobot();
  MpcConfig config = MakeMpcConfig(robot);
  Mpc mpc(config);
  MpcInput bad = StandingInput(config, robot);
  bad.x_ref[4][kPos] = INFINITY;
  const MpcResult r = mpc.Solve(bad);
  EXPECT_EQ(r.status, MpcStatus::kInvalidInput);
  EXPECT_FALSE(r.has_forces);
  EXPECT_FALSE(r.from_previous);
  for (const Vec3& f : r.f_W) EXPECT_EQ(f.norm(), 0.0);
}

// A swing foot in the current input gets no force from an old plan that had it in stance.
TEST(Mpc, FallbackZeroesFeetThatSwingNow) {
  const RobotModel robot = TestRobot();
  MpcConfig config = MakeMpcConfig(robot);
  config.deadline_us = 1e9;
  Mpc mpc(config);
  const MpcInput good = StandingInput(config, robot);
  ASSERT_EQ(mpc.Solve(good).status, MpcStatus::kOk);
  MpcInput bad = good;
  bad.x0[kVel] = std::nan("");
  bad.contact[0] = {true, false, true, false};
  const MpcResult r = mpc.Solve(bad);
  EXPECT_TRUE(r.from_previous);
  EXPECT_EQ(r.f_W[1].norm(), 0.0);
  EXPECT_EQ(r.f_W[3].norm(), 0.0);
  EXPECT_GT(r.f_W[0].z(), 0.0);
}

// A missed deadline is a failure like any other (deadline far below any solve time).
TEST(Mpc, MissedDeadlineFallsBack) {
  const RobotModel robot = TestRobot();
  MpcConfig config = MakeMpcConfig(robot);
  config.deadline_us = 1e9;
  Mpc relaxed(config);
  const MpcInput good = StandingInput(config, robot);
  EXPECT_EQ(relaxed.Solve(good).status, MpcStatus::kOk);
  config.deadline_us = 1e-6;
  Mpc strict(config);
  const MpcResult r = strict.Solve(good);
  EXPECT_EQ(r.status, MpcStatus::kDeadlineMissed);
  EXPECT_EQ(r.consecutive_failures, 1);
}

TEST(Mpc, StatusNamesRoundTrip) {
  for (MpcStatus s : {MpcStatus::kOk, MpcStatus::kInvalidInput, MpcStatus::kSolverFailed,
                      MpcStatus::kNonFiniteSolution, MpcStatus::kDeadlineMissed}) {
    EXPECT_EQ(ParseMpcStatus(ToString(s)), s);
  }
  for (SafetyState s : {SafetyState::kNominal, SafetyState::kFallback, SafetyState::kSafeStand}) {
    EXPECT_EQ(ParseSafetyState(ToString(s)), s);
  }
  EXPECT_THROW(ParseSafetyState("panic"), ConfigError);
  EXPECT_EQ(ParseSyntheticGaitKind("trot"), SyntheticGaitKind::kTrot);
}

}  // namespace
}  // namespace alphred::mpc

// The transcription of MpcInput into the direct-form QP (D (4.56)-(4.62)) and its condensed
// form (D (4.47)-(4.55), with Q where D prints R), checked against hand-built matrices.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "model/leg_dynamics.h"
#include "model/robot_model.h"
#include "mpc/condensing.h"
#include "mpc/mpc_problem.h"
#include "testing/synthetic_gait.h"
#include "mpc_tolerances.h"
#include "qp/dense_qp.h"

namespace alphred::mpc {
namespace {

struct Fixture {
  RobotModel robot = LoadRobotModel(std::string(ALPHRED_SOURCE_DIR) + "/robots/alphred2");
  LegDynamics dyn{robot};
  MpcConfig config = MakeMpcConfig(robot);
  MpcInput input;
  StateVec x0;

  explicit Fixture(double t) {
    SyntheticGait gait(robot, config, SyntheticGaitParams{}, &dyn);
    x0 << 0.02, -0.03, 0.8, 0.1, 0.2, 0.41, 0.1, -0.2, 0.3, 0.35, 0.05, -0.1, 9.81;
    ReferenceCommand cmd;
    cmd.velocity.vx_mps = 0.4;
    cmd.velocity.yaw_rate_radps = 0.3;
    gait.Fill(0.0, x0, cmd, &input);
    gait.Fill(t, x0, cmd, &input);
  }
};

TEST(MpcProblem, StageSizesFollowTheStanceFeet) {
  Fixture f(0.2);   // a trot with stance changes inside the horizon
  auto qp = std::make_unique<qp::StagewiseQp>();
  FormulateDirect(f.config, f.input, qp.get());
  ASSERT_EQ(qp->horizon, f.config.horizon);
  bool saw_two = false;
  for (int k = 0; k < qp->horizon; ++k) {
    const int n = StanceCount(f.input.contact[k]);
    EXPECT_EQ(qp->stages[k].nu(), 3 * n) << "stage " << k;
    EXPECT_EQ(qp->stages[k].ng(), 4 * n) << "stage " << k;
    saw_two |= n == 2;
  }
  EXPECT_TRUE(saw_two);
}

TEST(MpcProblem, CostAndConstraintsAreTheDerivedOnes) {
  Fixture f(0.1);
  auto qp = std::make_unique<qp::StagewiseQp>();
  FormulateDirect(f.config, f.input, qp.get());
  const MpcWeights& w = f.config.weights;
  Eigen::Matrix<double, 13, 1> L;
  L << w.theta, w.position, w.omega, w.velocity, 0.0;
  for (int k = 0; k < qp->horizon; ++k) {
    const qp::QpStage& s = qp->stages[k];
    // Q_{k+1} = L, q_{k+1} = -L r_{k+1}, R_k = alpha I (mpc_problem.h).
    EXPECT_EQ((StateMat(s.Q) - StateMat(L.asDiagonal())).cwiseAbs().maxCoeff(), 0.0);
    // Compared entry by entry, not as q + L r: with FMA the compiler may fuse that sum and
    // leave the rounding error of the product (1e-15) instead of an exact zero.
    const StateVec q_expected = -L.cwiseProduct(f.input.x_ref[k + 1]);
    EXPECT_TRUE(StateVec(s.q) == q_expected) << "stage " << k;
    EXPECT_EQ((s.R - w.force * qp::InputWeight::Identity(s.nu(), s.nu())).cwiseAbs().maxCoeff(), 0.0);
    for (int j = 0; j < s.nu() / 3; ++j) {
      EXPECT_EQ(s.lbu[3 * j + 2], f.config.f_min_n);
      EXPECT_EQ(s.ubu[3 * j + 2], f.config.f_max_n);
      EXPECT_TRUE(std::isinf(s.lbu[3 * j]) && std::isinf(s.ubu[3 * j + 1]));
      // D (4.36) on a force at the pyramid's edge and just outside it.
      qp::InputVector u = qp::InputVector::Zero(s.nu());
      u.segment<3>(3 * j) = Vec3(f.config.mu * 50.0, -f.config.mu * 50.0, 50.0);
      EXPECT_LE((s.D * u - s.d).maxCoeff(), 1e-12);
      u[3 * j] += 1e-3;
      EXPECT_GT((s.D * u - s.d).maxCoeff(), 0.0);
    }
  }
}

// The input cost's linear term: -alpha times the swing-cancelling forces on stages with a
// swing foot (mpc_config.h swing_force_reference), zero without the reference or swing dynamics.
TEST(MpcProblem, InputCostIsCentredOnTheSwingCancellingForces) {
  Fixture f(0.1);
  f.config.swing_force_reference = true;   // off by default (mpc_config.h)
  auto qp = std::make_unique<qp::StagewiseQp>();
  FormulateDirect(f.config, f.input, qp.get());
  int with_swing = 0;
  for (int k = 0; k < qp->horizon; ++k) {
    const qp::QpStage& s = qp->stages[k];
    if (s.nu() == 0) continue;
    const Vec3 p_WC = k == 0 ? Vec3(f.input.x0.segment<3>(kPos)) : Vec3(f.input.x_ref[k].segment<3>(kPos));
    const InputVec f_sw = SwingCancellingForces(p_WC, f.input.contact[k], f.input.p_WF[k], f.input.swing[k]);
    EXPECT_LE((s.r + f.config.weights.force * f_sw).cwiseAbs().maxCoeff(), 1e-15) << "stage " << k;
    with_swing += f_sw.cwiseAbs().maxCoeff() > 1.0 ? 1 : 0;
  }
  EXPECT_GT(with_swing, 0);   // the fixture's trot has swing feet to cancel
  for (const bool swing_dynamics : {true, false}) {
    f.config.swing_force_reference = !swing_dynamics;
    f.config.swing_dynamics = swing_dynamics;
    FormulateDirect(f.config, f.input, qp.get());
    for (int k = 0; k < qp->horizon; ++k) {
      if (qp->stages[k].nu() > 0) {
        EXPECT_EQ(qp->stages[k].r.cwiseAbs().maxCoeff(), 0.0) << "stage " << k;
      }
    }
  }
}

TEST(MpcProblem, ReferenceBlendsYawRate) {
  MpcConfig config;
  StateVec x0 = StateVec::Zero();
  x0[kTheta + 2] = 0.5;
  x0[kOmega + 2] = -0.4;   // turning the other way
  x0[kGrav] = 9.81;
  ReferenceCommand cmd;
  cmd.velocity.vx_mps = 0.3;
  cmd.velocity.yaw_rate_radps = 0.6;
  MpcInput input;
  BuildReference(config, x0, cmd, Vec2(1.0, 2.0), &input);
  double yaw = 0.5;
  Vec2 p(1.0, 2.0);
  for (int k = 1; k <= config.horizon; ++k) {
    const double bk = std::pow(config.yaw_blend_beta, k);
    const double rate = (1 - bk) * 0.6 + bk * -0.4;   // D (4.64)
    yaw += config.dt_s * rate;
    p += config.dt_s * 0.3 * Vec2(std::cos(yaw), std::sin(yaw));
    const StateVec& r = input.x_ref[k];
    EXPECT_NEAR(r[kOmega + 2], rate, 1e-14);
    EXPECT_NEAR(r[kTheta + 2], yaw, 1e-14);
    EXPECT_NEAR(r[kPos], p.x(), 1e-14);
    EXPECT_NEAR(r[kPos + 1], p.y(), 1e-14);
    EXPECT_EQ(r[kPos + 2], cmd.height_m);
    EXPECT_NEAR(r[kVel], 0.3 * std::cos(yaw), 1e-14);
    EXPECT_EQ(r[kGrav], 9.81);
  }
}

// D (4.47)-(4.55) built by hand as dense matrices (A_qp, B_qp, stacked Q, c_aff) against
// qp::Condense of our stagewise QP: H = B_qp' Q B_qp + R, g = B_qp' Q (A_qp x0 + c - X_ref).
TEST(MpcProblem, CondensedFormIsDerivedCost) {
  Fixture f(0.3);
  f.config.swing_force_reference = true;   // the linear input term too
  auto qp = std::make_unique<qp::StagewiseQp>();
  FormulateDirect(f.config, f.input, qp.get());
  const int N = qp->horizon, n = qp->TotalInputs();
  Eigen::MatrixXd Aqp = Eigen::MatrixXd::Zero(13 * N, 13), Bqp = Eigen::MatrixXd::Zero(13 * N, n);
  Eigen::VectorXd caff = Eigen::VectorXd::Zero(13 * N), Xref(13 * N);
  Eigen::MatrixXd Qbig = Eigen::MatrixXd::Zero(13 * N, 13 * N), Rbig = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd rbig = Eigen::VectorXd::Zero(n);   // the input cost's linear term (swing_force_reference)
  Eigen::MatrixXd Phi = Eigen::MatrixXd::Identity(13, 13);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(13);
  int col = 0;
  for (int k = 0; k < N; ++k) {
    const qp::QpStage& s = qp->stages[k];
    // Rows of x_{k+1}: propagate earlier columns through A_k, then add B_k.
    if (k > 0) Bqp.block(13 * k, 0, 13, col) = s.A * Bqp.block(13 * (k - 1), 0, 13, col);
    Bqp.block(13 * k, col, 13, s.nu()) = s.B;
    Phi = s.A * Phi;
    c = s.A * c + s.b;
    Aqp.block(13 * k, 0, 13, 13) = Phi;
    caff.segment(13 * k, 13) = c;
    Xref.segment(13 * k, 13) = f.input.x_ref[k + 1];
    Qbig.block(13 * k, 13 * k, 13, 13) = s.Q;
    Rbig.block(col, col, s.nu(), s.nu()) = s.R;
    rbig.segment(col, s.nu()) = s.r;
    col += s.nu();
  }
  const Eigen::MatrixXd H = Bqp.transpose() * Qbig * Bqp + Rbig;
  const Eigen::VectorXd g = Bqp.transpose() * Qbig * (Aqp * f.input.x0 + caff - Xref) + rbig;
  auto dense = std::make_unique<qp::DenseQp>();
  qp::Condense(*qp, *dense);
  ASSERT_EQ(dense->n(), n);
  EXPECT_LE((Eigen::MatrixXd(dense->H()) - H).cwiseAbs().maxCoeff(), 1e-9 * H.cwiseAbs().maxCoeff());
  EXPECT_LE((Eigen::VectorXd(dense->g.head(n)) - g).cwiseAbs().maxCoeff(),
            1e-9 * g.cwiseAbs().maxCoeff());
}

// The structured condensing the MPC runs equals the generic one, swing terms included.
TEST(MpcProblem, StructuredCondensingEqualsGeneric) {
  for (double t : {0.0, 0.13, 0.3, 0.41}) {
    Fixture f(t);
    auto qp = std::make_unique<qp::StagewiseQp>();
    FormulateDirect(f.config, f.input, qp.get());
    auto generic = std::make_unique<qp::DenseQp>();
    auto ours = std::make_unique<qp::DenseQp>();
    qp::Condense(*qp, *generic);
    CondenseSrbQp(*qp, ours.get());
    ASSERT_EQ(ours->n(), generic->n());
    ASSERT_EQ(ours->mA(), generic->mA());
    const double h_scale = Eigen::MatrixXd(generic->H()).cwiseAbs().maxCoeff();
    const double g_scale = generic->g.cwiseAbs().maxCoeff();
    EXPECT_LE((Eigen::MatrixXd(ours->H()) - Eigen::MatrixXd(generic->H())).cwiseAbs().maxCoeff(),
              1e-12 * h_scale) << "t " << t;
    EXPECT_LE((ours->g - generic->g).cwiseAbs().maxCoeff(), 1e-12 * g_scale) << "t " << t;
    EXPECT_NEAR(ours->constant, generic->constant, 1e-12 * std::abs(generic->constant));
    EXPECT_EQ((Eigen::MatrixXd(ours->A()) - Eigen::MatrixXd(generic->A())).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(ours->lb, generic->lb);
    EXPECT_EQ(ours->ub, generic->ub);
    EXPECT_EQ(ours->ubA, generic->ubA);
  }
}

TEST(MpcProblem, NonFiniteInputIsDetected) {
  Fixture f(0.1);
  EXPECT_TRUE(IsFinite(f.input, f.config.horizon));
  MpcInput bad = f.input;
  bad.p_WF[3][2].x() = std::nan("");
  EXPECT_FALSE(IsFinite(bad, f.config.horizon));
  bad = f.input;
  bad.x0[kVel] = INFINITY;
  EXPECT_FALSE(IsFinite(bad, f.config.horizon));
}

}  // namespace
}  // namespace alphred::mpc

// The continuous SRB model D (4.25)-(4.28) against hand-built closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <Eigen/LU>
#include <Eigen/QR>

#include "core/check.h"
#include "core/config_error.h"

#include "model/leg_dynamics.h"
#include "model/robot_model.h"
#include "mpc/mpc_config.h"
#include "mpc/srb_model.h"
#include "mpc/stance_torques.h"
#include "mpc_tolerances.h"

namespace alphred::mpc {
namespace {

using testing::kModelTol;

std::string RobotDir() { return std::string(ALPHRED_SOURCE_DIR) + "/robots/alphred2"; }

// A chosen state: yaw 0.3 rad, CoM off the origin, feet of the dynamic pose displaced.
struct Chosen {
  double yaw = 0.3;
  Vec3 p_WC = Vec3(0.2, -0.1, 0.41);
  LimbArray3 p_WF = {Vec3(0.55, 0.35, 0.02), Vec3(-0.2, 0.3, 0.0), Vec3(-0.15, -0.3, 0.03),
                     Vec3(0.6, -0.25, 0.01)};
  SrbParams params{17.55, Vec3(0.845, 1.296, 0.75), 9.81};
};

TEST(SrbModel, ContinuousAMatchesClosedForm) {
  Chosen c;
  const StateMat A = ContinuousA(Linearize(c.params, c.yaw));
  StateMat expected = StateMat::Zero();
  const double cy = std::cos(c.yaw), sy = std::sin(c.yaw);
  // D (4.24): Theta' = Rz(psi)^T w, written out.
  expected(0, 6) = cy;  expected(0, 7) = sy;
  expected(1, 6) = -sy; expected(1, 7) = cy;
  expected(2, 8) = 1.0;
  expected(3, 9) = expected(4, 10) = expected(5, 11) = 1.0;
  expected(11, 12) = -1.0;
  EXPECT_LE((A - expected).cwiseAbs().maxCoeff(), kModelTol);
}

TEST(SrbModel, ContinuousBMatchesClosedForm) {
  Chosen c;
  const ContactArray stance = {true, false, true, true};
  InputMat B;
  ContinuousB(Linearize(c.params, c.yaw), c.p_WC, stance, c.p_WF, &B);
  ASSERT_EQ(B.cols(), 9);
  // I_W = Rz I_B Rz^T, inverted by a general LU here (the model uses the rotation's form).
  const double cy = std::cos(c.yaw), sy = std::sin(c.yaw);
  Mat3 Rz;
  Rz << cy, -sy, 0, sy, cy, 0, 0, 0, 1;
  const Mat3 I_W = Rz * c.params.inertia_kgm2.asDiagonal() * Rz.transpose();
  const Mat3 I_W_inv = I_W.inverse();
  int col = 0;
  for (int i = 0; i < kNumLimbs; ++i) {
    if (!stance[i]) continue;
    for (int j = 0; j < 3; ++j) {
      const Vec3 e = Vec3::Unit(j);
      const Vec3 dw = I_W_inv * (c.p_WF[i] - c.p_WC).cross(e);   // D (4.18) for f = e_j
      const Vec3 dv = e / c.params.mass_kg;                       // D (4.17)
      EXPECT_LE((B.block<3, 1>(kOmega, col + j) - dw).cwiseAbs().maxCoeff(), kModelTol);
      EXPECT_LE((B.block<3, 1>(kVel, col + j) - dv).cwiseAbs().maxCoeff(), kModelTol);
      EXPECT_EQ((B.block<6, 1>(kTheta, col + j).cwiseAbs().maxCoeff()), 0.0);
      EXPECT_EQ(B(kGrav, col + j), 0.0);
    }
    col += 3;
  }
}

TEST(SrbModel, SwingFeetAreDropped) {
  Chosen c;
  const SrbLinearization lin = Linearize(c.params, c.yaw);
  for (int mask = 0; mask < 16; ++mask) {
    ContactArray stance;
    int n = 0;
    for (int i = 0; i < kNumLimbs; ++i) {
      stance[i] = (mask >> i) & 1;
      n += stance[i];
    }
    InputMat B;
    ContinuousB(lin, c.p_WC, stance, c.p_WF, &B);
    EXPECT_EQ(B.cols(), 3 * n) << "mask " << mask;
    EXPECT_EQ(StanceCount(stance), n);
  }
}

// D (4.22)-(4.23) are garbled; D (4.24) is the small-angle form we use. Check it against the
// exact kinematics at roll = pitch = 0: rotate R_WB by w for a tiny step, read the Euler rates.
TEST(SrbModel, EulerRateIsRzTransposeOmegaAtZeroRollPitch) {
  const double yaw = 0.7, h = 1e-7;
  const Vec3 w(0.3, -0.2, 0.5);
  const Mat3 R0 = RotationFromEuler(Vec3(0, 0, yaw));
  const Mat3 R1 = Eigen::AngleAxisd(w.norm() * h, w.normalized()).toRotationMatrix() * R0;
  // Z-Y-X angles of R1 (small roll and pitch, so no branch ambiguity).
  const double roll = std::atan2(R1(2, 1), R1(2, 2));
  const double pitch = -std::asin(R1(2, 0));
  const double yaw1 = std::atan2(R1(1, 0), R1(0, 0));
  const Vec3 rate((roll - 0.0) / h, (pitch - 0.0) / h, (yaw1 - yaw) / h);
  const Vec3 model = Linearize(Chosen{}.params, yaw).Rz_T * w;
  EXPECT_LE((rate - model).cwiseAbs().maxCoeff(), testing::kEulerRateTol);
}

TEST(SrbModel, SwingAffineTermIsForceAtTheFoot) {
  Chosen c;
  const SrbLinearization lin = Linearize(c.params, c.yaw);
  const ContactArray stance = {true, false, true, false};
  std::array<SwingLegPrediction, kNumLimbs> swing{};
  swing[1] = PredictSwingLegPointMass(0.7, c.p_WF[1], Vec3(1.0, -2.0, 30.0));
  swing[3] = PredictSwingLegPointMass(0.7, c.p_WF[3], Vec3(-3.0, 0.5, -20.0));
  swing[0] = PredictSwingLegPointMass(5.0, c.p_WF[0], Vec3(9, 9, 9));   // stance: ignored
  const StateVec term = SwingAffineTerm(lin, c.p_WC, stance, swing);
  const Vec3 f1 = -0.7 * Vec3(1.0, -2.0, 30.0), f3 = -0.7 * Vec3(-3.0, 0.5, -20.0);
  const Vec3 M = (c.p_WF[1] - c.p_WC).cross(f1) + (c.p_WF[3] - c.p_WC).cross(f3);
  const double cy = std::cos(c.yaw), sy = std::sin(c.yaw);
  Mat3 Rz;
  Rz << cy, -sy, 0, sy, cy, 0, 0, 0, 1;
  const Mat3 I_W = Rz * c.params.inertia_kgm2.asDiagonal() * Rz.transpose();
  EXPECT_LE((term.segment<3>(kOmega) - I_W.inverse() * M).cwiseAbs().maxCoeff(), kModelTol);
  EXPECT_LE((term.segment<3>(kVel) - (f1 + f3) / c.params.mass_kg).cwiseAbs().maxCoeff(), kModelTol);
  EXPECT_EQ(term.segment<6>(kTheta).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(term[kGrav], 0.0);
}

// The swing-cancelling stance forces against the minimum-norm least-squares solution by a
// complete orthogonal decomposition of the same wrench map (another algorithm than the
// damped normal equations), and, with three feet (a full-rank map), against exact
// cancellation of SwingAffineTerm through ContinuousB.
TEST(SrbModel, SwingCancellingForcesAreTheLeastNormCancellation) {
  Chosen c;
  const SrbLinearization lin = Linearize(c.params, c.yaw);
  std::array<SwingLegPrediction, kNumLimbs> swing{};
  swing[1] = PredictSwingLegPointMass(0.7, c.p_WF[1], Vec3(1.0, -2.0, 30.0));
  swing[3] = PredictSwingLegPointMass(0.7, c.p_WF[3], Vec3(-3.0, 0.5, -20.0));
  swing[3].m_W = Vec3(0.1, -0.2, 0.3);
  for (const ContactArray stance : {ContactArray{true, false, true, false}, ContactArray{true, false, true, true},
                                    ContactArray{true, true, true, false}}) {
    const int n = StanceCount(stance);
    const InputVec f = SwingCancellingForces(c.p_WC, stance, c.p_WF, swing);
    ASSERT_EQ(f.size(), 3 * n);
    Eigen::MatrixXd W = Eigen::MatrixXd::Zero(6, 3 * n);
    Eigen::VectorXd w = Eigen::VectorXd::Zero(6);
    int col = 0;
    for (int i = 0; i < kNumLimbs; ++i) {
      if (stance[i]) {
        W.block(0, col, 3, 3).setIdentity();
        const Vec3 d = c.p_WF[i] - c.p_WC;
        W.block(3, col, 3, 3) << 0, -d.z(), d.y(), d.z(), 0, -d.x(), -d.y(), d.x(), 0;
        col += 3;
      } else if (swing[i].valid) {
        w.head(3) += swing[i].f_W;
        w.tail(3) += (swing[i].p_WF - c.p_WC).cross(swing[i].f_W) + swing[i].m_W;
      }
    }
    const Eigen::VectorXd ref = W.completeOrthogonalDecomposition().solve(-w);
    EXPECT_LE((Eigen::VectorXd(f) - ref).cwiseAbs().maxCoeff(), testing::kSwingCancelTol) << "feet " << n;
    if (n == 3) {
      InputMat B_c;
      ContinuousB(lin, c.p_WC, stance, c.p_WF, &B_c);
      const StateVec residual = B_c * f + SwingAffineTerm(lin, c.p_WC, stance, swing);
      EXPECT_LE(residual.cwiseAbs().maxCoeff(), testing::kSwingCancelTol);
    }
  }
  // Nothing to cancel, or no foot to cancel it with.
  const ContactArray two = {true, false, true, false};
  EXPECT_EQ(SwingCancellingForces(c.p_WC, two, c.p_WF, {}).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(SwingCancellingForces(c.p_WC, ContactArray{}, c.p_WF, swing).size(), 0);
}

// (*) of srb_model.h by another route: RNEA without gravity at qdd = J^-1 (xdd - Jdot qd)
// gives tau - G directly; f_B = -J^-T (tau - G). And a leg held still weighs nothing extra.
TEST(SrbModel, SwingPredictionFromLegDynamics) {
  const RobotModel robot = LoadRobotModel(RobotDir());
  const LegDynamics dyn(robot);
  const Vec3 q(0.2, 0.5, 1.1), qd(0.5, -1.0, 2.0), xdd_B(1.5, -0.5, 12.0);
  const Mat3 R_WB = RotationFromEuler(Vec3(0.05, -0.03, 0.4));
  const Vec3 p_WF(0.3, 0.2, 0.1);
  for (int limb = 0; limb < kNumLimbs; ++limb) {
    const SwingLegPrediction p = PredictSwingLeg(dyn, limb, q, qd, xdd_B, R_WB, p_WF, 0.7);
    const Mat3 J = dyn.kinematics().Jacobian(limb, q);
    const Mat3 Jd = dyn.kinematics().JacobianDot(limb, q, qd);
    const Vec3 qdd = J.inverse() * (xdd_B - Jd * qd);
    const Vec3 tau = dyn.InverseDynamics(limb, q, qd, qdd, Vec3::Zero());
    const Vec3 f_W = R_WB * (-(J.transpose().inverse() * tau));
    EXPECT_TRUE(p.valid);
    EXPECT_LE((p.f_W - f_W).cwiseAbs().maxCoeff(), testing::kSwingForceTol) << "limb " << limb;
    EXPECT_LE((p.a_WF - R_WB * xdd_B).cwiseAbs().maxCoeff(), kModelTol);
    const SwingLegPrediction still =
        PredictSwingLeg(dyn, limb, q, Vec3::Zero(), Vec3::Zero(), R_WB, p_WF, 0.7);
    EXPECT_LE(still.f_W.norm(), testing::kSwingForceTol);
  }
}

// (**) of srb_model.h by other routes: about the hip-yaw axis (z of B through the hip) the
// body's moment on the limb is the hip-yaw joint torque of inverse dynamics without gravity
// (less the rotor's armature torque, which acts inside the body); the force acts at the hip;
// and a leg held still exerts nothing. MotionHipWrench itself is checked against MuJoCo in
// tests/model/leg_dynamics_test.cc.
TEST(SrbModel, HipWrenchSwingPredictionFromLegDynamics) {
  const RobotModel robot = LoadRobotModel(RobotDir());
  const LegDynamics dyn(robot);
  const LegKinematics& kin = dyn.kinematics();
  const Vec3 q(0.2, 0.5, 1.1), qd(0.5, -1.0, 2.0), xdd_B(1.5, -0.5, 12.0);
  const Mat3 R_WB = RotationFromEuler(Vec3(0.05, -0.03, 0.4));
  const Vec3 p_WF(0.3, 0.2, 0.1);
  for (int limb = 0; limb < kNumLimbs; ++limb) {
    const SwingLegPrediction p = PredictSwingLeg(dyn, limb, q, qd, xdd_B, R_WB, p_WF, 0.7, SwingReaction::kHipWrench);
    const Mat3 J = kin.Jacobian(limb, q);
    const Mat3 Jd = kin.JacobianDot(limb, q, qd);
    const Vec3 qdd = J.inverse() * (xdd_B - Jd * qd);
    const Vec3 tau = dyn.InverseDynamics(limb, q, qd, qdd, Vec3::Zero());
    EXPECT_TRUE(p.valid);
    // The hip-yaw axis is z_B (every limb frame is a rotation about z): -m . z = tau_yaw - I_a qdd_yaw.
    const Vec3 m_B = R_WB.transpose() * p.m_W;
    const double I_a = robot.joint_armature_kgm2;
    EXPECT_NEAR(-m_B.z(), tau[0] - I_a * qdd[0], testing::kSwingForceTol) << "limb " << limb;
    EXPECT_LE((p.p_WF - (p_WF + R_WB * (kin.p_BH(limb) - kin.FootPosition(limb, q)))).norm(), kModelTol);
    EXPECT_LE((p.a_WF - R_WB * xdd_B).cwiseAbs().maxCoeff(), kModelTol);
    EXPECT_GT(p.f_W.norm(), 1e-3);
    const SwingLegPrediction still =
        PredictSwingLeg(dyn, limb, q, Vec3::Zero(), Vec3::Zero(), R_WB, p_WF, 0.7, SwingReaction::kHipWrench);
    EXPECT_LE(still.f_W.norm() + still.m_W.norm(), testing::kSwingForceTol);
  }
}

// tau = -J^T R^T f by virtual work with a finite-difference foot displacement: the joints'
// work tau . dq balances the ground force's work on the foot f_B . dp_B.
TEST(StanceTorques, VirtualWorkByFiniteDifferences) {
  const RobotModel robot = LoadRobotModel(RobotDir());
  const LegKinematics& kin = robot.kinematics();
  const Vec3 q(0.1, 0.6, 1.2), f_W(12.0, -7.0, 90.0);
  const Mat3 R_WB = RotationFromEuler(Vec3(0.04, 0.02, -0.6));
  const double h = 1e-6;
  for (int limb = 0; limb < kNumLimbs; ++limb) {
    const Vec3 tau = StanceJointTorques(kin, limb, q, R_WB, f_W);
    for (int j = 0; j < 3; ++j) {
      const Vec3 dq = h * Vec3::Unit(j);
      const Vec3 dp = (kin.FootPosition(limb, q + dq) - kin.FootPosition(limb, q - dq)) / (2 * h);
      EXPECT_NEAR(tau[j], -dp.dot(R_WB.transpose() * f_W), testing::kTorqueFdTol);
    }
  }
}

TEST(MpcConfig, EnumsRoundTripAndBadValuesAreNamed) {
  EXPECT_EQ(ParseMpcForm("direct"), MpcForm::kDirect);
  EXPECT_EQ(ParseMpcForm(ToString(MpcForm::kIndirect)), MpcForm::kIndirect);
  try {
    ParseMpcForm("sparse");
    FAIL() << "no throw";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "form");
  }
  EXPECT_EQ(ParseSwingReaction(ToString(SwingReaction::kHipWrench)), SwingReaction::kHipWrench);
  EXPECT_EQ(ParseSwingReaction("foot_force"), SwingReaction::kFootForce);
  try {
    ParseSwingReaction("point_mass");
    FAIL() << "no throw";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "swing_reaction");
  }
  const RobotModel robot = LoadRobotModel(RobotDir());
  MpcConfig c = MakeMpcConfig(robot);
  // The horizon is the scenario reader's to reject with the file's name
  // (scenario_loader_test's horizon_too_long); past it, one out of range is a bug.
  c.horizon = 21;
  EXPECT_THROW(Validate(c), InvariantError);
  c = MakeMpcConfig(robot);
  c.f_min_n = 300.0;
  EXPECT_THROW(Validate(c), ConfigError);
  EXPECT_NO_THROW(Validate(MakeMpcConfig(robot)));
  // The robot's numbers have no defaults: a config that never saw a robot is rejected.
  try {
    Validate(MpcConfig{});
    FAIL() << "no throw";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "mass_kg");
  }
  // The weights are the robot's (robot.yaml mpc_weights, D Table 4.1).
  EXPECT_EQ(c.weights.position, robot.mpc_weights.position);
  EXPECT_EQ(c.weights.position, Vec3(3.0, 3.0, 50.0));
  EXPECT_EQ(c.weights.velocity, Vec3(0.27, 0.27, 0.0));
  EXPECT_EQ(c.weights.force, 1e-6);
  // D 4.3.5: (I_zz + body yaw inertia) / 2.
  const MpcConfig r = MakeMpcConfig(robot);
  EXPECT_DOUBLE_EQ(r.EffectiveYawInertia(),
                   0.5 * (robot.nominal_inertia_kgm2.z() + robot.body_yaw_inertia_kgm2));
}

}  // namespace
}  // namespace alphred::mpc

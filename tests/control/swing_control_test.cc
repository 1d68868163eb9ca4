#include "control/swing_control.h"

#include <gtest/gtest.h>

#include "model/leg_dynamics.h"
#include "model/robot_model.h"
#include "tolerances.h"

namespace alphred {
namespace {

const RobotModel& Params() {
  static const RobotModel params = LoadRobotModel(ALPHRED_SOURCE_DIR "/robots/alphred2");
  return params;
}

// J by central differences of the forward kinematics.
Mat3 FdJacobian(const LegKinematics& kin, int limb, const Vec3& q) {
  Mat3 J;
  const double h = test::kJacobianFdStepRad;
  for (int j = 0; j < 3; ++j) {
    Vec3 dq = Vec3::Zero();
    dq[j] = h;
    J.col(j) = (kin.FootPosition(limb, q + dq) - kin.FootPosition(limb, q - dq)) / (2 * h);
  }
  return J;
}

TEST(SwingControl, MatchesAHandAssembledD45WithFiniteDifferenceJacobians) {
  const RobotModel& params = Params();
  const SwingController ctrl(params);
  const LegDynamics dyn(params);   // RNEA only, for the independent H, C qd + G
  const LegKinematics& kin = dyn.kinematics();
  const Vec3 g_B = GravityInBody(Eigen::AngleAxisd(0.1, Vec3::UnitX()).toRotationMatrix());
  SwingGains gains;
  gains.kp = Vec3(7000.0, 8000.0, 9000.0);
  gains.kd_nspm = Vec3(30.0, 40.0, 50.0);
  for (int limb = 0; limb < kNumLimbs; ++limb) {
    const Vec3 q(0.15 * (limb - 1.5), 0.6, 1.1), qd(0.5, -1.0, 2.0);
    const Vec3 x = kin.FootPosition(limb, q);
    const Mat3 J = FdJacobian(kin, limb, q);
    // Jdot qd = d^2/dt^2 p_BF(q + t qd) at t = 0, a second central difference.
    const double h = test::kJdotFdStepS;
    const Vec3 jdot_qd = (kin.FootPosition(limb, q + h * qd) - 2.0 * x + kin.FootPosition(limb, q - h * qd)) / (h * h);
    FootTargetB ref;
    ref.p_m = x + Vec3(0.01, -0.02, 0.03);
    ref.v_mps = J * qd + Vec3(0.1, 0.2, -0.3);
    ref.a_mps2 = Vec3(1.0, -2.0, 3.0);
    // M = diag(H): H e_j is RNEA with qd = 0, qdd = e_j, no gravity.
    Vec3 m_diag;
    for (int j = 0; j < 3; ++j) m_diag[j] = dyn.InverseDynamics(limb, q, Vec3::Zero(), Vec3::Unit(j), Vec3::Zero())[j];
    // D (4.9), (4.6): qdd_ref = J^{-1} (xdd_ref - Jdot qd), tau_ff = RNEA(q, qd, qdd_ref).
    const Vec3 qdd_ref = J.inverse() * (ref.a_mps2 - jdot_qd);
    const Vec3 tau_ff = dyn.InverseDynamics(limb, q, qd, qdd_ref, g_B);
    const Vec3 f = Vec3(7000.0 * m_diag[0] * 0.01, 8000.0 * m_diag[1] * -0.02, 9000.0 * m_diag[2] * 0.03) +
                   Vec3(30.0 * 0.1, 40.0 * 0.2, 50.0 * -0.3);
    const Vec3 tau_expected = J.transpose() * f + tau_ff;

    const SwingTorque out = ctrl.Compute(limb, q, qd, ref, gains, g_B);
    EXPECT_EQ(out.ff_status, FeedForwardStatus::kOk);
    EXPECT_LE((out.f_B_n - f).norm(), test::kTorqueTolNm) << "limb " << limb;
    EXPECT_LE((out.tau_ff_nm - tau_ff).norm(), test::kTorqueTolNm) << "limb " << limb;
    EXPECT_LE((out.tau_nm - tau_expected).norm(), test::kTorqueTolNm)
        << "limb " << limb << ": " << out.tau_nm.transpose() << " vs " << tau_expected.transpose();
    // The feedback is not negligible, so a wrong gain or sign would show.
    EXPECT_GT((J.transpose() * f).norm(), 1.0);
  }
}

TEST(SwingControl, OnTargetOnlyTheFeedForwardRemains) {
  const SwingController ctrl(Params());
  const Vec3 q(0.1, 0.7, 1.2), qd(-0.3, 0.4, 0.8), g_B(0.0, 0.0, -kGravity);
  const LegKinematics& kin = ctrl.dynamics().kinematics();
  FootTargetB ref;
  ref.p_m = kin.FootPosition(2, q);
  ref.v_mps = kin.Jacobian(2, q) * qd;
  const SwingTorque out = ctrl.Compute(2, q, qd, ref, SwingGains{}, g_B);
  EXPECT_LE(out.f_B_n.norm(), test::kExactTol);
  EXPECT_LE((out.tau_nm - out.tau_ff_nm).norm(), test::kExactTol);
  // At rest with no desired acceleration the feed-forward is gravity compensation G(q).
  const SwingTorque still = ctrl.Compute(2, q, Vec3::Zero(), FootTargetB{ref.p_m, Vec3::Zero(), Vec3::Zero()},
                                         SwingGains{}, g_B);
  EXPECT_LE((still.tau_nm - ctrl.dynamics().Gravity(2, q, g_B)).norm(), test::kTorqueTolNm);
}

TEST(SwingControl, WorldTargetsConvertToTheMovingBodyFrame) {
  // Body: p_WB(t) = p0 + v t, R_WB(t) = R0 exp([w_B] t) (constant body rates, no acceleration).
  const Vec3 p0(0.5, -0.2, 0.4), v_WB(0.4, 0.1, 0.02), w_B(0.1, -0.2, 0.5);
  const Mat3 R0 = Eigen::AngleAxisd(0.3, Vec3(0.2, 0.1, 1.0).normalized()).toRotationMatrix();
  const auto R_at = [&](double t) { return Mat3(R0 * Eigen::AngleAxisd(w_B.norm() * t, w_B.normalized())); };
  SwingTrajectory traj;
  traj.p_initial_m = Vec3(0.8, 0.0, 0.02);
  traj.p_final_m = Vec3(1.0, 0.05, 0.04);
  const auto x_B = [&](double t) {
    return Vec3(R_at(t).transpose() * (traj.Evaluate(t).p_m - (p0 + v_WB * t)));
  };
  const double h = test::kFrameFdStepS;
  for (double t : {0.03, 0.07, 0.18, 0.22}) {
    const FootTargetB b = FootTargetInBody(traj.Evaluate(t), p0 + v_WB * t, R_at(t), v_WB, w_B);
    EXPECT_LE((b.p_m - x_B(t)).norm(), test::kExactTol);
    const Vec3 v_fd = (x_B(t + h) - x_B(t - h)) / (2 * h);
    const Vec3 a_fd = (x_B(t + h) - 2 * x_B(t) + x_B(t - h)) / (h * h);
    EXPECT_LE((b.v_mps - v_fd).norm(), test::kFrameFdTol) << "t = " << t;
    EXPECT_LE((b.a_mps2 - a_fd).norm(), test::kFrameFd2Tol) << "t = " << t;
  }
}

}  // namespace
}  // namespace alphred

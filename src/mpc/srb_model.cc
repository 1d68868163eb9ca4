#include "mpc/srb_model.h"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "mpc/discretization.h"

namespace alphred::mpc {

Mat3 RotZ(double yaw_rad) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  Mat3 R;
  R << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return R;
}

Mat3 Skew(const Vec3& a) {
  Mat3 S;
  S << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return S;
}

Mat3 RotationFromEuler(const Vec3& theta_rad) {
  // D (4.20): R_WB = Rz(psi) Ry(theta) Rx(phi).
  return (Eigen::AngleAxisd(theta_rad.z(), Vec3::UnitZ()) *
          Eigen::AngleAxisd(theta_rad.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(theta_rad.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

int StanceCount(const ContactArray& stance) {
  int n = 0;
  for (bool s : stance) n += s ? 1 : 0;
  return n;
}

Mat3 SrbParams::InertiaMatrix() const {
  const Vec3& d = inertia_kgm2;
  const Vec3& p = inertia_products_kgm2;   // (xy, xz, yz)
  Mat3 I;
  I << d.x(), p.x(), p.y(), p.x(), d.y(), p.z(), p.y(), p.z(), d.z();
  return I;
}

bool IsValidSrbBody(const SrbBody& body) {
  const SrbParams& p = body.params;
  if (!(std::isfinite(p.mass_kg) && p.mass_kg > 0.0 && p.inertia_kgm2.allFinite() &&
        p.inertia_products_kgm2.allFinite() && body.p_BC_m.allFinite()))
    return false;
  const Mat3 I = p.InertiaMatrix();
  // Sylvester's criterion.
  return I(0, 0) > 0.0 && I.topLeftCorner<2, 2>().determinant() > 0.0 && I.determinant() > 0.0;
}

SrbLinearization Linearize(const SrbParams& params, double yaw_bar_rad) {
  SrbLinearization lin;
  lin.yaw_rad = yaw_bar_rad;
  const Mat3 Rz = RotZ(yaw_bar_rad);
  lin.Rz_T = Rz.transpose();
  // With roll = pitch = 0, I_W = Rz I_B Rz^T, so I_W^-1 = Rz I_B^-1 Rz^T. The robot alone is
  // diagonal in B and needs no factorization (and keeps its numbers bit for bit); a payload
  // with products of inertia takes the 3x3 inverse (I_B is positive definite).
  if (params.inertia_products_kgm2.isZero(0.0)) {
    lin.I_W_inv = Rz * params.inertia_kgm2.cwiseInverse().asDiagonal() * lin.Rz_T;
  } else {
    lin.I_W_inv = Rz * params.InertiaMatrix().inverse() * lin.Rz_T;
  }
  lin.inv_mass = 1.0 / params.mass_kg;
  return lin;
}

StateMat ContinuousA(const SrbLinearization& lin) {
  StateMat A = StateMat::Zero();
  A.block<3, 3>(kTheta, kOmega) = lin.Rz_T;             // D (4.24)
  A.block<3, 3>(kPos, kVel).setIdentity();
  A(kVel + 2, kGrav) = -1.0;                            // v_z' = -g
  return A;
}

void ContinuousB(const SrbLinearization& lin, const Vec3& p_WC, const ContactArray& stance,
                 const LimbArray3& p_WF, InputMat* B_c) {
  B_c->setZero(kNx, 3 * StanceCount(stance));
  int col = 0;
  for (int i = 0; i < kNumLimbs; ++i) {
    if (!stance[i]) continue;
    B_c->block<3, 3>(kOmega, col) = lin.I_W_inv * Skew(p_WF[i] - p_WC);   // D (4.25)
    B_c->block<3, 3>(kVel, col) = lin.inv_mass * Mat3::Identity();
    col += 3;
  }
}

SwingLegPrediction PredictSwingLegPointMass(double mass_kg, const Vec3& p_WF, const Vec3& a_WF) {
  SwingLegPrediction p;
  p.valid = true;
  p.p_WF = p_WF;
  p.a_WF = a_WF;
  p.f_W = -mass_kg * a_WF;
  return p;
}

SwingLegPrediction PredictSwingLeg(const LegDynamics& dynamics, int limb, const Vec3& q,
                                   const Vec3& qd, const Vec3& xdd_B, const Mat3& R_WB,
                                   const Vec3& p_WF, double fallback_mass_kg, SwingReaction reaction) {
  if (reaction == SwingReaction::kHipWrench) return PredictSwingLegHipWrench(dynamics, limb, q, qd, xdd_B, R_WB, p_WF,
                                                                              fallback_mass_kg);
  const Vec3 g_B = GravityInBody(R_WB);
  Vec3 tau_ff;
  const FeedForwardStatus status =
      dynamics.FeedForwardTorque(limb, q, qd, xdd_B, g_B, &tau_ff);   // D (4.10)
  if (status != FeedForwardStatus::kOk) {
    return PredictSwingLegPointMass(fallback_mass_kg, p_WF, R_WB * xdd_B);
  }
  // (*) of srb_model.h: drop G, whose weight m g already carries, then map the remaining
  // torques to the equivalent foot force and flip it onto the body (D (4.26)).
  const Vec3 tau_motion = tau_ff - dynamics.Gravity(limb, q, g_B);
  const Mat3 J = dynamics.kinematics().Jacobian(limb, q);
  const Vec3 f_B = -J.transpose().partialPivLu().solve(tau_motion);
  SwingLegPrediction p;
  p.valid = true;
  p.p_WF = p_WF;
  p.a_WF = R_WB * xdd_B;
  p.f_W = R_WB * f_B;
  return p;
}

SwingLegPrediction PredictSwingLegHipWrench(const LegDynamics& dynamics, int limb, const Vec3& q, const Vec3& qd,
                                            const Vec3& xdd_B, const Mat3& R_WB, const Vec3& p_WF,
                                            double fallback_mass_kg) {
  const LegKinematics& kin = dynamics.kinematics();
  const Mat3 J = kin.Jacobian(limb, q);
  if (std::abs(J.determinant()) < LegDynamics::kMinJacobianDet) {
    return PredictSwingLegPointMass(fallback_mass_kg, p_WF, R_WB * xdd_B);
  }
  // D (4.9), then (**) of srb_model.h: the limb's momentum rates without gravity (m g
  // already carries its weight), flipped onto the body at the hip.
  const Vec3 qdd = J.partialPivLu().solve(xdd_B - kin.JacobianDot(limb, q, qd) * qd);
  const LegDynamics::HipWrench w = dynamics.MotionHipWrench(limb, q, qd, qdd);
  SwingLegPrediction p;
  p.valid = true;
  p.p_WF = p_WF + R_WB * (kin.p_BH(limb) - kin.FootPosition(limb, q));   // the hip, W
  p.a_WF = R_WB * xdd_B;
  p.f_W = -(R_WB * w.f_B_n);
  p.m_W = -(R_WB * w.n_B_nm);
  return p;
}

StateVec SwingAffineTerm(const SrbLinearization& lin, const Vec3& p_WC, const ContactArray& stance,
                         const std::array<SwingLegPrediction, kNumLimbs>& swing) {
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  for (int i = 0; i < kNumLimbs; ++i) {
    if (stance[i] || !swing[i].valid) continue;
    force += swing[i].f_W;
    moment += (swing[i].p_WF - p_WC).cross(swing[i].f_W) + swing[i].m_W;   // D (4.27)
  }
  StateVec c = StateVec::Zero();
  c.segment<3>(kOmega) = lin.I_W_inv * moment;   // D (4.28): I^-1 M_ext
  c.segment<3>(kVel) = lin.inv_mass * force;     // D (4.28): F_ext / m
  return c;
}

namespace {
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
}  // namespace

InputVec SwingCancellingForces(const Vec3& p_WC, const ContactArray& stance, const LimbArray3& p_WF,
                               const std::array<SwingLegPrediction, kNumLimbs>& swing) {
  const int n_stance = StanceCount(stance);
  InputVec f = InputVec::Zero(3 * n_stance);
  Vec6 wrench = Vec6::Zero();   // [F_sw; M_sw], as SwingAffineTerm sums them
  bool any = false;
  for (int i = 0; i < kNumLimbs; ++i) {
    if (stance[i] || !swing[i].valid) continue;
    wrench.head<3>() += swing[i].f_W;
    wrench.tail<3>() += (swing[i].p_WF - p_WC).cross(swing[i].f_W) + swing[i].m_W;
    any = true;
  }
  if (n_stance == 0 || !any) return f;
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxNu> W(6, 3 * n_stance);
  int col = 0;
  for (int i = 0; i < kNumLimbs; ++i) {
    if (!stance[i]) continue;
    W.block<3, 3>(0, col).setIdentity();
    W.block<3, 3>(3, col) = Skew(p_WF[i] - p_WC);
    col += 3;
  }
  Mat6 WWt = W * W.transpose();
  WWt.diagonal().array() += 1e-9 * WWt.trace() / 6.0;
  const Vec6 y = WWt.ldlt().solve(-wrench);
  f.noalias() = W.transpose() * y;
  return f;
}

StateVec SrbStep(const SrbParams& params, const StateVec& x, const ContactArray& stance,
                 const LimbArray3& p_WF, const LimbArray3& f_W, double T) {
  const SrbLinearization lin = Linearize(params, x[kTheta + 2]);
  InputMat B_c, B_d;
  ContinuousB(lin, x.segment<3>(kPos), stance, p_WF, &B_c);
  DiscreteB(lin, B_c, T, &B_d);
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxNu, 1> u(B_c.cols());
  int col = 0;
  for (int i = 0; i < kNumLimbs; ++i) {
    if (!stance[i]) continue;
    u.segment<3>(col) = f_W[i];
    col += 3;
  }
  StateVec next = DiscreteA(lin, T) * x;
  if (col > 0) next.noalias() += B_d * u;
  return next;
}

}  // namespace alphred::mpc

#include "model/leg_dynamics.h"

#include <cmath>

namespace alphred {
namespace {

Mat3 Rz(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }
Mat3 Ry(double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); }

// Parallel-axis term m (|d|^2 1 - d d^T): inertia of a point mass m at offset d.
Mat3 PointInertia(double m, const Vec3& d) {
  return m * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
}

}  // namespace

Vec3 GravityInBody(const Mat3& R_WB) { return R_WB.transpose() * Vec3(0.0, 0.0, -kGravity); }

LegDynamics::LegDynamics(const RobotModel& params)
    : kin_(params.kinematics()),
      l0_(params.link_lengths.yaw_to_pitch_m),
      l1_(params.link_lengths.femur_m),
      l2_(params.link_lengths.tibia_m),
      armature_(params.joint_armature_kgm2) {
  auto make = [](const LinkInertia& in) {
    Link link;
    link.mass = in.mass_kg;
    link.com = in.com_m;
    link.I_com = in.inertia_kgm2.asDiagonal();
    return link;
  };
  yaw_ = make(params.yaw_link);
  femur_ = make(params.femur);
  tibia_ = make(params.tibia);
  // Without wings the tibia composite is the tibia alone (a massless wing adds nothing).
  if (params.wings() != nullptr) {
    wing_ = make(params.wings()->link);
    winged_ = params.wings()->on_limb;
  }
}

LegDynamics::Link LegDynamics::TibiaComposite(bool with_wings, double wing_angle_rad) const {
  if (!with_wings) return tibia_;
  // Wing frames sit at the foot centre (l2, 0, 0) of the tibia, turned about its z axis.
  const Vec3 p_foot(l2_, 0.0, 0.0);
  const Mat3 R_a = Rz(wing_angle_rad), R_b = Rz(-wing_angle_rad);
  const Vec3 c_a = p_foot + R_a * wing_.com, c_b = p_foot + R_b * wing_.com;
  Link out;
  out.mass = tibia_.mass + 2.0 * wing_.mass;
  out.com = (tibia_.mass * tibia_.com + wing_.mass * (c_a + c_b)) / out.mass;
  out.I_com = tibia_.I_com + PointInertia(tibia_.mass, tibia_.com - out.com) +
              R_a * wing_.I_com * R_a.transpose() + PointInertia(wing_.mass, c_a - out.com) +
              R_b * wing_.I_com * R_b.transpose() + PointInertia(wing_.mass, c_b - out.com);
  return out;
}

Vec3 LegDynamics::Rnea(const Vec3& q, const Vec3& qd, const Vec3& qdd, const Vec3& a_base_L,
                       const Link& tibia, HipWrench* hip) const {
  const std::array<const Link*, 3> links = {&yaw_, &femur_, &tibia};
  // Kinematics of the chain in L: link frames R[i], joint origins o[i], joint axes z[i].
  std::array<Mat3, 3> R;
  std::array<Vec3, 4> o;   // o[3]: end of the chain (no child), unused by forces
  std::array<Vec3, 3> z;
  R[0] = Rz(q[0]);
  R[1] = R[0] * Ry(q[1]);
  R[2] = R[1] * Ry(q[2]);
  o[0] = Vec3::Zero();
  o[1] = o[0] + R[0] * Vec3(l0_, 0.0, 0.0);
  o[2] = o[1] + R[1] * Vec3(l1_, 0.0, 0.0);
  o[3] = o[2];
  z[0] = Vec3::UnitZ();
  z[1] = R[0] * Vec3::UnitY();
  z[2] = z[1];

  // Forward pass: angular velocity w, angular acceleration al, origin acceleration a_o, and
  // CoM acceleration a_c of each link.
  std::array<Vec3, 3> w, al, a_c, r;
  Vec3 w_prev = Vec3::Zero(), al_prev = Vec3::Zero(), a_o = a_base_L;
  for (int i = 0; i < 3; ++i) {
    if (i > 0) {
      const Vec3 d = o[i] - o[i - 1];
      a_o += al_prev.cross(d) + w_prev.cross(w_prev.cross(d));
    }
    w[i] = w_prev + z[i] * qd[i];
    al[i] = al_prev + z[i] * qdd[i] + w_prev.cross(z[i] * qd[i]);
    r[i] = R[i] * links[i]->com;
    a_c[i] = a_o + al[i].cross(r[i]) + w[i].cross(w[i].cross(r[i]));
    w_prev = w[i];
    al_prev = al[i];
  }

  // Backward pass: force f and moment n (about the joint origin) transmitted to each link by
  // its parent; the joint torque is the moment's component on the joint axis.
  Vec3 f_child = Vec3::Zero(), n_child = Vec3::Zero();
  Vec3 tau;
  for (int i = 2; i >= 0; --i) {
    const Link& link = *links[i];
    const Mat3 I = R[i] * link.I_com * R[i].transpose();
    const Vec3 f_link = link.mass * a_c[i];
    const Vec3 n = I * al[i] + w[i].cross(I * w[i]) + r[i].cross(f_link) + n_child +
                   (o[i + 1] - o[i]).cross(f_child);
    const Vec3 f = f_link + f_child;
    tau[i] = z[i].dot(n) + armature_ * qdd[i];
    f_child = f;
    n_child = n;
  }
  if (hip != nullptr) {   // o[0] is the limb origin: f_child, n_child are now link 0's
    hip->f_B_n = f_child;
    hip->n_B_nm = n_child;
  }
  return tau;
}

LegDynamics::HipWrench LegDynamics::MotionHipWrench(int limb, const Vec3& q, const Vec3& qd, const Vec3& qdd,
                                                    double wing_angle_rad) const {
  HipWrench w_L;
  Rnea(q, qd, qdd, Vec3::Zero(), TibiaComposite(Winged(limb), wing_angle_rad), &w_L);
  const Mat3& R_BL = kin_.R_BL(limb);
  HipWrench w_B;
  w_B.f_B_n = R_BL * w_L.f_B_n;
  w_B.n_B_nm = R_BL * w_L.n_B_nm;
  return w_B;
}

Vec3 LegDynamics::InverseDynamics(int limb, const Vec3& q, const Vec3& qd, const Vec3& qdd,
                                  const Vec3& g_B, double wing_angle_rad) const {
  const Vec3 g_L = kin_.R_BL(limb).transpose() * g_B;
  return Rnea(q, qd, qdd, -g_L, TibiaComposite(Winged(limb), wing_angle_rad));
}

Mat3 LegDynamics::MassMatrix(int limb, const Vec3& q, double wing_angle_rad) const {
  const Link tibia = TibiaComposite(Winged(limb), wing_angle_rad);
  Mat3 H;
  for (int j = 0; j < 3; ++j)
    H.col(j) = Rnea(q, Vec3::Zero(), Vec3::Unit(j), Vec3::Zero(), tibia);
  return H;
}

Vec3 LegDynamics::CoriolisTimesQd(int limb, const Vec3& q, const Vec3& qd, double wing_angle_rad) const {
  return Rnea(q, qd, Vec3::Zero(), Vec3::Zero(), TibiaComposite(Winged(limb), wing_angle_rad));
}

Mat3 LegDynamics::MassMatrix(const Vec3& q, double wing_angle_rad) const {
  const Link tibia = TibiaComposite(true, wing_angle_rad);
  Mat3 H;
  for (int j = 0; j < 3; ++j)
    H.col(j) = Rnea(q, Vec3::Zero(), Vec3::Unit(j), Vec3::Zero(), tibia);
  return H;
}

Vec3 LegDynamics::CoriolisTimesQd(const Vec3& q, const Vec3& qd, double wing_angle_rad) const {
  return Rnea(q, qd, Vec3::Zero(), Vec3::Zero(), TibiaComposite(true, wing_angle_rad));
}

Vec3 LegDynamics::Gravity(int limb, const Vec3& q, const Vec3& g_B, double wing_angle_rad) const {
  return InverseDynamics(limb, q, Vec3::Zero(), Vec3::Zero(), g_B, wing_angle_rad);
}

LegDynamicsTerms LegDynamics::Terms(int limb, const Vec3& q, const Vec3& qd, const Vec3& g_B,
                                    double wing_angle_rad) const {
  LegDynamicsTerms t;
  t.H = MassMatrix(limb, q, wing_angle_rad);
  t.Cqd = CoriolisTimesQd(limb, q, qd, wing_angle_rad);
  t.G = Gravity(limb, q, g_B, wing_angle_rad);
  return t;
}

FeedForwardStatus LegDynamics::FeedForwardTorque(int limb, const Vec3& q, const Vec3& qd,
                                                 const Vec3& xdd_ref_B, const Vec3& g_B,
                                                 Vec3* tau_ff, double wing_angle_rad) const {
  const LegDynamicsTerms t = Terms(limb, q, qd, g_B, wing_angle_rad);
  const Mat3 J = kin_.Jacobian(limb, q);
  if (std::abs(J.determinant()) < kMinJacobianDet) {
    // Near a singularity J^{-1} amplifies any error without bound: compensate only.
    *tau_ff = t.Cqd + t.G;
    return FeedForwardStatus::kSingularJacobian;
  }
  // D (4.9): qdd_ref = J^{-1} (xdd_ref - Jdot qd); D (4.10) then maps it through H.
  const Vec3 qdd_ref = J.partialPivLu().solve(xdd_ref_B - kin_.JacobianDot(limb, q, qd) * qd);
  *tau_ff = t.H * qdd_ref + t.Cqd + t.G;
  return FeedForwardStatus::kOk;
}

Mat3 LegDynamics::SwingScaling(int limb, const Vec3& q, double wing_angle_rad) const {
  return MassMatrix(limb, q, wing_angle_rad).diagonal().asDiagonal();
}

Mat3 LegDynamics::SwingScaling(const Vec3& q, double wing_angle_rad) const {
  return MassMatrix(q, wing_angle_rad).diagonal().asDiagonal();
}

}  // namespace alphred

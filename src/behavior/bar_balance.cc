#include "behavior/bar_balance.h"

#include <Eigen/Geometry>

#include "core/check.h"
#include "core/so3.h"

namespace alphred {

void BalanceContacts::Add(int limb, const Vec3& p_W_m) {
  ALPHRED_CHECK(count < kMaxBalancePoints, "more balance contacts than kMaxBalancePoints");
  point[count].limb = limb;
  point[count].p_W_m = p_W_m;
  ++count;
}

BarBalance::BarBalance(const RobotModel& model, const BarBalanceConfig& config)
    : model_(model),
      config_(config),
      inertia_B_(model.nominal_inertia_kgm2.asDiagonal()),
      solver_(std::make_unique<qp::DenseQpSolver>()) {
  sol_.z.resize(3 * kMaxBalancePoints);
  sol_.lam_lb.resize(3 * kMaxBalancePoints);
  sol_.lam_ub.resize(3 * kMaxBalancePoints);
  sol_.lam_lbA.resize(4 * kMaxBalancePoints);
  sol_.lam_ubA.resize(4 * kMaxBalancePoints);
}

const BalanceResult& BarBalance::Solve(const BalanceState& x, const BalanceTarget& ref, const BalanceContacts& contacts,
                                       const std::array<double, kNumLimbs>& load_fraction, const LimbArray3& p_WF_m) {
  for (int i = 0; i < kNumLimbs; ++i) {
    result_.F_W_n[i].setZero();
    result_.M_W_nm[i].setZero();
  }
  result_.ok = false;
  const int n_pts = contacts.count;
  if (n_pts == 0) return result_;
  const double m = model_.total_mass_kg;
  const BarBalanceConfig& c = config_;

  // The wrench the PD asks for, world frame, about the CoM.
  const Vec3 a_des = c.kp_com.cwiseProduct(ref.c_ref_W_m - x.c_W_m) + c.kd_com.cwiseProduct(ref.v_ref_W_mps - x.v_W_mps);
  const Vec3 F_des = m * (a_des + Vec3(0, 0, kGravity));
  // D (4.16) with Kp = kp_rot I_B, Kd = kd_rot I_B: the gains act per unit inertia.
  const Vec3 tau_B = So3PdTorque(x.R_WB, x.w_B_radps, ref.R_WD, Vec3::Zero(), c.kp_rot * inertia_B_,
                                 c.kd_rot * inertia_B_);
  const Vec3 tau_des = x.R_WB * tau_B;

  // A (6 x 3n): rows force then moment.
  Eigen::Matrix<double, 6, 3 * kMaxBalancePoints> A = Eigen::Matrix<double, 6, 3 * kMaxBalancePoints>::Zero();
  for (int k = 0; k < n_pts; ++k) {
    A.block<3, 3>(0, 3 * k).setIdentity();
    A.block<3, 3>(3, 3 * k) = Hat(contacts.point[k].p_W_m - x.c_W_m);
  }
  Eigen::Matrix<double, 6, 1> w_des, S;
  w_des << F_des, tau_des;
  S << c.force_row_weight, c.moment_row_weight;

  const int n = 3 * n_pts;
  qp_.Resize(n, 4 * n_pts);
  auto H = qp_.H();
  const auto Ab = A.leftCols(n);
  H = Ab.transpose() * S.asDiagonal() * Ab;
  H.diagonal().array() += c.force_weight;
  qp_.g.head(n) = -(Ab.transpose() * S.asDiagonal() * w_des);
  auto G = qp_.A();
  for (int k = 0; k < n_pts; ++k) {
    const int limb = contacts.point[k].limb;
    int per_limb = 0;
    for (int j = 0; j < n_pts; ++j) per_limb += contacts.point[j].limb == limb ? 1 : 0;
    const double fz_max = c.fz_max_n * load_fraction[limb] / per_limb;
    qp_.lb[3 * k + 2] = std::min(c.fz_min_n * load_fraction[limb], fz_max);
    qp_.ub[3 * k + 2] = fz_max;
    // Friction pyramid: +-f_x - mu f_z <= 0, +-f_y - mu f_z <= 0.
    for (int r = 0; r < 4; ++r) {
      const int row = 4 * k + r;
      G(row, 3 * k + r / 2) = (r % 2 == 0) ? 1.0 : -1.0;
      G(row, 3 * k + 2) = -c.mu;
      qp_.ubA[row] = 0.0;
    }
  }
  const qp::QpResult res = solver_->Solve(qp_, sol_);
  result_.ok = res.status == qp::QpStatus::kConverged;
  for (int k = 0; k < n_pts; ++k) {
    Vec3 f = sol_.z.segment<3>(3 * k);
    if (!result_.ok || !f.allFinite()) f.setZero();
    result_.f_W_n[k] = f;
    const int limb = contacts.point[k].limb;
    result_.F_W_n[limb] += f;
    result_.M_W_nm[limb] += (contacts.point[k].p_W_m - p_WF_m[limb]).cross(f);
  }
  return result_;
}

Vec3 BarBalance::StanceTorque(int limb, const Vec3& q_rad, const Mat3& R_WB) const {
  const LegKinematics& kin = model_.kinematics();
  const Mat3 J_v = kin.Jacobian(limb, q_rad);
  // Tibia angular Jacobian in B: hip yaw about z_L (= z_B), hip pitch and knee about y_yaw.
  const Mat3 R_BL = Eigen::AngleAxisd(model_.limbs[limb].limb_angle_rad, Vec3::UnitZ()).toRotationMatrix();
  const Vec3 z_B = Vec3::UnitZ();
  const Vec3 y_yaw_B = R_BL * Eigen::AngleAxisd(q_rad[0], Vec3::UnitZ()).toRotationMatrix() * Vec3::UnitY();
  const Vec3 F_B = R_WB.transpose() * result_.F_W_n[limb];
  const Vec3 M_B = R_WB.transpose() * result_.M_W_nm[limb];
  Vec3 tau = -J_v.transpose() * F_B;
  tau[0] -= z_B.dot(M_B);
  tau[1] -= y_yaw_B.dot(M_B);
  tau[2] -= y_yaw_B.dot(M_B);
  return tau;
}

}  // namespace alphred

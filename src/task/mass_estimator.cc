#include "task/mass_estimator.h"

#include <cmath>

#include <Eigen/Cholesky>

namespace alphred::task {
namespace {

constexpr int kPitch = 1;   // hip pitch in (hip yaw, hip pitch, knee)

bool Valid(const GripperLimbSample& s) {
  return s.limb >= 0 && s.limb < kNumLimbs && s.q_rad.allFinite() && s.tau_nm.allFinite() && s.J_BP.allFinite() &&
         s.n_B.allFinite();
}

// Below this |moment arm| x |g| (N m per kg of box) the weight is not observable: 1 mm of lever.
constexpr double kMinMomentPerKg = 1e-3 * kGravity;

}  // namespace

const char* ToString(MassEstimateStatus status) {
  switch (status) {
    case MassEstimateStatus::kOk: return "ok";
    case MassEstimateStatus::kDegeneratePose: return "degenerate_pose";
    case MassEstimateStatus::kInvalidInput: return "invalid_input";
  }
  return "?";
}

MassEstimate HipPitchMassEstimate(const LegDynamics& dynamics, const std::array<GripperLimbSample, 2>& limbs,
                                  const Vec3& g_B, double clamp_force_n) {
  MassEstimate out;
  if (!Valid(limbs[0]) || !Valid(limbs[1]) || !g_B.allFinite() || !std::isfinite(clamp_force_n)) return out;
  double num = 0.0, den = 0.0;
  std::array<double, 2> a{}, rhs{};
  for (int i = 0; i < 2; ++i) {
    const GripperLimbSample& s = limbs[i];
    const double dtau = s.tau_nm[kPitch] - dynamics.Gravity(s.limb, s.q_rad, g_B)[kPitch];
    a[i] = s.J_BP.col(kPitch).dot(g_B);   // (J^T g_B)_pitch
    const double c = s.J_BP.col(kPitch).dot(s.n_B);
    rhs[i] = clamp_force_n * c - dtau;     // = (m / 2) a_i
    num += a[i] * rhs[i];
    den += a[i] * a[i];
  }
  if (den < 2.0 * kMinMomentPerKg * kMinMomentPerKg) {
    out.status = MassEstimateStatus::kDegeneratePose;
    return out;
  }
  out.mass_kg = 2.0 * num / den;
  out.clamp_force_n = clamp_force_n;
  double ss = 0.0;
  for (int i = 0; i < 2; ++i) ss += std::pow(0.5 * out.mass_kg * a[i] - rhs[i], 2);
  out.residual_rms_nm = std::sqrt(ss / 2.0);
  out.status = MassEstimateStatus::kOk;
  return out;
}

MassEstimate LeastSquaresMassEstimate(const LegDynamics& dynamics, const std::array<GripperLimbSample, 2>& limbs,
                                      const Vec3& g_B, bool estimate_split) {
  MassEstimate out;
  if (!Valid(limbs[0]) || !Valid(limbs[1]) || !g_B.allFinite()) return out;
  // Rows: the six joint torques; columns: (m, m s, F).
  Eigen::Matrix<double, 6, 3> A;
  Eigen::Matrix<double, 6, 1> b;
  for (int i = 0; i < 2; ++i) {
    const GripperLimbSample& s = limbs[i];
    const Vec3 Jg = s.J_BP.transpose() * g_B;
    const double sign = i == 0 ? 1.0 : -1.0;   // w_1 = 1/2 + s, w_2 = 1/2 - s
    A.block<3, 1>(3 * i, 0) = -0.5 * Jg;
    A.block<3, 1>(3 * i, 1) = -sign * Jg;
    A.block<3, 1>(3 * i, 2) = s.J_BP.transpose() * s.n_B;
    b.segment<3>(3 * i) = s.tau_nm - dynamics.Gravity(s.limb, s.q_rad, g_B);
  }
  if (A.col(0).norm() < kMinMomentPerKg) {
    out.status = MassEstimateStatus::kDegeneratePose;
    return out;
  }
  // Columns scaled to unit norm so the conditioning test below is in relative terms.
  Vec3 theta = Vec3::Zero();
  if (estimate_split) {
    const Vec3 scale = A.colwise().norm().transpose().cwiseMax(1e-12);
    const Eigen::Matrix<double, 6, 3> As = A * scale.cwiseInverse().asDiagonal();
    const Mat3 N = As.transpose() * As;
    const Eigen::LDLT<Mat3> ldlt(N);
    if (ldlt.info() != Eigen::Success || ldlt.rcond() < 1e-10) {
      out.status = MassEstimateStatus::kDegeneratePose;
      return out;
    }
    theta = ldlt.solve(As.transpose() * b).cwiseQuotient(scale);
  } else {
    Eigen::Matrix<double, 6, 2> A2;
    A2.col(0) = A.col(0);
    A2.col(1) = A.col(2);
    const Vec2 scale = A2.colwise().norm().transpose().cwiseMax(1e-12);
    const Eigen::Matrix<double, 6, 2> As = A2 * scale.cwiseInverse().asDiagonal();
    const Mat2 N = As.transpose() * As;
    const Eigen::LDLT<Mat2> ldlt(N);
    if (ldlt.info() != Eigen::Success || ldlt.rcond() < 1e-10) {
      out.status = MassEstimateStatus::kDegeneratePose;
      return out;
    }
    const Vec2 t2 = ldlt.solve(As.transpose() * b).cwiseQuotient(scale);
    theta = Vec3(t2.x(), 0.0, t2.y());
  }
  out.mass_kg = theta.x();
  out.weight_split = out.mass_kg != 0.0 ? theta.y() / out.mass_kg : 0.0;
  out.clamp_force_n = theta.z();
  out.residual_rms_nm = std::sqrt((A * theta - b).squaredNorm() / 6.0);
  out.status = MassEstimateStatus::kOk;
  return out;
}

}  // namespace alphred::task

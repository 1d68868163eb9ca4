#include "behavior/stance_force_qp.h"

#include <algorithm>
#include <cmath>

namespace alphred {
namespace {

// cos(pi / 8): the octagon's faces lie this far out, as a fraction of the circle's radius.
constexpr double kInscribed = 0.92387953251128674;

Mat3 Hat(const Vec3& r) {
  Mat3 m;
  m << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  return m;
}

}  // namespace

StanceForceQp::StanceForceQp(const StanceForceConfig& config)
    : config_(config), qp_(std::make_unique<qp::DenseQp>()), sol_(std::make_unique<qp::DenseSolution>()) {}

StanceForceQp::~StanceForceQp() = default;

StanceForceResult StanceForceQp::Solve(const std::array<StanceFoot, kNumLimbs>& feet, const Vec6& w) {
  StanceForceResult out;
  std::array<int, kNumLimbs> var{};   // first variable of each stance foot, -1 otherwise
  int n = 0;
  for (int i = 0; i < kNumLimbs; ++i) {
    var[i] = feet[i].stance ? n : -1;
    n += feet[i].stance ? 3 : 0;
  }
  if (n == 0) {
    out.wrench_error = -w;
    return out;
  }
  Eigen::Matrix<double, 6, 3 * kNumLimbs> A = Eigen::Matrix<double, 6, 3 * kNumLimbs>::Zero();
  for (int i = 0; i < kNumLimbs; ++i) {
    if (var[i] < 0) continue;
    A.block<3, 3>(0, var[i]).setIdentity();
    A.block<3, 3>(3, var[i]) = Hat(feet[i].r_W_m);
  }
  Vec6 s;
  s << Vec3::Constant(config_.force_weight), Vec3::Constant(config_.moment_weight);
  // Fixed-size products (the unused columns of A are zero), then the n x n corner.
  const Eigen::Matrix<double, 3 * kNumLimbs, 6> AtS = A.transpose() * s.asDiagonal();
  const Eigen::Matrix<double, 3 * kNumLimbs, 3 * kNumLimbs> H = AtS * A;
  const Eigen::Matrix<double, 3 * kNumLimbs, 1> g = -(AtS * w);
  qp::DenseQp& qp = *qp_;
  qp.Resize(n, 4 * (n / 3) * 2);
  qp.H() = H.topLeftCorner(n, n);
  qp.H().diagonal().array() += config_.alpha;
  qp.g.head(n) = g.head(n);
  qp.constant = 0.5 * w.dot(s.asDiagonal() * w);
  const double mu = config_.mu;
  for (int i = 0, row = 0; i < kNumLimbs; ++i) {
    if (var[i] < 0) continue;
    const int k = var[i];
    qp.lb[k + 2] = feet[i].fz_min_n;
    qp.ub[k + 2] = std::max(feet[i].fz_min_n, feet[i].fz_max_n);
    // D (4.36) with eight faces: +-n_k . f_xy - cos(pi/8) mu f_z <= 0.
    for (int face = 0; face < 4; ++face) {
      const double a = face * 0.25 * 3.14159265358979323846;
      for (double sign : {1.0, -1.0}) {
        qp.A()(row, k) = sign * std::cos(a);
        qp.A()(row, k + 1) = sign * std::sin(a);
        qp.A()(row, k + 2) = -kInscribed * mu;
        qp.ubA[row] = 0.0;
        ++row;
      }
    }
  }
  const qp::QpResult r = solver_.Solve(qp, *sol_);
  Eigen::Matrix<double, 3 * kNumLimbs, 1> f = Eigen::Matrix<double, 3 * kNumLimbs, 1>::Zero();
  if (r.status == qp::QpStatus::kConverged && sol_->z.head(n).allFinite()) {
    f.head(n) = sol_->z.head(n);
    out.ok = true;
  } else {
    // Fallback: equal shares of the desired force, clamped into the bounds (always finite).
    for (int i = 0; i < kNumLimbs; ++i) {
      if (var[i] < 0) continue;
      Vec3 fi = w.head<3>() / (n / 3);
      if (!fi.allFinite()) fi = Vec3::Zero();
      fi.z() = std::clamp(fi.z(), feet[i].fz_min_n, std::max(feet[i].fz_min_n, feet[i].fz_max_n));
      const double cap = kInscribed * mu * fi.z();   // inside every face of the octagon
      const double t = std::hypot(fi.x(), fi.y());
      if (t > cap) fi.head<2>() *= cap / t;
      f.segment<3>(var[i]) = fi;
    }
  }
  for (int i = 0; i < kNumLimbs; ++i) out.f_W_n[i] = var[i] < 0 ? Vec3::Zero() : Vec3(f.segment<3>(var[i]));
  out.wrench_error = A * f - w;
  return out;
}

}  // namespace alphred

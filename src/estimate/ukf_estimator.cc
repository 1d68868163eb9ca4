#include "estimate/ukf_estimator.h"

#include <cmath>

namespace alphred::estimate {

UkfEstimator::UkfEstimator(const RobotModel& params, const FilterConfig& config)
    : LegImuFilter(params, config), s_llt_(kMaxMeasDim) {}

bool UkfEstimator::DrawPoints() {
  llt_.compute(P_);
  if (llt_.info() != Eigen::Success) return false;
  const double scale = std::sqrt(static_cast<double>(kErrorDim));   // sqrt(n + lambda), lambda = 0
  const ErrorCov& L = llt_.matrixLLT();   // lower triangle holds L
  for (int j = 0; j < kErrorDim; ++j) {
    ErrorVec d = ErrorVec::Zero();
    d.tail(kErrorDim - j) = scale * L.col(j).tail(kErrorDim - j);
    points_[2 * j] = BoxPlus(x_, d);
    points_[2 * j + 1] = BoxPlus(x_, -d);
  }
  return true;
}

void UkfEstimator::Predict(const ProcessInput& u, double dt_s, const ProcessNoise& q) {
  ProcessNoiseCovariance(q, dt_s, &Q_);
  const NominalState centre = Propagate(x_, u, dt_s);
  if (!DrawPoints()) {   // P lost definiteness (not seen in any run): move the mean, widen P
    x_ = centre;
    P_ += Q_;
    return;
  }
  for (NominalState& p : points_) p = Propagate(p, u, dt_s);
  const double w = 1.0 / kPoints;
  ErrorVec mean = ErrorVec::Zero();
  for (int j = 0; j < kPoints; ++j) {
    dev_.col(j) = BoxMinus(points_[j], centre);
    mean += w * dev_.col(j);
  }
  x_ = BoxPlus(centre, mean);
  // Deviations from the new mean, to first order in the (small) mean shift.
  for (int j = 0; j < kPoints; ++j) dev_.col(j) -= mean;
  P_.noalias() = w * dev_ * dev_.transpose();
  P_ += Q_;
}

void UkfEstimator::Correct(const FootMeasurements& m) {
  if (!DrawPoints()) return;   // skip the update rather than apply a broken one
  const int rows = m.rows();
  z_.resize(rows, kPoints);
  const double w = 1.0 / kPoints;
  for (int j = 0; j < kPoints; ++j) {
    dev_.col(j) = BoxMinus(points_[j], x_);
    for (int k = 0; k < m.count; ++k) {
      z_.block<3, 1>(3 * k, j) = FootMeasurement(points_[j], m.foot[k]);   // D (2.7)
      if (m.ground) z_(3 * m.count + k, j) = FootHeight(points_[j], m.foot[k]);
    }
  }
  z_mean_ = w * z_.rowwise().sum();
  z_.colwise() -= z_mean_;
  S_.noalias() = w * z_ * z_.transpose();
  for (int k = 0; k < m.count; ++k) {
    S_.block<3, 3>(3 * k, 3 * k) += m.var_m2[k] * Mat3::Identity();
    if (m.ground) S_(3 * m.count + k, 3 * m.count + k) += m.height_var_m2;
  }
  C_.noalias() = w * dev_ * z_.transpose();
  s_llt_.compute(S_);
  if (s_llt_.info() != Eigen::Success) return;
  K_ = s_llt_.solve(C_.transpose()).transpose();
  innovation_.resize(rows);
  for (int k = 0; k < m.count; ++k) {
    innovation_.segment<3>(3 * k) = m.s_B_m[k];
    if (m.ground) innovation_[3 * m.count + k] = m.height_m;
  }
  innovation_ -= z_mean_;
  x_ = BoxPlus(x_, K_ * innovation_);
  P_.noalias() -= K_ * C_.transpose();   // K S K^T = C S^-1 C^T = K C^T
}

}  // namespace alphred::estimate

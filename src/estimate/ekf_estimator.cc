#include "estimate/ekf_estimator.h"

namespace alphred::estimate {

EkfEstimator::EkfEstimator(const RobotModel& params, const FilterConfig& config)
    : LegImuFilter(params, config), llt_(kMaxMeasDim) {}

void EkfEstimator::Predict(const ProcessInput& u, double dt_s, const ProcessNoise& q) {
  ProcessJacobian(x_, u, dt_s, &F_);   // at the prior, before x_ moves
  ProcessNoiseCovariance(q, dt_s, &Q_);
  x_ = Propagate(x_, u, dt_s);
  A_.noalias() = F_ * P_;
  P_.noalias() = A_ * F_.transpose();
  P_ += Q_;
}

void EkfEstimator::Correct(const FootMeasurements& m) {
  const int rows = m.rows();
  y_.resize(rows);
  H_.setZero(rows, kErrorDim);
  S_.setZero(rows, rows);
  Eigen::Matrix<double, 3, kErrorDim> Hi;
  for (int k = 0; k < m.count; ++k) {
    const int foot = m.foot[k];
    y_.segment<3>(3 * k) = m.s_B_m[k] - FootMeasurement(x_, foot);   // D (2.7)
    FootMeasurementJacobian(x_, foot, &Hi);
    H_.middleRows<3>(3 * k) = Hi;
    S_.block<3, 3>(3 * k, 3 * k) = m.var_m2[k] * Mat3::Identity();
    if (!m.ground) continue;
    const int g = 3 * m.count + k;
    y_[g] = m.height_m - FootHeight(x_, foot);
    H_(g, FootIndex(foot) + 2) = 1.0;
    S_(g, g) = m.height_var_m2;
  }
  PHt_.noalias() = P_ * H_.transpose();
  S_.noalias() += H_ * PHt_;
  llt_.compute(S_);
  if (llt_.info() != Eigen::Success) return;   // S is R_s + PSD: only a broken P gets here
  K_ = llt_.solve(PHt_.transpose()).transpose();
  x_ = BoxPlus(x_, K_ * y_);
  // Joseph form: (I - K H) P (I - K H)^T + K R_s K^T, positive semi-definite in rounding.
  A_.setIdentity();
  A_.noalias() -= K_ * H_;
  F_.noalias() = A_ * P_;
  P_.noalias() = F_ * A_.transpose();
  for (int k = 0; k < m.count; ++k) {
    P_.noalias() += m.var_m2[k] * K_.middleCols<3>(3 * k) * K_.middleCols<3>(3 * k).transpose();
    if (m.ground) P_.noalias() += m.height_var_m2 * K_.col(3 * m.count + k) * K_.col(3 * m.count + k).transpose();
  }
}

}  // namespace alphred::estimate

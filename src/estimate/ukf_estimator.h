// The UKF of D 2.3.1 (D cites Bloesch et al. 2013, "slippery terrain") on the same model and
// measurements as the EKF (leg_imu_model.h, LegImuFilter), with sigma points in the error
// state (the orientation perturbed on the manifold, x [+] dx):
//   chi_0 = x,  chi_{+-j} = x [+] (+- sqrt(n + lambda) L_j),  L L^T = P,  n = 27,
// with alpha = 1, beta = 0, kappa = 0 (lambda = 0): weights 1/(2n) on the 2n points and 0 on
// the centre, which reproduces the mean and covariance of a linear map exactly.
//  - Predict: every point through Propagate (D (2.1)-(2.6)); the mean is chi_0+ [+] sum_j w_j
//    (chi_j+ [-] chi_0+), the covariance sum_j w_j d_j d_j^T + Q with d_j = chi_j+ [-] mean.
//  - Correct: points redrawn from the prediction, through D (2.7) for the feet in contact;
//    z_hat = sum w_j z_j, S = sum w_j dz dz^T + R_s, C = sum w_j dx dz^T, K = C S^-1,
//    x <- x [+] K (s - z_hat), P <- P - K S K^T.
#pragma once

#include <array>

#include "estimate/leg_imu_filter.h"

namespace alphred::estimate {

class UkfEstimator final : public LegImuFilter {
 public:
  UkfEstimator(const RobotModel& params, const FilterConfig& config);
  UkfEstimator(RobotModel&&, const FilterConfig&) = delete;   // keeps a reference to the model
  const char* name() const override { return "ukf"; }

 protected:
  void Predict(const ProcessInput& u, double dt_s, const ProcessNoise& q) override;
  void Correct(const FootMeasurements& m) override;

 private:
  static constexpr int kPoints = 2 * kErrorDim;   // the centre carries weight 0
  using MeasVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxMeasDim, 1>;
  using MeasCov = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxMeasDim, kMaxMeasDim>;
  using CrossCov = Eigen::Matrix<double, kErrorDim, Eigen::Dynamic, 0, kErrorDim, kMaxMeasDim>;
  using MeasPoints = Eigen::Matrix<double, Eigen::Dynamic, kPoints, 0, kMaxMeasDim, kPoints>;

  // Fills points_ with x_ [+] (+- sqrt(n) L_j); false when P_ is not positive definite.
  bool DrawPoints();

  std::array<NominalState, kPoints> points_;
  Eigen::Matrix<double, kErrorDim, kPoints> dev_;   // point deviations in error coordinates
  ErrorCov Q_;
  Eigen::LLT<ErrorCov> llt_;
  MeasPoints z_;
  MeasVec z_mean_, innovation_;
  MeasCov S_;
  CrossCov C_, K_;
  Eigen::LLT<MeasCov> s_llt_;
};

}  // namespace alphred::estimate

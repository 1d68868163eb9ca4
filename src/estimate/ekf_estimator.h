// The error-state EKF of D 2.3.1 (Bloesch et al. 2013): IMU prediction D (2.1)-(2.6) with the
// covariance through the error-state Jacobian F, P+ = F P F^T + Q, and the leg-kinematics
// update D (2.7) for the feet in contact, linearised at the prediction:
//   y = [s_i - R^T (p_i - r)]_i,  S = H P H^T + R_s,  K = P H^T S^-1,
//   x <- x [+] K y,  P <- (I - K H) P (I - K H)^T + K R_s K^T   (Joseph form).
// The model, the contact handling and the initialisation are LegImuFilter's.
#pragma once

#include "estimate/leg_imu_filter.h"

namespace alphred::estimate {

class EkfEstimator final : public LegImuFilter {
 public:
  EkfEstimator(const RobotModel& params, const FilterConfig& config);
  EkfEstimator(RobotModel&&, const FilterConfig&) = delete;   // keeps a reference to the model
  const char* name() const override { return "ekf"; }

 protected:
  void Predict(const ProcessInput& u, double dt_s, const ProcessNoise& q) override;
  void Correct(const FootMeasurements& m) override;

 private:
  // Workspace, sized at compile time (up to 4 feet, 12 rows).
  using MeasVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxMeasDim, 1>;
  using MeasJac = Eigen::Matrix<double, Eigen::Dynamic, kErrorDim, Eigen::RowMajor, kMaxMeasDim, kErrorDim>;
  using MeasCov = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxMeasDim, kMaxMeasDim>;
  using Gain = Eigen::Matrix<double, kErrorDim, Eigen::Dynamic, 0, kErrorDim, kMaxMeasDim>;
  ErrorCov F_, Q_, A_;
  MeasVec y_;
  MeasJac H_;
  MeasCov S_;
  Gain PHt_, K_;
  Eigen::LLT<MeasCov> llt_;
};

}  // namespace alphred::estimate

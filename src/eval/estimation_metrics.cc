#include "eval/estimation_metrics.h"

#include <cmath>
#include <limits>

#include "core/so3.h"

namespace alphred {

void EstimationAccumulator::Add(const StateEstimator& estimator, const hal::GroundTruth& truth) {
  const BodyState& x = estimator.state();
  if (!x.valid) return;
  if (!started_) {
    last_W_m_ = truth.p_WB_m;
    started_ = true;
  }
  distance_m_ += (truth.p_WB_m - last_W_m_).head<2>().norm();
  last_W_m_ = truth.p_WB_m;
  vel_sq_sum_ += (x.v_WB_mps - truth.v_WB_mps).squaredNorm();
  const Vec3 rpy_hat = RollPitchYaw(x.q_WB.toRotationMatrix());
  const Vec3 rpy = RollPitchYaw(truth.q_WB.toRotationMatrix());
  const double two_pi = 2.0 * 3.14159265358979323846;
  const double d_roll = std::remainder(rpy_hat.x() - rpy.x(), two_pi);
  const double d_pitch = std::remainder(rpy_hat.y() - rpy.y(), two_pi);
  tilt_sq_sum_ += d_roll * d_roll + d_pitch * d_pitch;
  final_yaw_error_rad_ = std::remainder(rpy_hat.z() - rpy.z(), two_pi);
  final_error_m_ = (x.p_WB_m - truth.p_WB_m).head<2>().norm();
  ++samples_;
  BodyCov P;
  if (estimator.BodyCovariance(&P)) {
    const double nees = BodyNees(x, P, truth.p_WB_m, truth.q_WB, truth.v_WB_mps);
    if (std::isfinite(nees)) {
      nees_sum_ += nees;
      ++nees_samples_;
    }
  }
}

EstimationMetrics EstimationAccumulator::Finish() const {
  EstimationMetrics m;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  m.final_position_error_m = final_error_m_;
  m.position_drift_per_m = distance_m_ > 0.01 ? final_error_m_ / distance_m_ : nan;
  m.velocity_rmse_mps = samples_ ? std::sqrt(vel_sq_sum_ / samples_) : nan;
  m.roll_pitch_rmse_rad = samples_ ? std::sqrt(tilt_sq_sum_ / samples_) : nan;
  m.yaw_drift_rad = final_yaw_error_rad_;
  m.nees_mean = nees_samples_ ? nees_sum_ / nees_samples_ : nan;
  m.nees_samples = nees_samples_;
  return m;
}

}  // namespace alphred

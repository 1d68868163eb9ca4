// Scores a state estimator against the simulator's ground truth for summary.json's
// `estimation` object. Fed at every estimator tick, after the update, with the truth at the
// same instant; no allocation.
//  - position_drift_per_m: horizontal |p_hat - p| at the end over the horizontal distance the
//    base travelled (NaN below 1 cm of travel);
//  - velocity_rmse_mps: RMS over ticks of |v_hat - v| (world, 3D);
//  - roll_pitch_rmse_rad: RMS over ticks of the tilt error sqrt(d_roll^2 + d_pitch^2);
//  - yaw_drift_rad: yaw_hat - yaw at the end, wrapped to [-pi, pi];
//  - nees_mean: mean over ticks of the 9-dof body NEES (BodyNees; 9 for a consistent filter),
//    NaN for an estimator without covariance.
#pragma once

#include "estimate/state_estimator.h"
#include "hal/robot_io.h"

namespace alphred {

struct EstimationMetrics {
  double position_drift_per_m = 0.0;
  double final_position_error_m = 0.0;   // horizontal
  double velocity_rmse_mps = 0.0;
  double roll_pitch_rmse_rad = 0.0;
  double yaw_drift_rad = 0.0;
  double nees_mean = 0.0;
  long nees_samples = 0;
};

class EstimationAccumulator {
 public:
  void Add(const StateEstimator& estimator, const hal::GroundTruth& truth);
  EstimationMetrics Finish() const;

 private:
  bool started_ = false;
  Vec3 last_W_m_ = Vec3::Zero();
  double distance_m_ = 0.0;
  double vel_sq_sum_ = 0.0, tilt_sq_sum_ = 0.0, nees_sum_ = 0.0;
  long samples_ = 0, nees_samples_ = 0;
  double final_error_m_ = 0.0, final_yaw_error_rad_ = 0.0;
};

}  // namespace alphred

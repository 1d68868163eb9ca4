// Scores a run for summary.json (DESIGN.md): fall detection, distance and speed, tracking
// errors after the first second, attitude extremes, cost of transport (D 2.1, after
// Tucker's specific resistance: positive mechanical joint power over m g v) and peak torque
// fractions. Fed once per HAL tick; no allocation.
#pragma once

#include <array>

#include "control/controller.h"
#include "hal/robot_io.h"

namespace alphred {

struct FallCriteria {
  double nominal_height_m = 0.4;   // "fell" below half of this
  double max_tilt_rad = 1.0;       // |roll| or |pitch| above this
  bool body_contact_allowed = false;   // caster mode rides on the belly
  // The height test is armed once the base has been above half its nominal height, or at
  // this time if it never gets there (a robot that never stands up has fallen).
  double arm_height_by_s = 3.0;
};

struct RunMetrics {
  double sim_time_s = 0.0;
  bool fell = false;
  double fall_time_s = -1.0;
  const char* fall_reason = "";   // static string
  double distance_m = 0.0;            // horizontal path length of the base
  double displacement_m = 0.0;        // straight-line horizontal distance from the start
  double mean_speed_mps = 0.0;        // distance over simulated time
  double velocity_tracking_rmse_mps = 0.0;
  double yaw_rate_tracking_rmse_radps = 0.0;
  double yaw_error_rmse_rad = 0.0;    // yaw against the controller's desired yaw, after 1 s
  double max_abs_roll_rad = 0.0;
  double max_abs_pitch_rad = 0.0;
  double min_base_height_m = 1e9;
  double final_base_height_m = 0.0;
  double cost_of_transport = 0.0;     // NaN when the robot did not travel (written as null)
  double positive_work_j = 0.0;
  std::array<double, 3> peak_torque_fraction{};   // hip yaw, hip pitch, knee modules
};

class MetricsAccumulator {
 public:
  MetricsAccumulator(const FallCriteria& criteria, double mass_kg, double peak_torque_nm);

  // truth: simulated state; command: the user's body-frame velocity; motor_tau_nm: module
  // torques; positive_power_w: sum of max(tau qd, 0) over joints; dt_s: tick.
  // reference: the controller's desired pose (for the yaw error of D Fig. 4.13-4.14).
  void Add(const hal::GroundTruth& truth, const VelocityCommand& command, const BodyReference& reference,
           const JointVector& motor_tau_nm, double positive_power_w, double dt_s);
  RunMetrics Finish() const;
  // The current mode's nominal base height from the next Add() on (DESIGN.md: "fell" is
  // below half the current mode's nominal): the mode machine's state changes it (on the
  // casters 0.095 m, standing 0.4 m).
  void SetNominalHeight(double nominal_height_m) { criteria_.nominal_height_m = nominal_height_m; }
  bool fell() const { return m_.fell; }
  double fall_time_s() const { return m_.fall_time_s; }

 private:
  FallCriteria criteria_;
  double mass_kg_, peak_torque_nm_;
  RunMetrics m_;
  bool started_ = false;
  bool height_armed_ = false;
  Vec3 start_W_m_ = Vec3::Zero(), last_W_m_ = Vec3::Zero();
  double vel_sq_sum_ = 0.0, yaw_sq_sum_ = 0.0, yaw_err_sq_sum_ = 0.0;
  long tracked_ = 0;
};

}  // namespace alphred

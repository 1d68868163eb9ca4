#include "core/so3.h"
#include "eval/run_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace alphred {
namespace {

constexpr double kTrackAfterS = 1.0;   // DESIGN.md: tracking errors after the first second


}  // namespace

MetricsAccumulator::MetricsAccumulator(const FallCriteria& criteria, double mass_kg, double peak_torque_nm)
    : criteria_(criteria), mass_kg_(mass_kg), peak_torque_nm_(peak_torque_nm) {}

void MetricsAccumulator::Add(const hal::GroundTruth& truth, const VelocityCommand& command,
                             const BodyReference& reference, const JointVector& motor_tau_nm,
                             double positive_power_w, double dt_s) {
  const Vec3& p = truth.p_WB_m;
  if (!started_) {
    start_W_m_ = last_W_m_ = p;
    started_ = true;
  }
  const double t = truth.t_s;
  m_.sim_time_s = t;
  m_.distance_m += (p - last_W_m_).head<2>().norm();
  last_W_m_ = p;
  m_.displacement_m = (p - start_W_m_).head<2>().norm();

  const Vec3 rpy = RollPitchYaw(truth.q_WB.toRotationMatrix());
  m_.max_abs_roll_rad = std::max(m_.max_abs_roll_rad, std::abs(rpy.x()));
  m_.max_abs_pitch_rad = std::max(m_.max_abs_pitch_rad, std::abs(rpy.y()));
  m_.min_base_height_m = std::min(m_.min_base_height_m, p.z());
  m_.final_base_height_m = p.z();
  m_.positive_work_j += positive_power_w * dt_s;
  for (int i = 0; i < kNumLimbs; ++i)
    for (int j = 0; j < 3; ++j)
      m_.peak_torque_fraction[j] = std::max(m_.peak_torque_fraction[j], std::abs(motor_tau_nm[3 * i + j]) / peak_torque_nm_);

  if (t >= kTrackAfterS) {
    // Body-frame horizontal velocity: world velocity turned by -yaw.
    const double c = std::cos(rpy.z()), s = std::sin(rpy.z());
    const double vx = c * truth.v_WB_mps.x() + s * truth.v_WB_mps.y();
    const double vy = -s * truth.v_WB_mps.x() + c * truth.v_WB_mps.y();
    vel_sq_sum_ += (vx - command.vx_mps) * (vx - command.vx_mps) + (vy - command.vy_mps) * (vy - command.vy_mps);
    // Yaw rate: world z component of the angular velocity.
    const double yaw_rate = (truth.q_WB * truth.w_B_radps).z();
    yaw_sq_sum_ += (yaw_rate - command.yaw_rate_radps) * (yaw_rate - command.yaw_rate_radps);
    const double yaw_err = std::remainder(rpy.z() - reference.rpy_rad.z(), 2.0 * 3.14159265358979323846);
    yaw_err_sq_sum_ += yaw_err * yaw_err;
    ++tracked_;
  }

  if (!m_.fell) {
    const double half = 0.5 * criteria_.nominal_height_m;
    if (p.z() > half) height_armed_ = true;
    if (t >= criteria_.arm_height_by_s) height_armed_ = true;
    const char* reason = nullptr;
    if (height_armed_ && p.z() < half) reason = "base below half its nominal height";
    else if (std::abs(rpy.x()) > criteria_.max_tilt_rad) reason = "|roll| above 1 rad";
    else if (std::abs(rpy.y()) > criteria_.max_tilt_rad) reason = "|pitch| above 1 rad";
    else if (truth.body_contact && !criteria_.body_contact_allowed) reason = "body touched the ground";
    if (reason) {
      m_.fell = true;
      m_.fall_time_s = t;
      m_.fall_reason = reason;
    }
  }
}

RunMetrics MetricsAccumulator::Finish() const {
  RunMetrics out = m_;
  if (out.sim_time_s > 0) out.mean_speed_mps = out.distance_m / out.sim_time_s;
  if (tracked_ > 0) {
    out.velocity_tracking_rmse_mps = std::sqrt(vel_sq_sum_ / tracked_);
    out.yaw_rate_tracking_rmse_radps = std::sqrt(yaw_sq_sum_ / tracked_);
    out.yaw_error_rmse_rad = std::sqrt(yaw_err_sq_sum_ / tracked_);
  }
  // Below a centimetre of travel the ratio means nothing.
  out.cost_of_transport = out.distance_m > 0.01
                              ? out.positive_work_j / (mass_kg_ * kGravity * out.distance_m)
                              : std::numeric_limits<double>::quiet_NaN();
  if (out.min_base_height_m > 1e8) out.min_base_height_m = 0.0;
  return out;
}

}  // namespace alphred

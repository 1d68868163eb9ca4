#include "gait/footstep_planner.h"

#include <cmath>

#include "core/config_error.h"

namespace alphred {
namespace {

Eigen::Matrix2d Rot2(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  return R;
}

}  // namespace

FootstepPlanner::FootstepPlanner(const RobotModel& params, ModePoseId pose_id, const FootstepConfig& config)
    : config_(config) {
  const ModePose& pose = params.mode_pose(pose_id);
  for (int i = 0; i < kNumLimbs; ++i) nominal_xy_B_[i] = pose.foot_pos_B_m[i].head<2>();
  nominal_height_m_ = pose.base_height_m;
  foot_radius_m_ = params.foot_radius_m;
  if (!(config_.capture_point_threshold_mps >= 0.0))
    throw ConfigError("footstep", "capture_point_threshold_mps", "must be >= 0");
  if (!(config_.reach_radius_m > 0.0)) throw ConfigError("footstep", "reach_radius_m", "must be > 0");
  if (config_.num_steps < 1 || config_.num_steps > kMaxStepsPerLeg)
    throw ConfigError("footstep", "num_steps",
                      "must be in 1.." + std::to_string(kMaxStepsPerLeg) + ", got " + std::to_string(config_.num_steps));
}

Vec2 FootstepPlanner::BodyDisplacement(const Vec2& v_des, double yaw_rate, double tau_s) {
  const double a = yaw_rate * tau_s;
  if (std::abs(a) < 1e-9) return tau_s * v_des;
  const double s = std::sin(a), c = std::cos(a);
  Eigen::Matrix2d K;
  K << s, c - 1.0, 1.0 - c, s;
  return (K * v_des) / yaw_rate;
}

void FootstepPlanner::Plan(const GaitSchedule& schedule, const FootstepInput& in, FootstepPlan* out) const {
  out->t_s = in.t_s;
  const Eigen::Matrix2d R_WH = Rot2(in.yaw_rad);
  const Vec2 v_H = R_WH.transpose() * in.v_WB_mps.head<2>();
  const Vec2 dv = v_H - in.v_des_B_mps;
  const bool use_cp = dv.norm() > config_.capture_point_threshold_mps;
  const Vec2 cp = std::sqrt(nominal_height_m_ / kGravity) * dv;
  const double w = in.yaw_rate_des_radps;
  const double T_st = schedule.stance_s();
  const double r_max = config_.reach_radius_m;

  for (int leg = 0; leg < kNumLimbs; ++leg) {
    LegFootsteps& legs = out->legs[leg];
    const LegPhase ph = schedule.Phase(leg, in.t_s);
    if (!std::isfinite(ph.time_to_touchdown_s)) {
      legs.num_steps = 0;
      continue;
    }
    legs.num_steps = config_.num_steps;
    const Vec2& p0 = nominal_xy_B_[leg];
    for (int j = 0; j < config_.num_steps; ++j) {
      Foothold& f = legs.steps[j];
      const double t_td = ph.time_to_touchdown_s + j * schedule.period_s();
      const double t_mid = t_td + 0.5 * T_st;
      f.t_touchdown_s = in.t_s + t_td;
      f.t_liftoff_s = f.t_touchdown_s + T_st;
      // D (3.3), Raibert with yaw: nominal foot position at mid-stance.
      Vec2 p_H = BodyDisplacement(in.v_des_B_mps, w, t_mid) + Rot2(w * t_mid) * p0;
      f.capture_point = (j == 0) && use_cp;
      if (f.capture_point) p_H += cp;
      // Reach disc about the nominal foot position at touchdown, in the body frame then.
      const Eigen::Matrix2d R_td = Rot2(w * t_td);
      const Vec2 nominal_td_H = BodyDisplacement(in.v_des_B_mps, w, t_td) + R_td * p0;
      Vec2 delta_B = R_td.transpose() * (p_H - nominal_td_H);
      const double d = delta_B.norm();
      f.clamped = d > r_max;
      if (f.clamped) {
        delta_B *= r_max / d;
        p_H = nominal_td_H + R_td * delta_B;
      }
      f.offset_B_m = delta_B;
      f.p_W_m.head<2>() = in.p_WB_m.head<2>() + R_WH * p_H;
      f.p_W_m.z() = in.ground_z_W_m + foot_radius_m_;
    }
  }
}

}  // namespace alphred

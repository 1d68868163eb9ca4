#include "task/clamp_force.h"

#include <algorithm>
#include <cmath>

namespace alphred::task {

const char* ToString(ClampForceModel model) {
  switch (model) {
    case ClampForceModel::kLeverProjection: return "lever_projection";
    case ClampForceModel::kNormalContact: return "normal_contact";
  }
  return "?";
}

const char* ToString(ClampStatus status) {
  switch (status) {
    case ClampStatus::kOk: return "ok";
    case ClampStatus::kAlphaTooLarge: return "alpha_too_large";
    case ClampStatus::kPadOnYawAxis: return "pad_on_yaw_axis";
    case ClampStatus::kInvalidInput: return "invalid_input";
  }
  return "?";
}

ClampGeometry ComputeClampGeometry(const LegKinematics& kin, int limb, const Vec3& p_BP, const Vec3& n_B,
                                   const ClampLimits& limits) {
  ClampGeometry g;
  if (limb < 0 || limb >= kNumLimbs || !p_BP.allFinite() || !n_B.allFinite() || std::abs(n_B.norm() - 1.0) > 1e-6)
    return g;   // kInvalidInput
  const Vec3 a = kin.R_BL(limb).col(2);   // the hip-yaw axis, z_L
  const Vec3 r = p_BP - kin.p_BH(limb);
  const Vec3 r_perp = r - r.dot(a) * a;
  g.lever_m = r_perp.norm();
  if (g.lever_m < limits.min_lever_m) {
    g.status = ClampStatus::kPadOnYawAxis;
    return g;
  }
  g.t_B = a.cross(r_perp) / g.lever_m;
  const double tn = g.t_B.dot(n_B);
  g.press_sign = tn >= 0.0 ? 1.0 : -1.0;
  g.cos_alpha = std::min(1.0, std::abs(tn));
  g.alpha_rad = std::acos(g.cos_alpha);
  g.status = g.alpha_rad > limits.max_alpha_rad ? ClampStatus::kAlphaTooLarge : ClampStatus::kOk;
  return g;
}

ClampResult ClampForce(const ClampGeometry& g, double tau_yaw_nm, ClampForceModel model) {
  ClampResult out;
  out.status = std::isfinite(tau_yaw_nm) ? g.status : ClampStatus::kInvalidInput;
  if (out.status != ClampStatus::kOk) return out;
  const double tau = std::abs(tau_yaw_nm);
  out.value = model == ClampForceModel::kLeverProjection ? tau * g.cos_alpha / g.lever_m   // D (5.1)
                                                         : tau / (g.lever_m * g.cos_alpha);
  return out;
}

ClampResult YawTorqueForClampForce(const ClampGeometry& g, double force_n, ClampForceModel model) {
  ClampResult out;
  out.status = std::isfinite(force_n) && force_n >= 0.0 ? g.status : ClampStatus::kInvalidInput;
  if (out.status != ClampStatus::kOk) return out;
  out.value = model == ClampForceModel::kLeverProjection ? force_n * g.lever_m / g.cos_alpha   // (5.1) inverted
                                                         : force_n * g.lever_m * g.cos_alpha;
  return out;
}

}  // namespace alphred::task

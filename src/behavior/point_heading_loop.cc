#include "behavior/point_heading_loop.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace alphred {

PointLoopError PointLoopErrorOf(const BodyState& x, const Vec3& p_target_W_m, const Vec3& d_B_m) {
  PointLoopError e;
  const Mat3 R_WB = x.q_WB.toRotationMatrix();
  e.yaw_rad = std::atan2(R_WB(1, 0), R_WB(0, 0));
  const double c = std::cos(e.yaw_rad), s = std::sin(e.yaw_rad);
  const Vec3 p_W(x.p_WB_m.x() + c * d_B_m.x() - s * d_B_m.y(), x.p_WB_m.y() + s * d_B_m.x() + c * d_B_m.y(), 0.0);
  e.e_W_m = Vec3(p_target_W_m.x() - p_W.x(), p_target_W_m.y() - p_W.y(), 0.0);
  e.dist_m = e.e_W_m.norm();
  return e;
}

VelocityCommand PointLoopCommand(const PointLoopError& e, double yaw_target_rad, const PointLoopGains& g) {
  const double dist = e.dist_m;
  const Vec3 v_W = dist > 0.0 ? Vec3(std::min(g.speed_mps, g.gain_per_s * dist) / dist * e.e_W_m) : Vec3::Zero();
  const double c = std::cos(e.yaw_rad), s = std::sin(e.yaw_rad);
  VelocityCommand v;
  v.vx_mps = c * v_W.x() + s * v_W.y();
  v.vy_mps = -s * v_W.x() + c * v_W.y();
  const double yaw_error = std::remainder(yaw_target_rad - e.yaw_rad, 2.0 * std::numbers::pi);
  v.yaw_rate_radps = std::clamp(g.heading_gain_per_s * yaw_error, -g.max_yaw_rate_radps, g.max_yaw_rate_radps);
  return v;
}

}  // namespace alphred

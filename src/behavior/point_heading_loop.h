// The trot's position/heading loop of the manipulation tasks (issue 13): ManipCarry's carry_to
// (behavior/manip_carry.h) and ManipApproach's walk to the pick's pose (behavior/manip_approach.h)
// both drive a point fixed in the body's heading to a world point at a trot:
//
//   p_W = p_WB + R_z(yaw) d_B,   e_W = p_target - p_W      (horizontal)
//   v_W = min(speed, gain |e|) e / |e|                   (the speed falls off within speed / gain)
//   v_H = R_z(yaw)^T v_W                                  (the velocity command's heading frame, D 2.3)
//   yaw rate = clamp(heading_gain * remainder(yaw_target - yaw, 2 pi), +-max_yaw_rate)
//
// Pure functions of the estimate; no allocation.
#pragma once

#include "core/types.h"
#include "core/velocity_command.h"
#include "estimate/body_state.h"

namespace alphred {

struct PointLoopGains {
  double speed_mps = 0.3;
  double gain_per_s = 1.0;
  double heading_gain_per_s = 1.0;
  double max_yaw_rate_radps = 0.3;
};

// The point's error from the estimate: e_W (horizontal, z = 0), |e_W| and the body's yaw.
struct PointLoopError {
  Vec3 e_W_m = Vec3::Zero();
  double dist_m = 0.0;
  double yaw_rad = 0.0;
};

// d_B: the driven point in the body's heading frame (x forward, y left; its z ignored).
PointLoopError PointLoopErrorOf(const BodyState& x, const Vec3& p_target_W_m, const Vec3& d_B_m);

// The velocity command toward the point with the heading driven to yaw_target_rad.
VelocityCommand PointLoopCommand(const PointLoopError& e, double yaw_target_rad, const PointLoopGains& g);

}  // namespace alphred

#include "behavior/omni_velocity_limit.h"

#include <algorithm>
#include <cmath>

namespace alphred {

VelocityCommand LimitToOmni(const VelocityCommand& v, bool stepping, const OmniVelocityLimit& limit) {
  if (!stepping) return VelocityCommand{};
  VelocityCommand out = v;
  const double speed = std::hypot(v.vx_mps, v.vy_mps);
  if (speed > limit.max_speed_mps) {   // scaled, not clipped per axis: the heading of travel is the user's
    const double k = limit.max_speed_mps / speed;
    out.vx_mps *= k;
    out.vy_mps *= k;
  }
  out.yaw_rate_radps = std::clamp(v.yaw_rate_radps, -limit.max_yaw_rate_radps, limit.max_yaw_rate_radps);
  return out;
}

}  // namespace alphred

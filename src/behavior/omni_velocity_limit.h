// OmniVelocityLimit: what the hub's stance can be asked to do. Omni (D 2.1) is "slow and
// stable locomotion": the broad stance walks and trots, but only while feet step. With the
// stand gait no foot moves, so any translation asks the body to lean out over its feet
// (vx 0.3 m/s on the stand gait fell in 1.7 s); a stepping gait in omni's pose holds 1.0 m/s
// with margin (the MPC fell at 2.1 m/s, the position PD at 1.5 m/s: docs/modes.md "Omni").
// The machine applies this to the user's velocity every cycle it runs the hub, so a request
// that is refused, or a velocity left over from a mode, can never walk omni off its feet.
#pragma once

#include "control/control_command.h"

namespace alphred {

struct OmniVelocityLimit {
  double max_speed_mps = 1.0;         // |(vx, vy)| while stepping; the direction is kept
  double max_yaw_rate_radps = 1.0;    // |yaw_rate| while stepping
};

// The command omni performs: zero while `stepping` is false (the stand gait), else `v`
// with its planar speed scaled down to max_speed_mps and its yaw rate clamped.
VelocityCommand LimitToOmni(const VelocityCommand& v, bool stepping, const OmniVelocityLimit& limit);

}  // namespace alphred

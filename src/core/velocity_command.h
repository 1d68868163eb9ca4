// The user's desired body velocity (scenario timeline, teleop; D 2.3): the one velocity type
// of the stack, from the command source through the behaviour layer and the controllers to
// the MPC's reference (mpc::ReferenceCommand carries it with the terrain-following targets).
#pragma once

namespace alphred {

// Horizontal body frame (the body's yaw only: x forward, y left); yaw rate about world z.
struct VelocityCommand {
  double vx_mps = 0.0;
  double vy_mps = 0.0;
  double yaw_rate_radps = 0.0;
};

}  // namespace alphred

// Disturbances of a scenario's `disturbances:` list (DESIGN.md), world frame W.
#pragma once

#include <array>

namespace alphred::sim {

enum class DisturbanceType {
  kImpulse,   // instantaneous change of the base's linear velocity by delta_v (m/s)
  kPush,      // force (N) at the base's centre of mass for duration_s
};

struct Disturbance {
  double t_s = 0.0;
  DisturbanceType type = DisturbanceType::kImpulse;
  std::array<double, 3> delta_v_W_mps{0, 0, 0};
  std::array<double, 3> force_W_n{0, 0, 0};
  double duration_s = 0.1;
};

}  // namespace alphred::sim

// Disturbances of a scenario's `disturbances:` list (DESIGN.md), world frame W.
#pragma once

#include <array>

#include "core/yaml_reader.h"

namespace alphred::sim {

enum class DisturbanceType {
  kImpulse,   // instantaneous change of the base's linear velocity by delta_v (m/s)
  kPush,      // force (N) at the base's centre of mass for duration_s
};

const char* ToString(DisturbanceType t);   // the file's spelling: impulse, push

inline constexpr double kMaxImpulseMps = 20.0;   // per axis; the robot's top speed is ~2 m/s
inline constexpr double kMaxPushN = 5000.0;      // per axis; ~30 times the robot's weight

struct Disturbance {
  double t_s = 0.0;
  DisturbanceType type = DisturbanceType::kImpulse;
  std::array<double, 3> delta_v_W_mps{0, 0, 0};
  std::array<double, 3> force_W_n{0, 0, 0};
  double duration_s = 0.1;
};

// One `disturbances:` entry; a push lasts at most max_duration_s (the scenario's limit).
// Its time is checked against the scenario's duration by the scenario loader.
Disturbance ReadDisturbance(const YamlMap& m, double max_duration_s);

}  // namespace alphred::sim

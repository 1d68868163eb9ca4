// What the simulated plant has and the controller is not told: an unmodelled payload on the
// body and an actuator strength off its rating (issue 16's robustness campaign). Sim only:
// RobotModel, and so every controller and estimator, keeps the nominal values.
#pragma once

#include <mujoco/mujoco.h>

#include "core/types.h"
#include "core/yaml_reader.h"

namespace alphred::sim {

// A point mass rigidly attached to the body (scenario `payload:`).
struct PayloadConfig {
  double mass_kg = 0.0;
  Vec3 offset_B_m = Vec3::Zero();   // from the body frame's origin, body frame
};

inline constexpr double kMaxPayloadKg = 50.0;       // ~3 times the robot's mass
inline constexpr double kMaxPayloadOffsetM = 1.0;   // per axis, from the body frame's origin

// `payload:` within the limits above, by key.
PayloadConfig ReadPayloadConfig(const YamlMap& m);

// Adds a point mass to body `body_id` of `m`: its mass, centre of mass (body_ipos) and
// principal inertia (body_inertia, body_iquat) become those of the rigid union, by the
// parallel-axis theorem about the new centre of mass. Call mj_setConst afterwards so the
// model's derived constants (subtree masses, the reference pose's quantities) follow.
void AddPointMassToBody(mjModel* m, int body_id, double mass_kg, const Vec3& offset_B_m);

}  // namespace alphred::sim

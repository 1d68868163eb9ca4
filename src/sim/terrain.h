// Terrain items of a scenario's `terrain:` list (DESIGN.md), in the world frame W, metres.
// A ground plane is always present; items are boxes so that ray casts stay exact (MuJoCo
// 2.2.2 height fields give false hits from outside the field).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/yaml_reader.h"

namespace alphred::sim {

enum class TerrainType { kBox, kStep, kSlope, kRandomBlocks };
const char* ToString(TerrainType t);   // the file's spelling: box, step, slope, random_blocks

// The arena: terrain, disturbances and commands within what the physics represents well in
// double precision at 1 ms steps (docs/scenarios.md "Ranges and limits").
inline constexpr double kMaxArenaM = 100.0;         // |x|, |y| of any terrain item
inline constexpr double kMaxTerrainSizeM = 50.0;    // a box's or block's edge
inline constexpr double kMaxTerrainHeightM = 5.0;   // a step's height, a slope's top, a block
inline constexpr long kMaxRandomBlocks = 10000;     // blocks one random_blocks item may place

struct TerrainItem {
  TerrainType type = TerrainType::kBox;
  // kBox: centre and full sizes.
  std::array<double, 3> pos_W_m{0, 0, 0};
  std::array<double, 3> size_m{0.1, 0.1, 0.1};
  // kStep: plateau of `height_m` from x = x_m on. kSlope: incline of angle_deg (0 .. 90)
  // rising from x = x_m, up to `length_m` long, then a plateau, endless
  // or `top_m` long and followed by an incline down to the ground at the same angle.
  double x_m = 0.0;
  double height_m = 0.0;
  double angle_deg = 0.0;
  double length_m = 2.0;
  double top_m = 0.0;   // kSlope: plateau length before it descends again; 0: endless plateau
  // kRandomBlocks: square blocks of edge size_m[0] with heights drawn uniformly from
  // [height_range_m[0], height_range_m[1]] on a grid covering [min_xy_m, max_xy_m].
  std::array<double, 2> min_xy_m{0, 0};
  std::array<double, 2> max_xy_m{0, 0};
  std::array<double, 2> height_range_m{0.02, 0.04};
  std::uint32_t seed = 1;
};

struct GroundConfig {
  double friction = 1.0;   // Coulomb coefficient of the plane and every terrain item
  // MuJoCo's soft-contact time constant (solref[0], s) and damping ratio (solref[1]) of the
  // plane and the terrain. With MuJoCo's default 0.02 s a loaded foot sinks up to 5 mm, by an
  // amount that changes with the leg's configuration through a stance (the contact's stiffness
  // scales with the foot's effective mass): a trotting foot rises 2.8 mm through every stance,
  // which leg odometry reads as the body sinking; 0.01 s leaves 0.4 mm
  // (tests/scenarios/scenario_acceptance_test.cc prints both) and makes the planner scenarios
  // hold on the EKF for more seeds (docs/robot.md "Ground contact"). Stiffer failed elsewhere:
  // at 0.005 s every touchdown bounced off the switch (`contact_estimator: switch` fell on
  // mpc_trot), at 0.008 s the MPC fell at pd_slope's crest (docs/robot.md has the commands);
  // at 0.005 s, damping ratios above 1 made the PD fall on pd_slope.
  double contact_time_constant_s = 0.01;
  double contact_damping_ratio = 1.0;
  // MuJoCo's friction cone and the friction-to-normal impedance ratio (mjOption cone,
  // impratio). With the default pyramidal cone MuJoCo's soft friction lets a foot under a
  // steady sideways force creep at v ~ R f / b (the constraint's regularization over its
  // damping): a tripod pressing 60 N on a wall (friction 1.0) slid 5-9 cm in 3 s; with an
  // elliptic cone and impratio 10, 0.6 cm (tests/behavior/tripod_press_test.cc,
  // docs/modes.md "Tripod"). MuJoCo recommends impratio > 1 with elliptic cones only, so the
  // loader accepts it only with them. The defaults leave every existing scenario unchanged.
  bool elliptic_cone = false;
  double impratio = 1.0;
};

// One `terrain:` item; rejects unknown keys and values out of the ranges above by key.
TerrainItem ReadTerrainItem(const YamlMap& m);
// `ground:`; `tick_s` the simulator's step (the contact time constant spans at least two).
GroundConfig ReadGroundConfig(const YamlMap& m, double tick_s);

}  // namespace alphred::sim

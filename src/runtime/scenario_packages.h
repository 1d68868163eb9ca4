// The scenario's `packages:` list (DESIGN.md; sim/package.h): free boxes with size, mass,
// friction, yaw and face compliance, on the ground or on a terrain box.
#pragma once

#include <vector>

#include "core/yaml_reader.h"
#include "sim/package.h"

namespace alphred {

inline constexpr int kMaxPackages = 16;
inline constexpr double kMaxPackageEdgeM = 2.0;
inline constexpr double kMinPackageEdgeM = 0.02;
inline constexpr double kMaxPackageMassKg = 50.0;
inline constexpr double kMinPackageMassKg = 0.01;

// Reads `top`'s `packages:` (absent: none). Every entry: name ([A-Za-z0-9_]+, unique), size
// [l, w, h] (m, each in [kMinPackageEdgeM, kMaxPackageEdgeM]), mass_kg, pos [x, y, z] (centre,
// world; |x|, |y| <= 100 m, its bottom not below the ground), optional yaw_deg, friction,
// and compliance {stiffness_npm, yield_n}. Throws ConfigError naming the file and the key.
// dt_s: the physics step, which bounds the faces' stiffness (sim::PackageProblem).
std::vector<sim::PackageConfig> ReadPackages(const YamlMap& top, double dt_s);

}  // namespace alphred

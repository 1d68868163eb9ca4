// The simulated world: the robot's MJCF <include>d into an arena with a ground plane, the
// scenario's terrain (boxes only, see terrain.h) and a light, loaded through a MuJoCo VFS so
// nothing is written to disk.
#pragma once

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "sim/package.h"
#include "sim/terrain.h"

namespace alphred::sim {

// One axis-aligned or pitched box of terrain, world frame, half sizes (MuJoCo convention).
struct TerrainBox {
  double pos_W_m[3];
  double half_size_m[3];
  double pitch_rad = 0.0;   // rotation about the world y axis (slopes)
};

// Expands the scenario's terrain items into boxes (deterministic for a given item seed).
std::vector<TerrainBox> ExpandTerrain(const std::vector<TerrainItem>& items);

// Arena MJCF text that includes `robot_file_name` (a file in the same VFS). Packages
// (sim/package.h) are free bodies, each with an inactive weld `LatchName(name)` from the
// robot's `body` to it: the magnet latch (MujocoRobot switches eq_active).
std::string ArenaXml(const std::string& robot_file_name, const std::vector<TerrainBox>& boxes,
                     const GroundConfig& ground, const std::vector<PackageConfig>& packages = {});
std::string LatchName(const std::string& package_name);

// Owns an mjModel; frees it on destruction.
struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// Loads robot MJCF `mjcf_path` inside an arena. Throws std::runtime_error with MuJoCo's
// message if the model does not compile.
mjModel* LoadArena(const std::string& mjcf_path, const std::vector<TerrainItem>& terrain,
                   const GroundConfig& ground, const std::vector<PackageConfig>& packages = {});

}  // namespace alphred::sim

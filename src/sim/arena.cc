#include "sim/arena.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>

#include "sim/mujoco_errors.h"

namespace alphred::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFarM = 50.0;   // plateaus and slopes extend this far in x and y

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read robot model " + path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void AddToVfs(mjVFS* vfs, const std::string& name, const std::string& text) {
  if (mj_makeEmptyFileVFS(vfs, name.c_str(), static_cast<int>(text.size())) != 0)
    throw std::runtime_error("MuJoCo VFS: cannot add " + name);
  int index = mj_findFileVFS(vfs, name.c_str());
  std::memcpy(vfs->filedata[index], text.data(), text.size());
}

// A slab 0.2 m thick whose top surface runs from (x0, z0) to (x1, z1), endless in y.
TerrainBox InclinedSlab(double x0, double z0, double x1, double z1) {
  const double thick = 0.2;
  const double a = std::atan2(z1 - z0, x1 - x0);
  const double half_len = std::hypot(x1 - x0, z1 - z0) / 2;
  // Centre: midpoint of the top surface moved down by half the thickness along the surface
  // normal (-sin a, 0, cos a).
  return {{(x0 + x1) / 2 + std::sin(a) * thick / 2, 0.0, (z0 + z1) / 2 - std::cos(a) * thick / 2},
          {half_len, kFarM, thick / 2},
          -a};   // MuJoCo: positive rotation about +y lowers +x; the slab rises with a
}

}  // namespace

std::vector<TerrainBox> ExpandTerrain(const std::vector<TerrainItem>& items) {
  std::vector<TerrainBox> boxes;
  for (const TerrainItem& t : items) {
    switch (t.type) {
      case TerrainType::kBox:
        boxes.push_back({{t.pos_W_m[0], t.pos_W_m[1], t.pos_W_m[2]},
                         {t.size_m[0] / 2, t.size_m[1] / 2, t.size_m[2] / 2}});
        break;
      case TerrainType::kStep:
        boxes.push_back({{t.x_m + kFarM / 2, 0.0, t.height_m / 2}, {kFarM / 2, kFarM, t.height_m / 2}});
        break;
      case TerrainType::kSlope: {
        // The incline rises from (x_m, 0) over length_m, then a plateau at the reached height:
        // endless, or top_m long and down again at the same angle to the ground.
        const double a = t.angle_deg * kPi / 180.0;
        const double x_top = t.x_m + t.length_m * std::cos(a);
        const double rise = t.length_m * std::sin(a);
        boxes.push_back(InclinedSlab(t.x_m, 0.0, x_top, rise));
        if (rise > 0 && t.top_m > 0) {
          const double x_down = x_top + t.top_m;
          boxes.push_back({{(x_top + x_down) / 2, 0.0, rise / 2}, {t.top_m / 2, kFarM, rise / 2}});
          boxes.push_back(InclinedSlab(x_down, rise, x_down + t.length_m * std::cos(a), 0.0));
        } else if (rise > 0) {
          boxes.push_back({{x_top + kFarM / 2, 0.0, rise / 2}, {kFarM / 2, kFarM, rise / 2}});
        }
        break;
      }
      case TerrainType::kRandomBlocks: {
        std::mt19937 rng(t.seed);
        std::uniform_real_distribution<double> height(t.height_range_m[0], t.height_range_m[1]);
        const double edge = t.size_m[0];
        // Blocks on a grid with one edge of gap between them: scattered, not a floor.
        // Far from the origin a tiny edge no longer moves x (x + 2 edge == x): the scenario
        // loader bounds both, and this refuses what would loop for ever.
        if (!(t.min_xy_m[0] + 2 * edge > t.min_xy_m[0]) || !(t.min_xy_m[1] + 2 * edge > t.min_xy_m[1]))
          throw std::invalid_argument("random_blocks: a block size this small cannot be placed this far out");
        for (double x = t.min_xy_m[0] + edge / 2; x <= t.max_xy_m[0] - edge / 2 + 1e-9; x += 2 * edge) {
          for (double y = t.min_xy_m[1] + edge / 2; y <= t.max_xy_m[1] - edge / 2 + 1e-9; y += 2 * edge) {
            const double h = height(rng);
            boxes.push_back({{x, y, h / 2}, {edge / 2, edge / 2, h / 2}});
          }
        }
        break;
      }
    }
  }
  return boxes;
}

std::string LatchName(const std::string& package_name) { return "latch_" + package_name; }

std::string ArenaXml(const std::string& robot_file_name, const std::vector<TerrainBox>& boxes,
                     const GroundConfig& ground, const std::vector<PackageConfig>& packages) {
  std::ostringstream x;
  x.precision(17);
  // Terrain geoms: contype 0 / conaffinity 1 so they touch the robot but not each other;
  // priority 1 so their friction and solref (the scenario's) are used against robot geoms.
  std::ostringstream solref;
  solref.precision(17);
  solref << " solref=\"" << ground.contact_time_constant_s << " " << ground.contact_damping_ratio << "\"";
  x << "<mujoco model=\"arena\">\n"
    << "  <include file=\"" << robot_file_name << "\"/>\n"
    << "  <visual><global offwidth=\"1920\" offheight=\"1080\"/><quality shadowsize=\"2048\"/></visual>\n"
    << "  <asset>\n"
    << "    <texture name=\"grid\" type=\"2d\" builtin=\"checker\" rgb1=\".35 .4 .45\" rgb2=\".25 .3 .35\" width=\"512\" height=\"512\"/>\n"
    << "    <material name=\"grid\" texture=\"grid\" texrepeat=\"1 1\" texuniform=\"true\" reflectance=\"0.1\"/>\n"
    << "    <texture name=\"sky\" type=\"skybox\" builtin=\"gradient\" rgb1=\".55 .7 .9\" rgb2=\".95 .97 1\" width=\"256\" height=\"256\"/>\n"
    << "  </asset>\n"
    << "  <worldbody>\n"
    << "    <light name=\"sun\" pos=\"0 0 6\" dir=\"0 0 -1\" directional=\"true\" diffuse=\".8 .8 .8\"/>\n"
    << "    <geom name=\"ground\" type=\"plane\" size=\"0 0 0.05\" material=\"grid\" contype=\"0\" conaffinity=\"1\""
    << " priority=\"1\"" << solref.str() << " friction=\"" << ground.friction << " 0.005 0.0001\"/>\n";
  int i = 0;
  for (const TerrainBox& b : boxes) {
    x << "    <geom name=\"terrain" << i++ << "\" type=\"box\" pos=\"" << b.pos_W_m[0] << " " << b.pos_W_m[1]
      << " " << b.pos_W_m[2] << "\" size=\"" << b.half_size_m[0] << " " << b.half_size_m[1] << " "
      << b.half_size_m[2] << "\" euler=\"0 " << b.pitch_rad << " 0\" contype=\"0\" conaffinity=\"1\""
      << " priority=\"1\"" << solref.str() << " friction=\"" << ground.friction << " 0.005 0.0001\" rgba=\".55 .5 .45 1\"/>\n";
  }
  for (const PackageConfig& p : packages)
    x << PackageXml(p, ground.contact_time_constant_s, ground.contact_damping_ratio);
  x << "  </worldbody>\n";
  if (!packages.empty()) {
    x << "  <equality>\n";
    for (const PackageConfig& p : packages)
      x << "    <weld name=\"" << LatchName(p.name) << "\" body1=\"body\" body2=\"" << PackageBodyName(p.name)
        << "\" active=\"false\"/>\n";
    x << "  </equality>\n";
  }
  x << "</mujoco>\n";
  return x.str();
}

mjModel* LoadArena(const std::string& mjcf_path, const std::vector<TerrainItem>& terrain,
                   const GroundConfig& ground, const std::vector<PackageConfig>& packages) {
  InstallMujocoHandlers();
  const std::string robot_name = "robot.xml";
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  AddToVfs(vfs.get(), robot_name, ReadFile(mjcf_path));
  AddToVfs(vfs.get(), "arena.xml", ArenaXml(robot_name, ExpandTerrain(terrain), ground, packages));
  char error[1000] = "";
  mjModel* m = mj_loadXML("arena.xml", vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m) throw std::runtime_error("MuJoCo cannot load " + mjcf_path + ": " + error);
  if (ground.elliptic_cone) {
    m->opt.cone = mjCONE_ELLIPTIC;
    m->opt.impratio = ground.impratio;
  }
  return m;
}

}  // namespace alphred::sim

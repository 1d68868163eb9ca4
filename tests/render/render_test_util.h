// Shared by the render tests: a strict MuJoCo fixture and a tiny arena around ALPHRED-2.
#pragma once

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace alphred::render::test_util {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// A fresh empty folder under the system temp directory, removed with its content at the end.
class TempDir {
 public:
  TempDir() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "alphred_render_XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// A MuJoCo warning during a test fails it, and a MuJoCo error throws instead of waiting on
// stdin (MuJoCo's default handler).
class StrictMujocoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    warnings().clear();
    mju_user_warning = [](const char* msg) { warnings().emplace_back(msg); };
    mju_user_error = [](const char* msg) { throw std::runtime_error(msg); };
  }
  void TearDown() override {
    for (const std::string& w : warnings()) ADD_FAILURE() << "MuJoCo warning: " << w;
    mju_user_warning = nullptr;
    mju_user_error = nullptr;
  }
  static std::vector<std::string>& warnings() {
    static std::vector<std::string> list;
    return list;
  }
};

// Floor colour: a green no part of the robot has, so floor and robot pixels can be told apart.
inline constexpr float kFloorRgb[3] = {0.1f, 0.8f, 0.2f};

// The robot composed with a floor plane and a light, as the simulator's arena does; the robot
// file is copied next to the arena because <include> resolves relative to the including file.
inline ModelPtr LoadArena(const TempDir& dir, int offwidth, int offheight) {
  const std::filesystem::path robot =
      std::filesystem::path(ALPHRED_SOURCE_DIR) / "robots/alphred2/alphred2.xml";
  std::filesystem::copy_file(robot, dir.path() / "alphred2.xml",
                             std::filesystem::copy_options::overwrite_existing);
  const std::string arena =
      "<mujoco model=\"render_test_arena\">\n"
      "  <include file=\"alphred2.xml\"/>\n"
      "  <visual><global offwidth=\"" + std::to_string(offwidth) + "\" offheight=\"" +
      std::to_string(offheight) + "\"/></visual>\n"
      "  <worldbody>\n"
      "    <light name=\"sun\" pos=\"0 0 4\" dir=\"0 0 -1\" directional=\"true\"/>\n"
      "    <geom name=\"floor\" type=\"plane\" size=\"0 0 0.05\" contype=\"1\" conaffinity=\"1\"\n"
      "          rgba=\"" + std::to_string(kFloorRgb[0]) + " " + std::to_string(kFloorRgb[1]) +
      " " + std::to_string(kFloorRgb[2]) + " 1\"/>\n"
      "  </worldbody>\n"
      "</mujoco>\n";
  const std::filesystem::path arena_path = dir.path() / "arena.xml";
  {
    FILE* f = std::fopen(arena_path.c_str(), "w");
    if (f == nullptr) throw std::runtime_error("cannot write " + arena_path.string());
    std::fputs(arena.c_str(), f);
    std::fclose(f);
  }
  char error[1000] = "";
  mjModel* m = mj_loadXML(arena_path.c_str(), nullptr, error, sizeof error);
  if (m == nullptr) throw std::runtime_error(std::string("arena did not load: ") + error);
  return ModelPtr(m);
}

// Hip pitch 0.5 rad and knee 1.2 rad put every foot 0.44 m below the hips; the base height
// puts the foot spheres (radius 0.02 m) on the floor.
inline constexpr double kStandHipPitchRad = 0.5;
inline constexpr double kStandKneeRad = 1.2;
inline constexpr double kStandBaseHeightM = 0.461;

inline DataPtr StandingData(const mjModel* m) {
  DataPtr d(mj_makeData(m));
  d->qpos[2] = kStandBaseHeightM;
  for (int limb = 1; limb <= 4; ++limb) {
    const std::string prefix = "limb" + std::to_string(limb) + "_";
    const int pitch = mj_name2id(m, mjOBJ_JOINT, (prefix + "hip_pitch").c_str());
    const int knee = mj_name2id(m, mjOBJ_JOINT, (prefix + "knee").c_str());
    if (pitch < 0 || knee < 0) throw std::runtime_error("robot joints not found");
    d->qpos[m->jnt_qposadr[pitch]] = kStandHipPitchRad;
    d->qpos[m->jnt_qposadr[knee]] = kStandKneeRad;
  }
  mj_forward(m, d.get());
  return d;
}

}  // namespace alphred::render::test_util

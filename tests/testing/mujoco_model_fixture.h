// Strict MuJoCo test fixture (STYLE 14): a MuJoCo error throws, and any MuJoCo warning
// (through mju_user_warning or mjData's warning counters) fails the running test.
#pragma once

#include <array>
#include <memory>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "core/types.h"

namespace alphred::test {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// ALPHRED_SOURCE_DIR "/robots/<robot>/<robot>.xml".
std::string RobotDir(const std::string& robot);
std::string MjcfPath(const std::string& robot);

class MujocoTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;

  // Loads the MJCF (fails the test with MuJoCo's message if it does not load).
  void Load(const std::string& mjcf_path);

  int JointId(const std::string& name) const;
  int DofAddress(const std::string& joint) const;
  int QposAddress(const std::string& joint) const;

  // Joint names of limb i (0..3): limb<i+1>_hip_yaw, _hip_pitch, _knee.
  static std::array<std::string, 3> LimbJoints(int limb);
  // Sets the free base to a random position and uniformly random orientation, at rest.
  void SetRandomBase(std::mt19937& rng);
  // Writes q (and qd) of limb i into qpos (qvel).
  void SetLimb(int limb, const Vec3& q, const Vec3& qd = Vec3::Zero());
  // R_WB and p_WB of the base body after mj_kinematics / mj_forward.
  Mat3 R_WB() const;
  Vec3 p_WB() const;
  int BodyId(const std::string& name) const;

  ModelPtr model_;
  DataPtr data_;
};

}  // namespace alphred::test

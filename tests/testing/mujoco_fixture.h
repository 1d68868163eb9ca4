// The MuJoCo test fixture (STYLE 14): MuJoCo errors throw (sim::MujocoError), and any MuJoCo
// warning raised while a test runs fails it. MujocoTest adds a model loaded from an MJCF with
// joint and base helpers, and fails on mjData's warning counters too.
#pragma once

#include <array>
#include <memory>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "core/types.h"
#include "sim/mujoco_errors.h"

namespace alphred::testing {

class StrictMujocoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    sim::InstallMujocoHandlers();
    warnings_at_start_ = sim::MujocoWarningCount();
  }
  void TearDown() override {
    EXPECT_EQ(sim::MujocoWarningCount(), warnings_at_start_)
        << "MuJoCo warned: " << sim::LastMujocoWarning();
  }

 private:
  int warnings_at_start_ = 0;
};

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

// StrictMujocoTest with a model of its own: loads an MJCF, reads and writes joints, and also
// fails on mjData's warning counters.
class MujocoTest : public StrictMujocoTest {
 protected:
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

}  // namespace alphred::testing

// The model tests' name for it.
namespace alphred::test {
using testing::DataPtr;
using testing::MjcfPath;
using testing::ModelPtr;
using testing::MujocoTest;
using testing::RobotDir;
}  // namespace alphred::test

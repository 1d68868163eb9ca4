#include "testing/mujoco_fixture.h"

#include <stdexcept>

namespace alphred::testing {

std::string RobotDir(const std::string& robot) {
  return std::string(ALPHRED_SOURCE_DIR) + "/robots/" + robot;
}

std::string MjcfPath(const std::string& robot) { return RobotDir(robot) + "/" + robot + ".xml"; }

void MujocoTest::TearDown() {
  if (data_) {
    for (int i = 0; i < mjNWARNING; ++i)
      EXPECT_EQ(data_->warning[i].number, 0) << "mjData warning " << i;
  }
  data_.reset();
  model_.reset();
  StrictMujocoTest::TearDown();
}

void MujocoTest::Load(const std::string& mjcf_path) {
  char error[1000] = "";
  model_.reset(mj_loadXML(mjcf_path.c_str(), nullptr, error, sizeof(error)));
  ASSERT_TRUE(model_) << mjcf_path << ": " << error;
  data_.reset(mj_makeData(model_.get()));
  ASSERT_TRUE(data_);
}

int MujocoTest::JointId(const std::string& name) const {
  const int id = mj_name2id(model_.get(), mjOBJ_JOINT, name.c_str());
  if (id < 0) throw std::runtime_error("no joint " + name);
  return id;
}

int MujocoTest::DofAddress(const std::string& joint) const { return model_->jnt_dofadr[JointId(joint)]; }

int MujocoTest::QposAddress(const std::string& joint) const {
  return model_->jnt_qposadr[JointId(joint)];
}

std::array<std::string, 3> MujocoTest::LimbJoints(int limb) {
  const std::string n = "limb" + std::to_string(limb + 1);
  return {n + "_hip_yaw", n + "_hip_pitch", n + "_knee"};
}

void MujocoTest::SetRandomBase(std::mt19937& rng) {
  std::uniform_real_distribution<double> pos(-1.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  const int a = QposAddress("root");
  data_->qpos[a + 0] = pos(rng);
  data_->qpos[a + 1] = pos(rng);
  data_->qpos[a + 2] = 0.5 + pos(rng);
  Eigen::Vector4d quat(normal(rng), normal(rng), normal(rng), normal(rng));
  quat.normalize();
  for (int k = 0; k < 4; ++k) data_->qpos[a + 3 + k] = quat[k];
  const int v = DofAddress("root");
  for (int k = 0; k < 6; ++k) data_->qvel[v + k] = 0.0;
}

void MujocoTest::SetLimb(int limb, const Vec3& q, const Vec3& qd) {
  const auto joints = LimbJoints(limb);
  for (int j = 0; j < 3; ++j) {
    data_->qpos[QposAddress(joints[j])] = q[j];
    data_->qvel[DofAddress(joints[j])] = qd[j];
  }
}

int MujocoTest::BodyId(const std::string& name) const {
  const int id = mj_name2id(model_.get(), mjOBJ_BODY, name.c_str());
  if (id < 0) throw std::runtime_error("no body " + name);
  return id;
}

Mat3 MujocoTest::R_WB() const {
  const mjtNum* m = data_->xmat + 9 * BodyId("body");
  Mat3 R;
  R << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8];
  return R;
}

Vec3 MujocoTest::p_WB() const {
  const mjtNum* p = data_->xpos + 3 * BodyId("body");
  return Vec3(p[0], p[1], p[2]);
}

}  // namespace alphred::testing

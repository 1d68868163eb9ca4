// The simulated depth camera against closed forms: depth of the ground plane and of a box
// from the camera pose, the noise model's statistics, the frame rate, and that the robot's
// own geoms (which MuJoCo's mj_ray does hit) never show in the image.
#include "sim/depth_camera.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../testing/default_robot.h"
#include "../testing/mujoco_fixture.h"
#include "model/robot_model.h"
#include "sim/arena.h"
#include "sim/mujoco_robot.h"

namespace alphred::sim {
namespace {

using alphred::testing::StrictMujocoTest;

// float storage of depth: relative resolution ~6e-8, so 1e-5 m is exact at these ranges.
constexpr double kDepthExactM = 1e-5;

// Loaded once; the robot and estimators keep references to it.
const RobotModel& Params() { return ::alphred::testing::DefaultRobot(); }

SimConfig NoiseFreeCamera() {
  SimConfig c;
  c.sensors.imu_noise = false;
  c.camera.enabled = true;
  c.camera.noise = false;
  c.camera.quantization_m = 0.0;
  return c;
}

// Camera pose in W from the robot's true body pose and the frame's mount.
void CameraPose(const hal::GroundTruth& x, const hal::DepthImage& img, Vec3* p_WC, Mat3* R_WC) {
  const Mat3 R_WB = x.q_WB.toRotationMatrix();
  *p_WC = x.p_WB_m + R_WB * img.p_BC_m;
  *R_WC = R_WB * img.q_BC.toRotationMatrix();
}

// Closed form: the depth s at which p + s d (d with unit z_C) meets z = 0, or -1.
double PlaneDepth(const Vec3& p, const Vec3& d) { return d.z() < 0 ? -p.z() / d.z() : -1.0; }

// Closed form: slab test of the ray p + s d against the axis-aligned box [lo, hi], or -1.
double BoxDepth(const Vec3& p, const Vec3& d, const Vec3& lo, const Vec3& hi) {
  double t0 = 0.0, t1 = 1e9;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (p[k] < lo[k] || p[k] > hi[k]) return -1.0;
      continue;
    }
    double a = (lo[k] - p[k]) / d[k], b = (hi[k] - p[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t0 <= t1 ? t0 : -1.0;
}

double InWindow(double s, const hal::CameraIntrinsics& k) {
  return (s >= k.min_depth_m && s <= k.max_depth_m) ? s : 0.0;
}

using DepthCameraTest = StrictMujocoTest;

TEST_F(DepthCameraTest, IntrinsicsFollowTheFieldOfView) {
  hal::DepthCameraConfig c;
  const hal::CameraIntrinsics k = SimDepthCamera::MakeIntrinsics(c);
  // The outermost pixel edges lie on the field-of-view boundary: tan(fov / 2) = (w / 2) / f.
  EXPECT_NEAR(2 * std::atan(0.5 * k.width_px / k.fx_px) * 180 / M_PI, 87.0, 1e-9);
  EXPECT_NEAR(2 * std::atan(0.5 * k.height_px / k.fy_px) * 180 / M_PI, 58.0, 1e-9);
  // R_BC: optical axis pitched 45 deg below +x_B, image right = -y_B, a proper rotation.
  const Mat3 R = SimDepthCamera::MountRotation(45.0).toRotationMatrix();
  EXPECT_NEAR((R.col(2) - Vec3(std::sqrt(0.5), 0, -std::sqrt(0.5))).norm(), 0.0, 1e-12);
  EXPECT_NEAR((R.col(0) - Vec3(0, -1, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
}

TEST_F(DepthCameraTest, FlatGroundDepthIsTheRayPlaneIntersection) {
  MujocoRobot robot(Params(), NoiseFreeCamera());
  // The second frame (t = 1/30 s), compared with the true pose of the same tick.
  while (robot.depth_image()->sequence < 2) robot.Step();
  const hal::DepthImage& img = *robot.depth_image();
  Vec3 p_WC;
  Mat3 R_WC;
  CameraPose(*robot.ground_truth(), img, &p_WC, &R_WC);
  const hal::CameraIntrinsics& k = img.intrinsics;
  double near_x = 1e9, far_x = -1e9;
  int returns = 0;
  for (int v = 0; v < k.height_px; ++v) {
    for (int u = 0; u < k.width_px; ++u) {
      const Vec3 d = R_WC * k.RayC(u, v);
      const double expected = InWindow(PlaneDepth(p_WC, d), k);
      ASSERT_NEAR(img.Depth(u, v), expected, kDepthExactM) << "pixel " << u << ", " << v;
      if (img.Depth(u, v) > 0 && u == k.width_px / 2) {
        const double x = (p_WC + img.Depth(u, v) * d).x() - robot.ground_truth()->p_WB_m.x();
        near_x = std::min(near_x, x);
        far_x = std::max(far_x, x);
      }
      returns += img.Depth(u, v) > 0;
    }
  }
  EXPECT_EQ(returns, k.width_px * k.height_px);   // every ray meets the ground within 4 m
  // The mount's purpose: ground from 0.3 m to 1.5 m ahead of the body is in view.
  EXPECT_LT(near_x, 0.3);
  EXPECT_GT(far_x, 1.5);
}

TEST_F(DepthCameraTest, BoxDepthIsTheRayBoxIntersection) {
  SimConfig c = NoiseFreeCamera();
  TerrainItem box;
  box.type = TerrainType::kBox;
  box.pos_W_m = {0.9, 0.1, 0.07};
  box.size_m = {0.4, 0.5, 0.14};   // a cinder block ahead, its near face at x = 0.7
  c.terrain.push_back(box);
  MujocoRobot robot(Params(), c);
  const hal::DepthImage& img = *robot.depth_image();
  Vec3 p_WC;
  Mat3 R_WC;
  CameraPose(*robot.ground_truth(), img, &p_WC, &R_WC);
  const Vec3 lo(0.7, -0.15, 0.0), hi(1.1, 0.35, 0.14);
  const hal::CameraIntrinsics& k = img.intrinsics;
  int on_box = 0;
  for (int v = 0; v < k.height_px; ++v) {
    for (int u = 0; u < k.width_px; ++u) {
      const Vec3 d = R_WC * k.RayC(u, v);
      const double s_box = BoxDepth(p_WC, d, lo, hi);
      const double s_plane = PlaneDepth(p_WC, d);
      const double s = s_box >= 0 ? std::min(s_box, s_plane) : s_plane;
      on_box += s_box >= 0;
      ASSERT_NEAR(img.Depth(u, v), InWindow(s, k), kDepthExactM) << "pixel " << u << ", " << v;
    }
  }
  EXPECT_GT(on_box, 500);   // the box covers a good part of the image
}

TEST_F(DepthCameraTest, RobotDoesNotSeeItself) {
  // Mounted 0.3 m above the body origin looking straight down: every ray passes through the
  // body cylinder (top at 0.06 m), which MuJoCo's mj_ray over all geoms reports; the camera
  // must see the ground through it.
  SimConfig c = NoiseFreeCamera();
  c.camera.p_BC_m = Vec3(0.0, 0.0, 0.3);
  c.camera.pitch_deg = 90.0;
  c.camera.hfov_deg = 40.0;
  c.camera.vfov_deg = 30.0;
  MujocoRobot robot(Params(), c);
  const hal::DepthImage& img = *robot.depth_image();
  Vec3 p_WC;
  Mat3 R_WC;
  CameraPose(*robot.ground_truth(), img, &p_WC, &R_WC);
  const mjModel* m = robot.model();
  const hal::CameraIntrinsics& k = img.intrinsics;
  int robot_hits = 0;
  for (int v = 0; v < k.height_px; ++v) {
    for (int u = 0; u < k.width_px; ++u) {
      const Vec3 d = R_WC * k.RayC(u, v);
      int geom = -1;
      const double s_any = mj_ray(m, robot.data(), p_WC.data(), d.data(), nullptr, 1, -1, &geom);
      if (s_any >= 0 && geom >= 0 && m->geom_bodyid[geom] != 0) ++robot_hits;
      ASSERT_NEAR(img.Depth(u, v), InWindow(PlaneDepth(p_WC, d), k), kDepthExactM) << u << ", " << v;
    }
  }
  EXPECT_GT(robot_hits, k.width_px * k.height_px / 2);   // the test can fail
}

TEST_F(DepthCameraTest, MatchesMjRayOverRandomBlocks) {
  // Reference: MuJoCo's mj_ray over the whole model, with the robot's geoms moved to geom
  // group 5 and that group excluded, for every pixel, from poses that put blocks across the
  // image borders (the camera tests each block only on the pixels its bounding sphere covers).
  TerrainItem blocks;
  blocks.type = TerrainType::kRandomBlocks;
  blocks.min_xy_m = {-1.0, -1.5};
  blocks.max_xy_m = {2.5, 1.5};
  blocks.size_m = {0.2, 0.2, 0.06};
  blocks.height_range_m = {0.02, 0.06};
  TerrainItem slope;
  slope.type = TerrainType::kSlope;
  slope.x_m = 1.5;
  slope.angle_deg = 12.0;
  slope.length_m = 1.0;
  std::unique_ptr<mjModel, ModelDeleter> m(LoadArena(Params().mjcf_path, {blocks, slope}, GroundConfig{}));
  std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m.get()));
  for (int g = 0; g < m->ngeom; ++g)
    if (m->geom_bodyid[g] != 0) m->geom_group[g] = 5;
  const mjtByte groups[mjNGROUP] = {1, 1, 1, 1, 1, 0};
  const int body = mj_name2id(m.get(), mjOBJ_BODY, "body");
  const int root = m->jnt_qposadr[m->body_jntadr[body]];
  hal::DepthCameraConfig config = NoiseFreeCamera().camera;
  SimDepthCamera camera(m.get(), config, body, 1);
  auto img = std::make_unique<hal::DepthImage>();
  int compared = 0;
  for (const Vec3& pose : {Vec3(0.0, 0.0, 0.0), Vec3(0.37, -0.21, 0.7), Vec3(1.1, 0.4, -2.0), Vec3(-0.5, 0.9, 3.0)}) {
    const Quat q(Eigen::AngleAxisd(pose.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(0.1, Vec3::UnitY()));
    d->qpos[root] = pose.x();
    d->qpos[root + 1] = pose.y();
    d->qpos[root + 2] = 0.45;
    d->qpos[root + 3] = q.w();
    d->qpos[root + 4] = q.x();
    d->qpos[root + 5] = q.y();
    d->qpos[root + 6] = q.z();
    mj_forward(m.get(), d.get());
    camera.Capture(m.get(), d.get(), img.get());
    const Mat3 R_WB = q.toRotationMatrix();
    const Vec3 p_WC = Vec3(pose.x(), pose.y(), 0.45) + R_WB * img->p_BC_m;
    const Mat3 R_WC = R_WB * img->q_BC.toRotationMatrix();
    const hal::CameraIntrinsics& k = img->intrinsics;
    for (int v = 0; v < k.height_px; ++v) {
      for (int u = 0; u < k.width_px; ++u) {
        const Vec3 r_W = R_WC * k.RayC(u, v);
        const Vec3 unit = r_W.normalized();
        int geom = -1;
        const double range = mj_ray(m.get(), d.get(), p_WC.data(), unit.data(), groups, 1, -1, &geom);
        const double expected = range < 0 ? 0.0 : InWindow(range / r_W.norm(), k);
        ASSERT_NEAR(img->Depth(u, v), expected, kDepthExactM) << "pose " << pose.transpose() << " pixel " << u << ", " << v;
        compared += geom > 0 && m->geom_type[geom] == mjGEOM_BOX;
      }
    }
  }
  EXPECT_GT(compared, 10000);   // the blocks and the slope were in view
}

TEST_F(DepthCameraTest, NoiseIsGaussianWithTheD435Scale) {
  // sigma(z) = 0.02 z^2 / 2 m: 4 cm at 2 m. 200 frames of one standing pose; the samples are
  // normalised by the closed-form sigma of each pixel's true depth.
  const RobotModel& p = Params();
  SimConfig quiet = NoiseFreeCamera();
  SimConfig noisy = quiet;
  noisy.camera.noise = true;
  for (SimConfig* c : {&quiet, &noisy}) {
    c->camera.max_depth_m = 20.0;   // keep the tail inside the window: no truncation bias
    c->camera.pitch_deg = 15.0;     // shallow, so part of the ground is 2 m away
  }
  MujocoRobot truth_robot(p, quiet);
  const hal::DepthImage& truth = *truth_robot.depth_image();
  SimDepthCamera camera(truth_robot.model(), noisy.camera, mj_name2id(truth_robot.model(), mjOBJ_BODY, "body"), 7);
  auto img = std::make_unique<hal::DepthImage>();
  const int n_px = truth.intrinsics.width_px * truth.intrinsics.height_px;
  double sum = 0, sum2 = 0, n = 0, sum2_far = 0, n_far = 0;
  for (int f = 0; f < 200; ++f) {
    camera.Capture(truth_robot.model(), truth_robot.data(), img.get());
    for (int i = 0; i < n_px; ++i) {
      const double z = truth.depth_m[i];
      if (z == 0.0) continue;   // above the horizon
      const double e = img->depth_m[i] - z;
      const double sigma = 0.02 * z * z / 2.0;
      sum += e / sigma;
      sum2 += (e / sigma) * (e / sigma);
      n += 1;
      if (std::abs(z - 2.0) < 0.1) {
        sum2_far += e * e / (z * z * z * z / 16.0);   // rescaled to z = 2 m
        n_far += 1;
      }
    }
  }
  const double mean = sum / n, std_norm = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(std_norm, 1.0, 0.01);
  ASSERT_GT(n_far, 1000);
  EXPECT_NEAR(std::sqrt(sum2_far / n_far), 0.04, 0.002);   // 2 % of 2 m
}

TEST_F(DepthCameraTest, QuantizedToMillimetres) {
  SimConfig c = NoiseFreeCamera();
  c.camera.quantization_m = 0.001;
  MujocoRobot robot(Params(), c);
  const hal::DepthImage& img = *robot.depth_image();
  for (int i = 0; i < img.intrinsics.width_px * img.intrinsics.height_px; ++i) {
    const double mm = img.depth_m[i] * 1000.0;
    ASSERT_NEAR(mm, std::round(mm), 1e-3);
  }
}

TEST_F(DepthCameraTest, FramesArriveAtTheConfiguredRate) {
  SimConfig c = NoiseFreeCamera();
  c.camera.rate_hz = 30.0;
  MujocoRobot robot(Params(), c);
  ASSERT_NE(robot.depth_image(), nullptr);
  EXPECT_EQ(robot.depth_image()->sequence, 1);   // a frame at t = 0
  EXPECT_DOUBLE_EQ(robot.depth_image()->t_s, 0.0);
  std::vector<double> times;
  long seen = 1;
  const long ticks = std::lround(1.0 / robot.tick_s());
  for (long k = 0; k < ticks; ++k) {
    robot.Step();
    if (robot.depth_image()->sequence != seen) {
      seen = robot.depth_image()->sequence;
      times.push_back(robot.depth_image()->t_s);
    }
  }
  ASSERT_EQ(times.size(), 30u);   // k / 30 s for k = 1..30 within the first second
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double due = (i + 1) / 30.0;
    EXPECT_GE(times[i], due - 1e-9);
    EXPECT_LT(times[i], due + robot.tick_s());
  }
}

TEST_F(DepthCameraTest, SwitchingTheCameraOnLeavesThePhysicsBitForBit) {
  SimConfig off;
  SimConfig on = off;
  on.camera.enabled = true;
  MujocoRobot a(Params(), off), b(Params(), on);
  hal::JointCommand hold;
  hold.mode = hal::CommandMode::kPositionPd;
  hold.q_des_rad = a.sensors().q_rad;
  hold.kp_nm_per_rad.setConstant(150.0);
  hold.kd_nms_per_rad.setConstant(3.0);
  for (int k = 0; k < 300; ++k) {   // 9 frames
    a.Write(hold);
    b.Write(hold);
    a.Step();
    b.Step();
  }
  EXPECT_EQ(b.depth_image()->sequence, 10);
  const hal::GroundTruth &x = *a.ground_truth(), &y = *b.ground_truth();
  EXPECT_EQ(x.p_WB_m, y.p_WB_m);
  EXPECT_EQ(x.q_WB.coeffs(), y.q_WB.coeffs());
  EXPECT_EQ(x.v_WB_mps, y.v_WB_mps);
  EXPECT_EQ(a.sensors().q_rad, b.sensors().q_rad);
  EXPECT_EQ(a.sensors().imu.accel_B_mps2, b.sensors().imu.accel_B_mps2);
  EXPECT_EQ(a.sensors().imu.gyro_B_radps, b.sensors().imu.gyro_B_radps);
}

TEST_F(DepthCameraTest, NoCameraUnlessConfigured) {
  SimConfig c;
  MujocoRobot robot(Params(), c);
  EXPECT_EQ(robot.depth_image(), nullptr);
}

}  // namespace
}  // namespace alphred::sim

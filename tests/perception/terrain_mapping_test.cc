// Camera to map, end to end: known terrain (floor, a box, a step) rendered by the simulated
// D435 (sim/depth_camera.h, noise on) from a body moving over it, fused with the true body
// pose, must map to the terrain's closed-form heights within the map's own uncertainty.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../testing/mujoco_fixture.h"
#include "model/robot_model.h"
#include "perception/elevation_map.h"
#include "perception/foothold_adjuster.h"
#include "sim/arena.h"
#include "sim/depth_camera.h"

namespace alphred::perception {
namespace {

using alphred::testing::StrictMujocoTest;

// The terrain of the test, world frame: a 0.14 m box on [0.8, 1.2] x [-0.3, 0.3] and a
// 0.06 m step from x = 1.8 on.
double TrueHeight(double x, double y) {
  if (x >= 0.8 && x <= 1.2 && std::abs(y) <= 0.3) return 0.14;
  if (x >= 1.8) return 0.06;
  return 0.0;
}

// Distance in x-y from (x, y) to the nearest height discontinuity of TrueHeight.
double DistanceToEdge(double x, double y) {
  const double box_dx = std::max({0.8 - x, x - 1.2, 0.0}), box_dy = std::max({-0.3 - y, y - 0.3, 0.0});
  double d_box;
  if (box_dx > 0 || box_dy > 0) {
    d_box = std::hypot(box_dx, box_dy);
  } else {
    d_box = std::min({x - 0.8, 1.2 - x, y + 0.3, 0.3 - y});
  }
  return std::min(d_box, std::abs(x - 1.8));
}

std::vector<sim::TerrainItem> Terrain() {
  sim::TerrainItem box;
  box.type = sim::TerrainType::kBox;
  box.pos_W_m = {1.0, 0.0, 0.07};
  box.size_m = {0.4, 0.6, 0.14};
  sim::TerrainItem step;
  step.type = sim::TerrainType::kStep;
  step.x_m = 1.8;
  step.height_m = 0.06;
  return {box, step};
}

struct World {
  std::unique_ptr<mjModel, sim::ModelDeleter> m;
  std::unique_ptr<mjData, sim::DataDeleter> d;
  int body = -1, root = -1;
  World() {
    const RobotModel p = LoadRobotModel(std::string(ALPHRED_SOURCE_DIR) + "/robots/alphred2");
    m.reset(sim::LoadArena(p.mjcf_path, Terrain(), sim::GroundConfig{}));
    d.reset(mj_makeData(m.get()));
    body = mj_name2id(m.get(), mjOBJ_BODY, "body");
    root = m->jnt_qposadr[m->body_jntadr[body]];
  }
  // Puts the body at (x, y, z) with yaw and pitch (rad) and returns that pose.
  BodyState Place(double x, double y, double z, double yaw, double pitch) {
    const Quat q = Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()));
    d->qpos[root] = x;
    d->qpos[root + 1] = y;
    d->qpos[root + 2] = z;
    d->qpos[root + 3] = q.w();
    d->qpos[root + 4] = q.x();
    d->qpos[root + 5] = q.y();
    d->qpos[root + 6] = q.z();
    mj_forward(m.get(), d.get());
    BodyState s;
    s.p_WB_m = Vec3(x, y, z);
    s.q_WB = q;
    s.valid = true;
    return s;
  }
};

using TerrainMappingTest = StrictMujocoTest;

TEST_F(TerrainMappingTest, KnownTerrainMapsToItsHeightsWithinNoise) {
  World w;
  hal::DepthCameraConfig cam;
  cam.enabled = true;   // the defaults: 160 x 90, 87 x 58 deg, 2 % at 2 m, 1 mm steps
  sim::SimDepthCamera camera(w.m.get(), cam, w.body, 3);
  auto img = std::make_unique<hal::DepthImage>();
  ElevationMap map;   // 2 cm, 3 m x 3 m, the camera's noise model
  // Walk from x = -0.4 to 0.9 at 0.5 m/s (one frame per 1/30 s), swaying in yaw and pitch
  // as a trotting body does.
  const int frames = static_cast<int>(1.3 / 0.5 * 30);
  double x_last = 0;
  for (int f = 0; f < frames; ++f) {
    const double t = f / 30.0;
    const BodyState body = w.Place(-0.4 + 0.5 * t, 0.02 * std::sin(3 * t), 0.4 + 0.01 * std::sin(12 * t),
                                   0.05 * std::sin(2 * t), 0.03 * std::sin(12 * t));
    w.d->time = t;
    camera.Capture(w.m.get(), w.d.get(), img.get());
    const MapUpdateResult r = map.Update(*img, body);
    ASSERT_EQ(r.status, MapUpdateStatus::kOk);
    x_last = body.p_WB_m.x();
  }
  // The map followed the body: its centre cell holds the last x.
  EXPECT_EQ(map.origin_x() + map.size_cells() / 2, map.CellX(x_last));
  // Cells 2 cm or more from an edge, from x = 0.3 m to 1.3 m ahead of the last pose.
  int candidates = 0, checked = 0, within_3_sigma = 0;
  double sum_err = 0, sum_err2 = 0, max_err = 0;
  for (int iy = map.CellY(-0.4); iy <= map.CellY(0.4); ++iy) {
    for (int ix = map.CellX(0.3); ix <= map.CellX(x_last + 1.3); ++ix) {
      const Vec2 c = map.CellCentre(ix, iy);
      if (DistanceToEdge(c.x(), c.y()) < 0.02 + 1e-9) continue;
      ++candidates;
      if (!map.Known(ix, iy)) continue;   // in the box's shadow from every pose
      const MapCell& cell = map.Cell(ix, iy);
      const double err = cell.height_m - TrueHeight(c.x(), c.y());
      ++checked;
      within_3_sigma += std::abs(err) <= 3 * std::sqrt(cell.variance_m2) + 0.001;   // + 1 mm steps
      sum_err += err;
      sum_err2 += err * err;
      max_err = std::max(max_err, std::abs(err));
    }
  }
  ASSERT_GT(checked, 2000);
  EXPECT_GT(static_cast<double>(checked) / candidates, 0.9);
  std::printf("mapped %d of %d cells: %.1f %% within 3 sigma, mean error %.2f mm, rms %.2f mm, max %.1f mm\n", checked, candidates,
              100.0 * within_3_sigma / checked, 1000 * sum_err / checked, 1000 * std::sqrt(sum_err2 / checked), 1000 * max_err);
  EXPECT_GT(static_cast<double>(within_3_sigma) / checked, 0.97);
  EXPECT_LT(std::abs(sum_err / checked), 0.002);   // no bias beyond 2 mm
  EXPECT_LT(std::sqrt(sum_err2 / checked), 0.005);   // rms: well below the 2 cm edge height

  // The adjuster on this map: a foothold on the box's near edge moves off it; one on open
  // floor stays with alpha 0.
  const RobotModel p = LoadRobotModel(std::string(ALPHRED_SOURCE_DIR) + "/robots/alphred2");
  FootholdAdjuster adjuster(MakeFootholdAdjusterConfig(p), map.resolution_m());
  FootholdRequest q;
  q.p_hip_W_m = Vec3(0.8, 0.1, 0.4);
  q.reach_m = 0.6;
  q.z_liftoff_W_m = p.foot_radius_m;
  for (double x : {0.795, 0.805, 1.195}) {
    q.p_nominal_W_m = Vec3(x, 0.0, 0.0);
    const FootholdResult r = adjuster.Adjust(map, q);
    ASSERT_EQ(r.status, FootholdStatus::kMoved) << x;
    // min_edge_distance is 5 cm from the map's edge cells; the map puts an edge up to one
    // cell (2 cm) off the true one (noisy points spill over it), so 3 cm from the true edge:
    // the foot sphere (radius 2 cm) still stands wholly on one side.
    EXPECT_GE(DistanceToEdge(r.p_W_m.x(), r.p_W_m.y()), 0.03 - 1e-9) << x;
    EXPECT_NEAR(r.p_W_m.z(), TrueHeight(r.p_W_m.x(), r.p_W_m.y()) + p.foot_radius_m, 0.01) << x;
    EXPECT_GE(r.alpha, 0.5) << x;
  }
  q.p_nominal_W_m = Vec3(1.5, 0.0, 0.0);
  q.p_hip_W_m = Vec3(1.5, 0.1, 0.4);
  const FootholdResult r = adjuster.Adjust(map, q);
  EXPECT_EQ(r.status, FootholdStatus::kKept);
  EXPECT_EQ(r.alpha, 0.0);
}

}  // namespace
}  // namespace alphred::perception

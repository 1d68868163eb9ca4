// The map updates as the robot moves: scenarios/perception_trot.yaml (the MPC trot at 0.4 m/s
// with the depth camera) run closed loop, every new frame read through the HAL interface and
// fused with the body pose of its tick. The 0.04 m obstacle ahead (x in [2.45, 2.75]) must
// appear in the recentred map at its height before the robot gets there, and a foothold on
// its near edge must be moved off it.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "../testing/mujoco_fixture.h"
#include "hal/robot_interface.h"
#include "perception/elevation_map.h"
#include "perception/foothold_adjuster.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred::perception {
namespace {

using ClosedLoopMappingTest = alphred::testing::StrictMujocoTest;

TEST_F(ClosedLoopMappingTest, ObstacleAheadAppearsInTheMovingMap) {
  Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/perception_trot.yaml");
  s.duration_s = 4.5;
  Simulation sim(s);
  const hal::RobotInterface& robot = sim.robot();
  ElevationMap map;
  long seen = 0;
  int frames = 0;
  int origin_x0 = 0;
  // The first frame (t = 0) exists before the first tick; each later one appears in a tick.
  for (bool first = true; !sim.Done(); first = false) {
    if (!first) sim.Tick();
    const hal::DepthImage* img = robot.depth_image();
    ASSERT_NE(img, nullptr);
    if (img->sequence == seen) continue;
    seen = img->sequence;
    const hal::GroundTruth& x = *robot.ground_truth();
    ASSERT_DOUBLE_EQ(x.t_s, img->t_s);   // the pose of the frame's own tick
    BodyState body;
    body.t_s = x.t_s;
    body.p_WB_m = x.p_WB_m;
    body.q_WB = x.q_WB;
    body.valid = true;
    ASSERT_EQ(map.Update(*img, body).status, MapUpdateStatus::kOk);
    if (frames++ == 0) origin_x0 = map.origin_x();
  }
  ASSERT_FALSE(sim.metrics().fell);
  EXPECT_EQ(frames, 136);   // t = k / 30 s for k = 0..135 within 4.5 s
  const double x_body = robot.ground_truth()->p_WB_m.x();
  ASSERT_GT(x_body, 1.1);   // walked ~1.2 m: the map moved with it
  EXPECT_EQ(map.origin_x() + map.size_cells() / 2, map.CellX(x_body));
  EXPECT_GT(map.origin_x() - origin_x0, 50);
  // Obstacle top and the floor before it, away from the edges, |y| < 0.3.
  int top = 0, floor = 0;
  for (int iy = map.CellY(-0.3); iy <= map.CellY(0.3); ++iy) {
    for (int ix = map.CellX(2.49); ix <= map.CellX(2.71); ++ix) {
      if (!map.Known(ix, iy)) continue;
      EXPECT_NEAR(map.Cell(ix, iy).height_m, 0.04, 0.01) << ix << ", " << iy;
      ++top;
    }
    for (int ix = map.CellX(1.8); ix <= map.CellX(2.4); ++ix) {
      if (!map.Known(ix, iy)) continue;
      EXPECT_NEAR(map.Cell(ix, iy).height_m, 0.0, 0.01) << ix << ", " << iy;
      ++floor;
    }
  }
  EXPECT_GT(top, 200);     // of 12 x 31 cells
  EXPECT_GT(floor, 400);   // of 31 x 31
  // A foothold planned on the obstacle's near edge moves off it.
  FootholdAdjuster adjuster(MakeFootholdAdjusterConfig(sim.params()), map.resolution_m());
  FootholdRequest q;
  q.p_nominal_W_m = Vec3(2.455, 0.05, 0.0);
  q.p_hip_W_m = Vec3(2.4, 0.15, 0.4);
  q.reach_m = 0.6;
  q.z_liftoff_W_m = sim.params().foot_radius_m;
  const FootholdResult r = adjuster.Adjust(map, q);
  ASSERT_EQ(r.status, FootholdStatus::kMoved);
  EXPECT_TRUE(r.p_W_m.x() <= 2.45 - 0.03 || r.p_W_m.x() >= 2.45 + 0.03) << r.p_W_m.x();
  EXPECT_GE(r.alpha, 0.5);
}

}  // namespace
}  // namespace alphred::perception

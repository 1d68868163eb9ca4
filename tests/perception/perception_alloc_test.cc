// The camera's capture inside the HAL tick, the map update of one depth frame with a
// recentre and the adjustment of 8 footholds allocate nothing (STYLE 11).
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "../testing/allocation_counter.h"
#include "model/robot_model.h"
#include "perception/elevation_map.h"
#include "perception/foothold_adjuster.h"
#include "sim/mujoco_robot.h"

namespace alphred::perception {
namespace {

TEST(PerceptionAlloc, CaptureMapUpdateAndFootholdAdjustmentAllocateNothing) {
  const RobotModel p = LoadRobotModel(std::string(ALPHRED_SOURCE_DIR) + "/robots/alphred2");
  sim::SimConfig c;
  c.camera.enabled = true;
  sim::TerrainItem box;
  box.pos_W_m = {0.9, 0.0, 0.07};
  box.size_m = {0.4, 0.6, 0.14};
  c.terrain.push_back(box);
  sim::MujocoRobot robot(p, c);
  const hal::GroundTruth& x = *robot.ground_truth();
  BodyState body;
  body.p_WB_m = x.p_WB_m;
  body.q_WB = x.q_WB;
  body.valid = true;
  ElevationMap map;
  FootholdAdjuster adjuster(MakeFootholdAdjusterConfig(p), map.resolution_m());
  FootholdRequest requests[8];
  FootholdResult results[8];
  for (int i = 0; i < 8; ++i) {
    requests[i].p_nominal_W_m = Vec3(0.5 + 0.06 * i, (i % 2 ? 0.15 : -0.15), 0.0);
    requests[i].p_hip_W_m = Vec3(0.5 + 0.06 * i, (i % 2 ? 0.1 : -0.1), 0.4);
    requests[i].reach_m = 0.6;
    requests[i].z_liftoff_W_m = 0.02;
  }
  map.Update(*robot.depth_image(), body);   // warm up
  long allocations = 0;
  int fused = 0, moved = 0;
  const long sequence0 = robot.depth_image()->sequence;
  {
    alphred::testing::AllocationWindow window;
    // HAL ticks that capture frames (the ray casts run inside Step()).
    for (int k = 0; k < 70; ++k) robot.Step();
    for (int k = 0; k < 3; ++k) {
      body.p_WB_m.x() += 0.05;   // recentres by a few cells each time
      fused += map.Update(*robot.depth_image(), body).points_fused;
      adjuster.AdjustAll(map, requests, 8, results);
      for (const FootholdResult& r : results) moved += r.status == FootholdStatus::kMoved;
    }
    allocations = window.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(robot.depth_image()->sequence, sequence0 + 2);   // frames at 1/30 and 2/30 s
  EXPECT_GT(fused, 1000);   // the work was done
  EXPECT_GT(moved, 0);      // and some footholds met the box's edge
}

}  // namespace
}  // namespace alphred::perception

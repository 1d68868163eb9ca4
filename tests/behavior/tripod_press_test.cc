// Tripod mode on MuJoCo under the EKF (tests/behavior/tripod_harness.h): pressing on a wall
// (a terrain box) with a commanded force, measured by MuJoCo's contact force on the foot,
// and striking a plate at speed (D 2.1's karate board), with the tripod upright throughout.
#include <gtest/gtest.h>

#include <cstdio>

#include "tripod_harness.h"

namespace alphred {
namespace {

using testing::TimedTask;
using testing::TripodHarness;

RobotModel Alphred2() { return LoadRobotModel(ALPHRED_SOURCE_DIR "/robots/alphred2"); }

// A wall in front of the free limb (front right): its face at x = face_x, 0.6 m high.
sim::SimConfig WallArena(double face_x, double friction, unsigned seed) {
  sim::SimConfig c;
  c.start_pose = ModePoseId::kTripod;
  c.seed = seed;
  c.ground.friction = friction;
  c.ground.elliptic_cone = true;   // MuJoCo's pyramidal soft friction creeps (sim/terrain.h)
  c.ground.impratio = 10.0;
  sim::TerrainItem wall;
  wall.type = sim::TerrainType::kBox;
  wall.pos_W_m = {face_x + 0.05, -0.3, 0.3};
  wall.size_m = {0.1, 0.6, 0.6};
  c.terrain.push_back(wall);
  return c;
}

TaskRequest Press(const Vec3& point, double force_n, double duration_s) {
  TaskRequest r;
  r.kind = TaskKind::kPress;
  r.limb = 3;
  r.point_W_m = point;
  r.direction_W = Vec3::UnitX();
  r.force_n = force_n;
  r.duration_s = duration_s;
  return r;
}

TaskRequest Strike(const Vec3& point, double speed_mps) {
  TaskRequest r;
  r.kind = TaskKind::kStrike;
  r.limb = 3;
  r.point_W_m = point;
  r.direction_W = Vec3::UnitX();
  r.speed_mps = speed_mps;
  return r;
}

TEST(TripodPress, PressesAWallWithSixtyNewtonsAndStrikesAtOneMetrePerSecond) {
  const RobotModel model = Alphred2();
  TripodHarness h(model, WallArena(0.55, 1.0, 1));
  h.Run(12.0, {{1.0, Press(Vec3(0.55, -0.25, 0.3), 60.0, 3.0)}, {7.0, Strike(Vec3(0.55, -0.35, 0.35), 1.0)}});
  const auto& sc = h.score();
  std::printf("press rmse %.4f mean %.2f N (%d samples); slip %.4f m; roll %.4f pitch %.4f; strike %.3f m/s peak %.1f N\n",
              sc.press_rmse_frac, sc.press_mean_n, sc.press_samples, sc.max_slip_m, sc.max_abs_roll_rad,
              sc.max_abs_pitch_rad, sc.strike_speed_mps, sc.strike_peak_force_n);
  for (int k = 0; k < h.mode().task_count(); ++k) {
    const TaskRecord& r = h.mode().tasks()[k];
    std::printf("task %d: %s %s t %.3f..%.3f contact %.3f\n", k, ToString(r.status), r.reason, r.t_start_s, r.t_end_s,
                r.t_contact_s);
  }
  EXPECT_EQ(h.status(), ControlStatus::kRunning) << h.mode().progress().reason;
  ASSERT_EQ(h.mode().task_count(), 2);
  EXPECT_EQ(h.mode().tasks()[0].status, TaskStatus::kOk) << h.mode().tasks()[0].reason;
  EXPECT_EQ(h.mode().tasks()[1].status, TaskStatus::kOk) << h.mode().tasks()[1].reason;
  EXPECT_GT(sc.press_samples, 2900);
  EXPECT_LE(sc.press_rmse_frac, 0.10);
  EXPECT_LE(sc.max_slip_m, 0.01);
  EXPECT_LE(sc.max_abs_roll_rad, 0.1);
  EXPECT_LE(sc.max_abs_pitch_rad, 0.1);
  EXPECT_GE(sc.strike_speed_mps, 1.0);
  EXPECT_GT(sc.strike_peak_force_n, 0.0);
  EXPECT_FALSE(sc.nonfinite_command);
}

}  // namespace
}  // namespace alphred

// The biped's pick requests (behavior/biped_pick_desk.h) on hand-placed boxes: the box's centre
// put at a distance d along the faced limb's heading (world = B: the body at the origin, level),
// its place and yaw as the desk reports them against the ones set, and which check refuses it.
// The window the geometry allows for box 4 on a 1.02 m shelf from the biped at 0.56 m is
// 0-0.393 m (grasp_feasibility_test.cc BipedShelf, against MuJoCo).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "../testing/default_robot.h"
#include "behavior/biped_pick_desk.h"
#include "hal/robot_io.h"

namespace alphred {
namespace {

constexpr double kPi = std::numbers::pi;

struct Rig {
  const RobotModel& robot = testing::DefaultRobot();
  hal::SensorFrame sensors;
  BodyState state;
  Vec3 u = Vec3::Zero(), y = Vec3::Zero();
  Rig() {
    state.p_WB_m = Vec3(0.0, 0.0, 0.4);
    state.valid = true;
    // Every leg at the biped pose with the body 0.4 m up (the free feet's places do not matter).
    const ModePose& biped = robot.mode_pose(ModePoseId::kBiped);
    for (int i = 0; i < kNumLimbs; ++i) {
      Vec3 p = biped.foot_pos_B_m[i];
      if (biped.stance[i]) p.z() = -(0.4 - robot.foot_radius_m);
      Vec3 q;
      robot.kinematics().InverseKinematics(i, p, &q);
      sensors.q_rad.segment<3>(3 * i) = q;
    }
    const double a = robot.limbs[robot.tools()->faced_limb].limb_angle_rad;
    u = Vec3(std::cos(a), std::sin(a), 0.0);
    y = Vec3::UnitZ().cross(u);
  }
  // A pick of box 4 (0.215 x 0.31 x 0.14 m, its y faces across the heading at yaw 45 deg)
  // centred d along u, lateral across it, on a shelf whose top is shelf_m, yawed by dyaw_deg.
  ControlInput Pick(int index, double d, double lateral, double shelf_m, double dyaw_deg, bool turned = false) {
    ControlInput in;
    in.t_s = 16.0;
    in.sensors = &sensors;
    in.state = &state;
    TaskRequest& r = in.command.task;
    r.kind = TaskKind::kPick;
    r.index = index;
    r.package = 0;
    r.package_size_m = turned ? Vec3(0.31, 0.215, 0.14) : Vec3(0.215, 0.31, 0.14);
    r.point_W_m = d * u + lateral * y + Vec3(0.0, 0.0, shelf_m + 0.07);
    r.package_yaw_rad = (45.0 + (turned ? 90.0 : 0.0) + dyaw_deg) * kPi / 180.0;
    return in;
  }
};

bool Says(const TaskRecord& r, const char* what) { return std::string(r.reason).find(what) != std::string::npos; }

TEST(BipedPickDesk, EachCheckRefusesWithItsReason) {
  Rig rig;
  BipedPickDesk desk(rig.robot);
  desk.Take(rig.Pick(0, 0.30, 0.0, 1.02, 0.0), 0.0, 0.56);   // inside the window
  desk.Take(rig.Pick(1, 0.30, 0.06, 1.02, 0.0), 0.0, 0.56);  // 6 cm off the heading
  desk.Take(rig.Pick(2, 0.30, 0.0, 1.02, 12.0), 0.0, 0.56);  // faces turned 12 deg
  desk.Take(rig.Pick(3, 0.70, 0.0, 1.02, 0.0), 0.0, 0.56);   // beyond the window
  desk.Take(rig.Pick(4, 0.30, 0.0, 1.70, 0.0), 0.0, 0.56);   // a shelf the pads cannot reach at all
  desk.Take(rig.Pick(5, 0.30, 0.0, 1.02, 0.0, true), 0.0, 0.56);   // given turned: its x faces across
  ASSERT_EQ(desk.count(), 6);
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(desk.record(k).status, TaskStatus::kRefused) << k;
    EXPECT_TRUE(Says(desk.record(k), "refused before contact")) << k << ": " << desk.record(k).reason;
  }
  EXPECT_TRUE(Says(desk.record(0), "not in this build")) << desk.record(0).reason;
  EXPECT_TRUE(Says(desk.record(1), "not on the faced limb's heading")) << desk.record(1).reason;
  EXPECT_TRUE(Says(desk.record(2), "turned more than 10 deg")) << desk.record(2).reason;
  EXPECT_TRUE(Says(desk.record(3), "beyond the free pair's reach")) << desk.record(3).reason;
  EXPECT_TRUE(Says(desk.record(4), "reach no side face")) << desk.record(4).reason;
  EXPECT_EQ(desk.check(4).verdict, ShelfVerdict::kOutOfReach);
  EXPECT_TRUE(Says(desk.record(5), "not in this build")) << desk.record(5).reason;
  EXPECT_TRUE(desk.turned(5));
  EXPECT_FALSE(desk.turned(0));
  // The places as set.
  EXPECT_NEAR(desk.placement(0).x(), 0.30, 1e-12);
  EXPECT_NEAR(desk.placement(0).y(), 0.0, 1e-12);
  EXPECT_NEAR(desk.placement(0).z(), 0.0, 1e-7);
  EXPECT_NEAR(desk.placement(1).y(), 0.06, 1e-12);
  EXPECT_NEAR(desk.placement(2).z(), 12.0 * kPi / 180.0, 1e-9);
  EXPECT_NEAR(desk.placement(3).x(), 0.70, 1e-12);
  EXPECT_NEAR(desk.placement(5).z(), 0.0, 1e-7);
  // The faced foot from the encoders: the biped pose's, 0.30 m out plus the 2 cm sphere.
  EXPECT_NEAR(desk.check(0).faced_foot_far_m, 0.32, 1e-6);
  EXPECT_EQ(desk.check(0).verdict, ShelfVerdict::kOverFacedFoot);
  EXPECT_NEAR(desk.check(5).d_max_m, desk.check(0).d_max_m, 1e-12);
}

TEST(BipedPickDesk, TakesEachRequestOnceAndOnlyPicks) {
  Rig rig;
  BipedPickDesk desk(rig.robot);
  ControlInput in = rig.Pick(0, 0.30, 0.0, 1.02, 0.0);
  desk.Take(in, 0.0, 0.56);
  desk.Take(in, 0.0, 0.56);   // the timeline holds the request: the same index is not new
  EXPECT_EQ(desk.count(), 1);
  ControlInput drop = rig.Pick(1, 0.30, 0.0, 1.02, 0.0);
  drop.command.task.kind = TaskKind::kDrop;
  desk.Take(drop, 0.0, 0.56);
  ControlInput press = rig.Pick(2, 0.30, 0.0, 1.02, 0.0);
  press.command.task.kind = TaskKind::kPress;
  desk.Take(press, 0.0, 0.56);
  EXPECT_EQ(desk.count(), 1);   // not the biped's: left for no mode to take
}

}  // namespace
}  // namespace alphred

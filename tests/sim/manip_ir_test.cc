// The Sharp GP2Y0A21YK model (sim/ir_range_sensor.h): its curve against the closed form
// (window, fold-back), and in the simulation a reading of a box placed on the ray against
// the ray-box distance computed here, its ~26 Hz update with the reading held in between.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../testing/default_robot.h"
#include "sim_fixture.h"
#include "../testing/mujoco_fixture.h"
#include "model/robot_model.h"
#include "sim/ir_range_sensor.h"
#include "sim/mujoco_robot.h"

namespace alphred::sim {
namespace {

const RobotModel& Params() { return ::alphred::testing::DefaultRobot(); }

// Closed form of the datasheet fit: V = a / (d + b) through (0.10 m, 2.30 V), (0.80 m, 0.40 V).
constexpr double kB = (0.40 * 0.80 - 2.30 * 0.10) / (2.30 - 0.40);   // 0.047368 m
constexpr double kA = 2.30 * (0.10 + kB);                            // 0.338947 V m

TEST(Gp2y0a21ykCurve, PassesTheDatasheetPointsAndInvertsInsideTheWindow) {
  const Gp2y0a21ykCurve c;
  EXPECT_NEAR(c.Voltage(0.10), 2.30, 1e-12);
  EXPECT_NEAR(c.Voltage(0.80), 0.40, 1e-12);
  EXPECT_NEAR(c.Voltage(0.30), kA / (0.30 + kB), 1e-12);
  for (int cm = 10; cm <= 80; ++cm) {
    const double d = std::min(std::max(cm / 100.0, 0.10), 0.80);
    EXPECT_NEAR(c.Range(c.Voltage(d), 0.10, 0.80), d, 1e-12) << d;
  }
}

TEST(Gp2y0a21ykCurve, OutsideTheWindowReadsNothing) {
  const Gp2y0a21ykCurve c;
  EXPECT_EQ(c.Range(c.Voltage(0.85), 0.10, 0.80), -1.0);
  EXPECT_EQ(c.Range(c.Voltage(3.0), 0.10, 0.80), -1.0);
  EXPECT_EQ(c.Range(c.Voltage(INFINITY), 0.10, 0.80), -1.0);   // no hit: 0 V
  EXPECT_EQ(c.Range(c.Voltage(0.08), 0.10, 0.80), -1.0);        // between the peak and 10 cm
  EXPECT_EQ(c.Range(-0.05, 0.10, 0.80), -1.0);
}

// Below the ~7 cm peak the voltage falls again: a near surface reads farther than it is.
TEST(Gp2y0a21ykCurve, FoldsBackBelowThePeak) {
  const Gp2y0a21ykCurve c;
  const double v_peak = kA / (0.07 + kB);
  EXPECT_NEAR(c.Voltage(0.035), v_peak * 0.5, 1e-12);
  EXPECT_LT(c.Voltage(0.05), c.Voltage(0.07));
  const double d = 0.05;
  const double read = kA / (v_peak * d / 0.07) - kB;   // 0.1168 m
  EXPECT_NEAR(c.Range(c.Voltage(d), 0.10, 0.80), read, 1e-12);
  EXPECT_GT(read, 0.10);   // inside the window: it looks like a real reading
  EXPECT_GT(read, 2 * d);
}

// Ray-box (axis-aligned) distance by the slab method: the reference for mj_ray.
double RayAabb(const Vec3& o, const Vec3& dir, const Vec3& centre, const Vec3& half) {
  double t0 = -INFINITY, t1 = INFINITY;
  for (int k = 0; k < 3; ++k) {
    const double a = (centre[k] - half[k] - o[k]) / dir[k], b = (centre[k] + half[k] - o[k]) / dir[k];
    t0 = std::max(t0, std::min(a, b));
    t1 = std::min(t1, std::max(a, b));
  }
  return t1 >= t0 && t0 >= 0 ? t0 : -1.0;
}

struct Ray {
  Vec3 o, dir;
};

Ray SiteRay(const MujocoRobot& robot, int limb) {
  const int site = mj_name2id(robot.model(), mjOBJ_SITE, (Params().limbs[limb].name + "_ir").c_str());
  const mjtNum* R = robot.data()->site_xmat + 9 * site;
  return {Vec3(robot.data()->site_xpos + 3 * site), Vec3(R[2], R[5], R[8])};
}

SimConfig Quiet() {
  SimConfig c = ::alphred::testing::QuietSensors();
  c.sensors.ir_noise = false;
  return c;
}

using ManipIrTest = alphred::testing::StrictMujocoTest;

// A 4 cm cube of terrain on each sensor's ray at `t` m: the reading at t = 0 is the curve's at
// the ray-box distance computed here from the site's pose.
TEST_F(ManipIrTest, ReadsABoxOnItsRayThroughTheCurve) {
  const int limb = Params().roles.manipulation[0];
  Ray ray;
  {
    MujocoRobot probe(Params(), Quiet());
    ray = SiteRay(probe, limb);
    EXPECT_EQ(probe.sensors().ir_range_m[limb], -1.0);   // the omni pose: nothing within 80 cm
  }
  const Gp2y0a21ykCurve curve;
  for (const double t : {0.15, 0.30, 0.60, 1.00}) {
    SimConfig c = Quiet();
    TerrainItem box;
    const Vec3 centre = ray.o + (t + 0.02) * ray.dir;
    box.pos_W_m = {centre.x(), centre.y(), centre.z()};
    box.size_m = {0.04, 0.04, 0.04};
    c.terrain.push_back(box);
    MujocoRobot robot(Params(), c);
    const Ray now = SiteRay(robot, limb);
    const double d = RayAabb(now.o, now.dir, centre, Vec3::Constant(0.02));
    ASSERT_GT(d, 0.0);
    EXPECT_NEAR(robot.ir_sensor(limb)->last_true_distance_m(), d, 1e-9) << t;
    const double expect = d <= 0.80 ? kA / (kA / (d + kB)) - kB : -1.0;
    EXPECT_NEAR(robot.sensors().ir_range_m[limb], expect, 1e-9) << t;
    EXPECT_EQ(curve.Range(curve.Voltage(d), 0.10, 0.80) < 0, d > 0.80);
  }
}

// One reading per 38.3 ms period, held in between: with voltage noise on, the reading changes
// exactly at the first tick at or after each k period.
TEST_F(ManipIrTest, UpdatesOncePerPeriodAndHolds) {
  const int limb = Params().roles.manipulation[1];
  Ray ray;
  {
    MujocoRobot probe(Params(), Quiet());
    ray = SiteRay(probe, limb);
  }
  SimConfig c = Quiet();
  c.sensors.ir_noise = true;
  TerrainItem box;
  const Vec3 centre = ray.o + 0.32 * ray.dir;
  box.pos_W_m = {centre.x(), centre.y(), centre.z()};
  box.size_m = {0.04, 0.04, 0.04};
  c.terrain.push_back(box);
  MujocoRobot robot(Params(), c);
  hal::JointCommand hold;
  hold.mode = hal::CommandMode::kPositionPd;
  hold.q_des_rad = robot.sensors().q_rad;
  hold.kp_nm_per_rad.setConstant(150.0);
  hold.kd_nms_per_rad.setConstant(3.0);
  const double period = Params().ir_sensors()->period_s;
  std::vector<long> changes;
  double last = robot.sensors().ir_range_m[limb];
  ASSERT_GT(last, 0.0);
  for (long k = 1; k <= 1000; ++k) {
    robot.Write(hold);
    robot.Step();
    const double r = robot.sensors().ir_range_m[limb];
    if (r != last) changes.push_back(k);
    last = r;
  }
  // Samples at k period for k = 1 .. 26 within the first second (k = 0 at t = 0).
  ASSERT_EQ(changes.size(), 26u);
  for (std::size_t k = 0; k < changes.size(); ++k)
    EXPECT_EQ(changes[k], static_cast<long>(std::ceil((k + 1) * period / 0.001 - 1e-9))) << k;
}

}  // namespace
}  // namespace alphred::sim

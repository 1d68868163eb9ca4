// scenarios/pick_box4_approach.yaml on the EKF (issue 13, D 5.3 steps 1-2): box 4 (1 kg) turned
// 10 deg from the pose the pads need and 4 cm off the pick's nominal place, where lying down as
// the robot stands the pick refuses it. The approach (behavior/manip_approach.h) trots to the pose
// that faces the box and lies down; the pick then lifts the box onto the back. Checked on the
// truth (MuJoCo's body and package poses, not the estimate): lying, the box within the pick's own
// tolerances of the nominal placement (across the faced limb's heading within 5 cm, its clamped
// faces within 10 deg, along it within 2 cm of the 0.655 m the lift path is laid out for); at the
// end the box latched on the back, upright, and no fall.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "behavior/manip_carry.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(ManipApproachScenario, FacesTheBoxLiesDownAndThePickLatchesIt) {
  const Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/pick_box4_approach.yaml");
  Simulation sim(s);
  const RobotModel& robot = sim.params();
  const double a_f = robot.limbs[robot.tools()->faced_limb].limb_angle_rad;
  const ManipCarry* carry = sim.stack().carry();
  ASSERT_NE(carry, nullptr);
  bool placed = false;
  double along = 0.0, across = 0.0, yaw_off = 0.0;
  while (!sim.Done()) {
    sim.Tick();
    if (placed || carry->count() == 0 || carry->record(0).status == TaskStatus::kRunning) continue;
    placed = true;
    // The truth as the pick would place the box: its centre along u and across it in the lying
    // body's frame, the clamped (y) faces' normal off u's normal.
    const hal::GroundTruth& t = *sim.robot_const().ground_truth();
    const sim::PackageState box = sim.robot_const().PackageStates()[0];
    const Mat3 R_WB = t.q_WB.toRotationMatrix();
    const Vec3 c_B = R_WB.transpose() * (box.pos_W_m - t.p_WB_m);
    const Vec3 u(std::cos(a_f), std::sin(a_f), 0.0), y(-std::sin(a_f), std::cos(a_f), 0.0);
    along = c_B.dot(u);
    across = c_B.dot(y);
    const Vec3 n_B = R_WB.transpose() * (box.q_WP.toRotationMatrix() * Vec3::UnitY());
    yaw_off = std::asin(std::clamp(n_B.dot(u), -1.0, 1.0));   // the normal's component along u
  }
  ASSERT_TRUE(placed);
  EXPECT_EQ(carry->record(0).kind, TaskKind::kApproach);
  EXPECT_EQ(carry->record(0).status, TaskStatus::kOk) << carry->record(0).reason;
  std::printf("figure: approach %s (%s); lying, on the truth: box along u %.4f m (nominal %.4f), across %.4f m, "
              "faces %.2f deg from the pads'\n",
              ToString(carry->record(0).status), carry->record(0).reason, along, carry->approach(0).distance_m, across,
              yaw_off * 180.0 / kPi);
  EXPECT_NEAR(along, carry->approach(0).distance_m, 0.02);
  EXPECT_LT(std::abs(across), 0.05);
  EXPECT_LT(std::abs(yaw_off), 10.0 * kPi / 180.0);
  const sim::PackageState end = sim.robot_const().PackageStates()[0];
  std::printf("figure: at the end: box on the back %d, latched %d, upright %d; fell %d\n", end.on_back ? 1 : 0,
              sim.robot_const().latched_package() == 0 ? 1 : 0, end.upright ? 1 : 0, sim.metrics().fell ? 1 : 0);
  EXPECT_TRUE(end.on_back);
  EXPECT_EQ(sim.robot_const().latched_package(), 0);
  EXPECT_TRUE(end.upright);
  EXPECT_FALSE(sim.metrics().fell);
}

}  // namespace
}  // namespace alphred

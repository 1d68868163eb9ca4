// The payload ManipCarry hands to the MPC once box 4 is latched on ALPHRED-2's back (D 5.2.4,
// D 5.3 step 6): the MPC's robot body (the robot model's, mpc::RobotSrbParams) plus the box
// where the pick-up leaves it (on the magnet's site, turned to the faced limb's heading), with
// the learned mass. Checked against two independent references: the box integrated as a grid
// of point masses (the parallel-axis theorem never used), and MuJoCo's own composite inertia
// (mjData::crb and subtree_com) of a body with the box attached rigidly (the magnet's weld).
// Then carry_to's command, refusals and ending, and the magnet, on a scripted state.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "../testing/box_on_body_mjcf.h"
#include "../testing/default_robot.h"
#include "../testing/machine_view_of.h"
#include "../testing/mujoco_fixture.h"
#include "behavior/manip_carry.h"
#include "mpc/mpc_config.h"
#include "mpc/mpc_problem.h"

namespace alphred {
namespace {

// The latched state of box 4 (D Table 5.1: 31 x 21.5 x 14 cm; 1 kg learned) on the back: its
// bottom on the body's top face at the magnet's site, its 31 cm across the faced limb's heading
// (as the pads hold it, scenarios/pick_box4.yaml).
task::PackageOnBody LatchedBox4(const RobotModel& robot, double mass_kg) {
  task::PackageOnBody box;
  box.mass_kg = mass_kg;
  box.size_m = Vec3(0.215, 0.31, 0.14);
  const Magnet* magnet = robot.magnet();
  EXPECT_NE(magnet, nullptr);
  box.p_BK_m = (magnet ? magnet->pos_B_m : Vec3::Zero()) + Vec3(0.0, 0.0, 0.07);
  const double a = robot.limbs[robot.tools()->faced_limb].limb_angle_rad;
  box.R_BK = Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix();
  return box;
}

mpc::SrbBody RobotAlone(const RobotModel& robot) {
  mpc::SrbBody b;
  b.params = mpc::RobotSrbParams(mpc::MakeMpcConfig(robot));
  return b;
}

Mat3 InertiaOf(const mpc::SrbParams& p) {
  Mat3 I = p.inertia_kgm2.asDiagonal();
  I(0, 1) = I(1, 0) = p.inertia_products_kgm2.x();
  I(0, 2) = I(2, 0) = p.inertia_products_kgm2.y();
  I(1, 2) = I(2, 1) = p.inertia_products_kgm2.z();
  return I;
}

// What ManipCarry hands to the MPC for a held package (no stances: the body only).
mpc::SrbBody Handed(const RobotModel& robot, const task::PackageOnBody& box) {
  ManipCarry carry(RobotAlone(robot), {nullptr, nullptr});
  BodyState x;
  ControlInput in;
  in.state = &x;
  ControlCommand command;
  carry.Update(in, &box, testing::MachineViewOf(true, false), &command);
  EXPECT_TRUE(carry.payload_applied());
  return carry.body();
}

TEST(ManipCarry, LatchedBox4IsTheGridOfPointMasses) {
  const RobotModel& robot = testing::DefaultRobot();
  const task::PackageOnBody box = LatchedBox4(robot, 1.0);
  const mpc::SrbBody robot_alone = RobotAlone(robot);
  const mpc::SrbBody b = Handed(robot, box);
  // The box as n^3 equal point masses at the cells' centres (midpoint rule: the second moments
  // of a cell of side h are off by m h^2 / 12 each, summed: the error is O(1/n^2)), the robot
  // its own inertia about its CoM at the body origin.
  constexpr int n = 60;
  const double m_R = robot_alone.params.mass_kg, m_K = box.mass_kg, m = m_R + m_K;
  double mass = m_R;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();   // sum m r r^T about the body origin
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Vec3 local((i + 0.5) / n - 0.5, (j + 0.5) / n - 0.5, (k + 0.5) / n - 0.5);
        const Vec3 r = box.p_BK_m + box.R_BK * local.cwiseProduct(box.size_m);
        const double dm = m_K / (n * n * n);
        mass += dm;
        first += dm * r;
        second += dm * r * r.transpose();
      }
  const Vec3 c = first / mass;
  // About c: sum m (|r - c|^2 E - (r - c)(r - c)^T) = tr(S) E - S with S = second - mass c c^T.
  const Mat3 S = second - mass * c * c.transpose();
  const Mat3 I_ref = InertiaOf(robot_alone.params) + S.trace() * Mat3::Identity() - S;
  EXPECT_NEAR(b.params.mass_kg, m, 1e-12);
  EXPECT_NEAR(mass, m, 1e-9);
  EXPECT_LT((b.p_BC_m - c).norm(), 1e-12) << b.p_BC_m.transpose() << " vs " << c.transpose();
  // The box's own second moments from the grid are short by m_K h_a^2 / 12 along each axis
  // (h_a = size_a / n): at most 1 kg * (0.31 / 60)^2 / 12 = 2.2e-6 kg m^2.
  const double grid_tol = m_K * std::pow(box.size_m.maxCoeff() / n, 2) / 6.0;
  EXPECT_LT((InertiaOf(b.params) - I_ref).cwiseAbs().maxCoeff(), grid_tol) << InertiaOf(b.params) << "\nvs\n" << I_ref;
  // The box shifts the CoM up (toward the back) and, turned 45 deg, adds an Ixy.
  EXPECT_GT(b.p_BC_m.z(), 0.0);
  EXPECT_GT(std::abs(b.params.inertia_products_kgm2.x()), 1e-4);
  EXPECT_TRUE(mpc::IsValidSrbBody(b));
}

class ManipCarryMujoco : public testing::StrictMujocoTest {};

TEST_F(ManipCarryMujoco, LatchedBox4IsMujocosCompositeInertia) {
  // A free body with the MPC's robot inertia (diagonal: its principal axes are the body's) and
  // the box as a child body at its latched pose (testing/box_on_body_mjcf.h): MuJoCo's crb of
  // the root (about the subtree's CoM, world axes = body axes at the identity pose) and its
  // subtree CoM.
  const RobotModel& robot = testing::DefaultRobot();
  for (const double mass_kg : {0.1, 1.0, 2.0, 3.0}) {
    const task::PackageOnBody box = LatchedBox4(robot, mass_kg);
    const mpc::SrbBody robot_alone = RobotAlone(robot);
    const testing::BoxOnBody scene{Vec3::Zero(), Mat3::Identity(), robot_alone.params.mass_kg, Vec3::Zero(),
                                   Mat3::Identity(), robot_alone.params.inertia_kgm2, mass_kg, box.size_m, box.p_BK_m,
                                   box.R_BK};
    const testing::MujocoComposite mj = testing::CompositeOf(scene);
    ASSERT_TRUE(mj.ok) << mj.error;
    const mpc::SrbBody b = Handed(robot, box);
    EXPECT_NEAR(b.params.mass_kg, mj.crb_mass_kg, 1e-9) << mass_kg;
    EXPECT_NEAR(mj.subtree_mass_kg, b.params.mass_kg, 1e-9);
    EXPECT_LT((b.p_BC_m - mj.com_W_m).norm(), 1e-9) << mass_kg;
    EXPECT_LT((InertiaOf(b.params) - mj.inertia_W_kgm2).cwiseAbs().maxCoeff(), 1e-9)
        << mass_kg << "\n" << InertiaOf(b.params) << "\nvs\n" << mj.inertia_W_kgm2;
  }
}

TEST(ManipCarry, ModelOffOrNothingHeldLeavesTheRobotAlone) {
  const RobotModel& robot = testing::DefaultRobot();
  const task::PackageOnBody box = LatchedBox4(robot, 1.0);
  ManipCarryConfig off;
  off.payload_model = false;
  ManipCarry carry(RobotAlone(robot), {nullptr, nullptr}, off);
  BodyState x;
  ControlInput in;
  in.state = &x;
  ControlCommand command;
  carry.Update(in, &box, testing::MachineViewOf(true, false), &command);
  EXPECT_FALSE(carry.payload_applied());
  hal::JointCommand out;
  carry.After(out);
  EXPECT_TRUE(out.magnet_on);   // the package stays latched whether the MPC models it or not
  ManipCarry on(RobotAlone(robot), {nullptr, nullptr});
  on.Update(in, &box, testing::MachineViewOf(true, false), &command);
  EXPECT_TRUE(on.payload_applied());
  on.Update(in, nullptr, testing::MachineViewOf(true, false), &command);   // released
  EXPECT_FALSE(on.payload_applied());
  hal::JointCommand none;
  on.After(none);
  EXPECT_FALSE(none.magnet_on);
}

// A carry_to (3, 0, 0) W of the latched box 4 (1 kg) on a scripted state x, the MPC's robot
// body without stances: what the carry tests below drive.
struct CarryTo {
  CarryTo() : robot(testing::DefaultRobot()), box(LatchedBox4(robot, 1.0)), carry(RobotAlone(robot), {nullptr, nullptr}) {
    in.state = &x;
    in.command.task.kind = TaskKind::kCarryTo;
    in.command.task.point_W_m = Vec3(3.0, 0.0, 0.0);
    in.command.task.index = 0;
  }
  CarryTo(const CarryTo&) = delete;
  CarryTo& operator=(const CarryTo&) = delete;

  const RobotModel& robot;
  const task::PackageOnBody box;
  ManipCarry carry;
  BodyState x;
  ControlInput in;
  ControlCommand command;
};

TEST(ManipCarry, CarryToDrivesTowardThePointAndEndsThere) {
  CarryTo c;
  ManipCarry& carry = c.carry;
  BodyState& x = c.x;
  ControlInput& in = c.in;
  ControlCommand& command = c.command;
  const task::PackageOnBody& box = c.box;
  x.q_WB = Quat(Eigen::AngleAxisd(0.5, Vec3::UnitZ()));   // heading 0.5 rad off the world's x
  // Not held: refused.
  in.command.task.index = 1;
  carry.Update(in, nullptr, testing::MachineViewOf(false, true), &command);
  ASSERT_EQ(carry.count(), 1);
  EXPECT_EQ(carry.record(0).status, TaskStatus::kRefused);
  // Held but standing: refused.
  in.command.task.index = 2;
  carry.Update(in, &box, testing::MachineViewOf(false, false), &command);
  EXPECT_EQ(carry.record(1).status, TaskStatus::kRefused);
  // On the casters: the desk's (not taken here).
  in.command.task.index = 3;
  carry.Update(in, &box, testing::MachineViewOf(true, true), &command);
  EXPECT_EQ(carry.count(), 2);
  // Trotting with the box: the command points at the target in the heading frame at the speed.
  in.command.task.index = 4;
  in.t_s = 1.0;
  carry.Update(in, &box, testing::MachineViewOf(false, true), &command);
  ASSERT_EQ(carry.count(), 3);
  EXPECT_EQ(carry.record(2).status, TaskStatus::kRunning);
  const double speed = ManipCarryConfig{}.speed_mps;
  EXPECT_NEAR(command.velocity.vx_mps, speed * std::cos(-0.5), 1e-12);
  EXPECT_NEAR(command.velocity.vy_mps, speed * std::sin(-0.5), 1e-12);
  EXPECT_EQ(command.velocity.yaw_rate_radps, 0.0);
  // Within speed / gain of the point the speed is gain * distance.
  x.p_WB_m = Vec3(2.9, 0.0, 0.3);
  carry.Update(in, &box, testing::MachineViewOf(false, true), &command);
  EXPECT_NEAR(std::hypot(command.velocity.vx_mps, command.velocity.vy_mps), 0.1 * ManipCarryConfig{}.gain_per_s, 1e-12);
  // Arrived (within arrive_tol_m): the carry holds the point while the trot goes on, the same
  // law (gain * distance, toward the point) and the heading back to where it began (0.5 rad).
  x.p_WB_m = Vec3(2.97, 0.01, 0.3);
  x.q_WB = Quat(Eigen::AngleAxisd(0.45, Vec3::UnitZ()));
  in.t_s = 11.0;
  carry.Update(in, &box, testing::MachineViewOf(false, true), &command);
  EXPECT_EQ(carry.record(2).status, TaskStatus::kRunning);
  const ManipCarryConfig cfg;
  const Vec2 v_W(cfg.gain_per_s * 0.03, -cfg.gain_per_s * 0.01);   // gain * e
  EXPECT_NEAR(command.velocity.vx_mps, std::cos(0.45) * v_W.x() + std::sin(0.45) * v_W.y(), 1e-12);
  EXPECT_NEAR(command.velocity.vy_mps, -std::sin(0.45) * v_W.x() + std::cos(0.45) * v_W.y(), 1e-12);
  EXPECT_NEAR(command.velocity.yaw_rate_radps, cfg.heading_gain_per_s * 0.05, 1e-12);
  // Pushed off again beyond arrive_tol_m while holding: still the hold, no timeout.
  x.p_WB_m = Vec3(2.90, 0.0, 0.3);
  in.t_s = 60.0;
  carry.Update(in, &box, testing::MachineViewOf(false, true), &command);
  EXPECT_EQ(carry.record(2).status, TaskStatus::kRunning);
  EXPECT_NEAR(std::hypot(command.velocity.vx_mps, command.velocity.vy_mps), 0.1 * cfg.gain_per_s, 1e-12);
  // The trot stops within hold_tol_m: ok, the miss recorded; the tracking is the trot's to the
  // point (before the arrival).
  x.p_WB_m = Vec3(2.99, 0.01, 0.3);
  in.t_s = 61.0;
  carry.Update(in, &box, testing::MachineViewOf(false, false), &command);
  EXPECT_EQ(carry.record(2).status, TaskStatus::kOk);
  EXPECT_EQ(carry.record(2).t_end_s, 61.0);
  EXPECT_NEAR(carry.miss_m(2), std::hypot(0.01, 0.01), 1e-12);
  EXPECT_EQ(carry.tracking(2).samples, 2);
  EXPECT_NEAR(carry.tracking(2).height_mean_m, 0.15, 1e-12);   // the samples at z 0 and 0.3
}

TEST(ManipCarry, TheTrotStoppingOffThePointFails) {
  CarryTo c;
  c.carry.Update(c.in, &c.box, testing::MachineViewOf(false, true), &c.command);
  c.x.p_WB_m = Vec3(2.97, 0.0, 0.3);   // arrived: within arrive_tol_m
  c.carry.Update(c.in, &c.box, testing::MachineViewOf(false, true), &c.command);
  c.x.p_WB_m = Vec3(2.95, 0.0, 0.3);   // the trot stops 5 cm off: beyond hold_tol_m
  c.carry.Update(c.in, &c.box, testing::MachineViewOf(false, false), &c.command);
  EXPECT_EQ(c.carry.record(0).status, TaskStatus::kFailed);
  EXPECT_NEAR(c.carry.miss_m(0), 0.05, 1e-12);
  // Stopped before arriving: failed as well.
  CarryTo d;
  d.carry.Update(d.in, &d.box, testing::MachineViewOf(false, true), &d.command);
  d.carry.Update(d.in, &d.box, testing::MachineViewOf(false, false), &d.command);
  EXPECT_EQ(d.carry.record(0).status, TaskStatus::kFailed);
  EXPECT_NEAR(d.carry.miss_m(0), 3.0, 1e-12);
}

TEST(ManipCarry, ReleasedDuringTheCarryFails) {
  CarryTo c;
  c.carry.Update(c.in, &c.box, testing::MachineViewOf(false, true), &c.command);
  c.carry.Update(c.in, nullptr, testing::MachineViewOf(false, true), &c.command);
  EXPECT_EQ(c.carry.record(0).status, TaskStatus::kFailed);
  EXPECT_NEAR(c.carry.miss_m(0), 3.0, 1e-12);
}

TEST(ManipCarry, NonFiniteEstimateStopsTheCarryWithAFiniteCommand) {
  CarryTo c;
  c.x.p_WB_m.x() = std::numeric_limits<double>::quiet_NaN();
  c.command.velocity.vx_mps = 0.4;
  c.carry.Update(c.in, &c.box, testing::MachineViewOf(false, true), &c.command);
  EXPECT_EQ(c.carry.record(0).status, TaskStatus::kFailed);
  EXPECT_EQ(c.command.velocity.vx_mps, 0.0);
  EXPECT_EQ(c.command.velocity.vy_mps, 0.0);
}

}  // namespace
}  // namespace alphred

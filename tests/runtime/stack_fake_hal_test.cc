// The stack needs no simulator: driven by a fake hal::RobotInterface (a robot held still in
// its omni stance; no MuJoCo anywhere) through the lockstep driver, it sends the commands
// the controllers' closed forms say, at the rates the scenario says.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include <Eigen/LU>

#include "control/locomotion_controller.h"
#include "control/mpc_stance.h"
#include "model/leg_dynamics.h"
#include "model/leg_kinematics.h"
#include "runtime/command_source.h"
#include "runtime/lockstep_driver.h"
#include "runtime/scenario.h"
#include "runtime/stack.h"
#include "../testing/still_robot.h"

namespace alphred {
namespace {

constexpr double kPi = 3.14159265358979323846;
using testing::StillRobot;

Scenario OnGroundTruth(const std::string& name) {
  Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
  s.estimator = EstimatorKind::kGroundTruth;   // the fake's truth: the state the stack works from
  return s;
}

LockstepRates RatesOf(const Scenario& s, const Stack& stack) {
  LockstepRates r;
  r.estimator_hz = s.estimator_rate_hz;
  r.planner_hz = s.planner_rate_hz;
  r.controller_hz = stack.controller_rate_hz();
  r.log_hz = s.log_rate_hz;
  return r;
}

bool Finite(const hal::JointCommand& c) {
  return c.tau_ff_nm.allFinite() && c.q_des_rad.allFinite() && c.qd_des_radps.allFinite() &&
         c.kp_nm_per_rad.allFinite() && c.kd_nms_per_rad.allFinite();
}

// The stand controller as omni's hub (`controller: stand`, scenarios/stand.yaml) on a robot
// the fake holds still in its omni stance: `start: standing`, so the machine starts in omni
// and the hub itself rises in place. (stand.yaml starts lying, and a lying start rises through
// the caster mode's rise since the caster mode landed: that rise is checked on MuJoCo in
// tests/behavior/caster_mode_test.cc; the fake's robot does not lie on its casters.)
TEST(StackOnAFakeHal, StandControllerCommandsMatchTheirClosedForm) {
  Scenario s = OnGroundTruth("stand");
  ASSERT_EQ(s.controller, ControllerKind::kStand);
  s.start = StartPose::kStanding;   // the fake's pose
  const RobotModel params = LoadRobotModel(s.robot_dir);
  StillRobot robot(params, PoseOf(s.mode));
  ScenarioTimeline timeline(s.commands);
  auto stack_owner = std::make_unique<Stack>(s, params, robot, timeline);   // large (the MPC's messages)
  Stack& stack = *stack_owner;
  LockstepDriver driver(stack, robot.tick_s(), RatesOf(s, stack));
  constexpr int kTicks = 1000;
  for (int k = 0; k < kTicks; ++k) driver.Tick(nullptr);

  // 700 Hz on the 1 kHz clock: 700 commands in the first 1000 ticks, the first at t = 0.
  ASSERT_EQ(robot.commands.size(), 700u);
  EXPECT_EQ(robot.written_at_s.front(), 0.0);
  const ModePose& pose = params.mode_pose(PoseOf(s.mode));
  const LegKinematics& kin = params.kinematics();
  const LegDynamics dyn(params);
  int n_stance = 0;
  for (bool st : pose.stance) n_stance += st ? 1 : 0;
  ASSERT_GT(n_stance, 0);
  const JointVector q = robot.sensors().q_rad;
  for (std::size_t c = 0; c < robot.commands.size(); ++c) {
    const hal::JointCommand& cmd = robot.commands[c];
    const double t = robot.written_at_s[c];
    ASSERT_TRUE(Finite(cmd)) << "t = " << t;
    EXPECT_EQ(cmd.mode, hal::CommandMode::kPositionPd);
    // Feet already at the nominal stance: the rise's targets are the joints where they are.
    EXPECT_LT((cmd.q_des_rad - q).cwiseAbs().maxCoeff(), 1e-9) << "t = " << t;
    EXPECT_EQ(cmd.qd_des_radps.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(cmd.kp_nm_per_rad.minCoeff(), 150.0);
    EXPECT_EQ(cmd.kp_nm_per_rad.maxCoeff(), 150.0);
    EXPECT_EQ(cmd.kd_nms_per_rad.minCoeff(), 3.0);
    EXPECT_EQ(cmd.kd_nms_per_rad.maxCoeff(), 3.0);
    EXPECT_LE(cmd.tau_ff_nm.cwiseAbs().maxCoeff(), params.actuator.peak_torque_nm * params.actuator.gear_ratio);
    // The feed-forward above the limbs' own gravity pushes the ground with the body's
    // weight, ramped in on 0.5 (1 - cos(pi t / 1.5 s)): sum_i J_i^-T (tau_i - G_i) = -ramp m g z.
    const double ramp = t >= 1.5 ? 1.0 : 0.5 * (1.0 - std::cos(kPi * t / 1.5));
    Vec3 push_B = Vec3::Zero();
    for (int i = 0; i < kNumLimbs; ++i) {
      const Vec3 qi = q.segment<3>(3 * i);
      const Vec3 above_gravity = cmd.tau_ff_nm.segment<3>(3 * i) - dyn.Gravity(i, qi, Vec3(0, 0, -kGravity));
      const Vec3 f_B = kin.Jacobian(i, qi).transpose().partialPivLu().solve(above_gravity);
      if (!pose.stance[i]) {
        EXPECT_LT(f_B.norm(), 1e-9);
      }
      push_B += f_B;
    }
    EXPECT_NEAR(push_B.x(), 0.0, 1e-9);
    EXPECT_NEAR(push_B.y(), 0.0, 1e-9);
    EXPECT_NEAR(push_B.z(), -ramp * params.total_mass_kg * kGravity, 1e-6) << "t = " << t;
  }
  EXPECT_EQ(stack.controller_status(), ControlStatus::kRunning);
}

TEST(StackOnAFakeHal, MpcTrotRunsItsMpcUnitAtItsRateAndSendsFiniteCommands) {
  const Scenario s = OnGroundTruth("mpc_trot");
  ASSERT_EQ(s.controller, ControllerKind::kMpc);
  const RobotModel params = LoadRobotModel(s.robot_dir);
  StillRobot robot(params, PoseOf(s.mode));
  ScenarioTimeline timeline(s.commands);
  auto stack_owner = std::make_unique<Stack>(s, params, robot, timeline);   // large (the MPC's messages)
  Stack& stack = *stack_owner;
  LockstepDriver driver(stack, robot.tick_s(), RatesOf(s, stack));
  // The first 0.25 s: every foot stands (the gait starts at 0.3 s).
  constexpr int kTicks = 250;
  for (int k = 0; k < kTicks; ++k) driver.Tick(nullptr);
  ASSERT_EQ(robot.commands.size(), 250u);   // the MPC locomotion controller: every 1 kHz tick
  for (const hal::JointCommand& c : robot.commands) ASSERT_TRUE(Finite(c));
  // The MPC unit solved every request, one per 1 / rate_hz of controller time.
  ASSERT_NE(stack.mpc(), nullptr);
  const long solves = static_cast<long>(stack.mpc()->timings().count);
  EXPECT_NEAR(solves, 0.25 * s.mpc.rate_hz, 2);
  EXPECT_EQ(stack.controller().stats().solve_timings, &stack.mpc()->timings());
  EXPECT_EQ(stack.controller().stats().solver_failures, 0);
  // Standing still at the nominal height, level and at rest: the MPC's forces carry the
  // weight (sum of f_z = m g) and have no net horizontal part.
  const auto& stance = dynamic_cast<const MpcStance&>(dynamic_cast<const LocomotionController&>(stack.controller()).stance());
  Vec3 f_sum = Vec3::Zero();
  for (int i = 0; i < kNumLimbs; ++i) f_sum += stance.last_result().f_W[i];
  EXPECT_NEAR(f_sum.z(), params.total_mass_kg * kGravity, 0.05 * params.total_mass_kg * kGravity);
  EXPECT_LT(f_sum.head<2>().norm(), 0.05 * params.total_mass_kg * kGravity);
  EXPECT_EQ(stack.controller_status(), ControlStatus::kRunning);
}

}  // namespace
}  // namespace alphred

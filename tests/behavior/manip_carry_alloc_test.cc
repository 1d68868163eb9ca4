// ManipCarry in the control cycle allocates nothing (STYLE 11): the stack's units on a fake HAL
// standing still, the MPC controller trotting; mid-run ManipCarry hands box 4's payload to the
// running MPC (as after a pick), runs a carry_to, and takes the payload away on release. The
// requests carry the combined body while it is held, the robot's alone after.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "../testing/allocation_counter.h"
#include "../testing/still_robot.h"
#include "behavior/manip_carry.h"
#include "control/locomotion_controller.h"
#include "control/mpc_stance.h"
#include "mpc/mpc_config.h"
#include "mpc/mpc_problem.h"
#include "runtime/lockstep_driver.h"
#include "runtime/scenario.h"
#include "runtime/stack.h"

namespace alphred {
namespace {

TEST(ManipCarryAlloc, PayloadAndCarryInTheCycleAllocateNothing) {
  Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/mpc_trot.yaml");
  s.estimator = EstimatorKind::kGroundTruth;
  const RobotModel params = LoadRobotModel(s.robot_dir);
  testing::StillRobot robot(params, PoseOf(s.mode));
  robot.recording = false;
  ScenarioTimeline timeline(s.commands);
  auto stack_owner = std::make_unique<Stack>(s, params, robot, timeline);
  Stack& stack = *stack_owner;
  LockstepRates rates;
  rates.estimator_hz = s.estimator_rate_hz;
  rates.controller_hz = stack.controller_rate_hz();
  LockstepDriver driver(stack, robot.tick_s(), rates);
  for (int k = 0; k < 100; ++k) driver.Tick(nullptr);
  // The test owns the stack: it may reconfigure its controller between ticks, as the stack does.
  auto& loco = const_cast<LocomotionController&>(dynamic_cast<const LocomotionController&>(stack.controller()));
  auto& stance = dynamic_cast<MpcStance&>(loco.stance());
  mpc::SrbBody robot_body;
  robot_body.params = mpc::RobotSrbParams(mpc::MakeMpcConfig(params));
  ManipCarry carry(robot_body, {&stance, nullptr});
  task::PackageOnBody box;
  box.mass_kg = 1.0;
  box.size_m = Vec3(0.215, 0.31, 0.14);
  box.p_BK_m = Vec3(0.0, 0.0, 0.12);
  ControlInput in;
  in.t_s = 1.0;
  in.state = &stack.estimate();
  in.command.task.kind = TaskKind::kCarryTo;
  in.command.task.index = 0;
  in.command.task.point_W_m = Vec3(3.0, 0.0, 0.0);
  ControlCommand command;
  hal::JointCommand joints;
  long allocations = 0;
  double mass_held = 0.0;
  {
    testing::AllocationWindow window;
    for (int k = 0; k < 300; ++k) {
      carry.Update(in, &box, false, true, &command);
      carry.After(joints);
      driver.Tick(nullptr);
    }
    mass_held = stance.last_input().body.mass_kg;
    EXPECT_TRUE(stance.last_input().body_from_input);
    carry.Update(in, nullptr, false, true, &command);   // released: the carry fails, the body goes
    for (int k = 0; k < 300; ++k) driver.Tick(nullptr);
    allocations = window.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_NEAR(mass_held, robot_body.params.mass_kg + 1.0, 1e-12);
  EXPECT_FALSE(stance.last_input().body_from_input);
  EXPECT_TRUE(joints.magnet_on);
  ASSERT_EQ(carry.count(), 1);
  EXPECT_EQ(carry.record(0).status, TaskStatus::kFailed);
  EXPECT_GT(command.velocity.vx_mps, 0.0);   // toward x = 3 m from the start
}

}  // namespace
}  // namespace alphred

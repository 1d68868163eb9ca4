// ManipCarry in the control cycle allocates nothing (STYLE 11): the stack's units on a fake HAL
// standing still (testing::StillStack), the MPC controller trotting; mid-run ManipCarry runs a
// carry_to with box 4 held (handing its payload to the running MPC, as after a pick) and fails
// it when the box is released. The payload's own hand-over to the MPC is
// ControlCycle.PayloadHandedToTheMpcMidRunAllocatesNothing's (tests/runtime).
#include <gtest/gtest.h>

#include <string>

#include "../testing/allocation_counter.h"
#include "../testing/still_stack.h"
#include "behavior/manip_carry.h"
#include "mpc/mpc_config.h"
#include "mpc/mpc_problem.h"

namespace alphred {
namespace {

TEST(ManipCarryAlloc, CarryToInTheCycleAllocatesNothing) {
  testing::StillStack still(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/mpc_trot.yaml");
  MpcStance& stance = still.mpc_stance();
  mpc::SrbBody robot_body;
  robot_body.params = mpc::RobotSrbParams(mpc::MakeMpcConfig(still.params()));
  ManipCarry carry(robot_body, {&stance, nullptr});
  task::PackageOnBody box;
  box.mass_kg = 1.0;
  box.size_m = Vec3(0.215, 0.31, 0.14);
  box.p_BK_m = Vec3(0.0, 0.0, 0.12);
  ControlInput in;
  in.t_s = 1.0;
  in.state = &still.stack().estimate();
  in.command.task.kind = TaskKind::kCarryTo;
  in.command.task.index = 0;
  in.command.task.point_W_m = Vec3(3.0, 0.0, 0.0);
  ControlCommand command;
  hal::JointCommand joints;
  long allocations = 0;
  TaskStatus while_held = TaskStatus::kOk;
  {
    testing::AllocationWindow window;
    for (int k = 0; k < 300; ++k) {
      carry.Update(in, &box, false, true, &command);
      carry.After(joints);
      still.Tick(1);
    }
    while_held = carry.record(0).status;
    carry.Update(in, nullptr, false, true, &command);   // released: the carry fails
    still.Tick(300);
    allocations = window.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(while_held, TaskStatus::kRunning);
  EXPECT_TRUE(joints.magnet_on);
  ASSERT_EQ(carry.count(), 1);
  EXPECT_EQ(carry.record(0).status, TaskStatus::kFailed);
  EXPECT_GT(command.velocity.vx_mps, 0.0);   // toward x = 3 m from the start
}

}  // namespace
}  // namespace alphred

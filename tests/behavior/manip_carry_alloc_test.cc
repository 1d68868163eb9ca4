// ManipCarry in the control cycle allocates nothing (STYLE 11): the stack's units on a fake HAL
// standing still (testing::StillStack), the MPC controller trotting; mid-run ManipCarry runs a
// carry_to with box 4 held (handing its payload to the running MPC, as after a pick) and fails
// it when the box is released. The payload's own hand-over to the MPC is
// ControlCycle.PayloadHandedToTheMpcMidRunAllocatesNothing's (tests/runtime). The approach
// (behavior/manip_approach.h) runs through every phase in the window too: the trot asked for, the
// loop, the stop, the check and the lie-down's request, with the machine's state scripted.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../testing/allocation_counter.h"
#include "../testing/machine_view_of.h"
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
      carry.Update(in, &box, testing::MachineViewOf(false, true), &command);
      carry.After(joints);
      still.Tick(1);
    }
    while_held = carry.record(0).status;
    carry.Update(in, nullptr, testing::MachineViewOf(false, true), &command);   // released: the carry fails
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

TEST(ManipCarryAlloc, ApproachInTheCycleAllocatesNothing) {
  testing::StillStack still(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/pick_box4.yaml");
  mpc::SrbBody robot_body;
  ManipCarry carry(robot_body, {nullptr, nullptr});
  carry.EnableApproach(still.params());   // configuration: allocates
  const BodyState& x = still.stack().estimate();
  // Box 4 placed so that the stand target is where the body stands: the box's yaw for the body's
  // heading, its centre moved by the body's offset from the first target.
  const RobotModel& robot = still.params();
  const double a_f = robot.limbs[robot.tools()->faced_limb].limb_angle_rad;
  const Mat3 R_WB = x.q_WB.toRotationMatrix();
  const double yaw = std::atan2(R_WB(1, 0), R_WB(0, 0));
  ControlInput in;
  in.t_s = 1.0;
  in.state = &x;
  in.command.task.kind = TaskKind::kApproach;
  in.command.task.index = 0;
  in.command.task.package_size_m = Vec3(0.215, 0.31, 0.14);
  in.command.task.package_yaw_rad = yaw + a_f + ManipApproachConfig{}.sit_yaw_rad;
  in.command.task.point_W_m = Vec3(0.5, 0.5, 0.07);
  {
    ManipApproach probe(robot);
    const char* why = "";
    ASSERT_TRUE(probe.Start(in, in.command.task, MachineView{}, &why)) << why;
    in.command.task.point_W_m += Vec3(x.p_WB_m.x(), x.p_WB_m.y(), 0.0) - probe.result().p_stand_W_m;
  }
  ControlCommand command;
  MachineView m;   // omni, the stand gait
  long allocations = 0;
  ManipApproach::Phase end = ManipApproach::Phase::kIdle;
  bool asked_trot = false, asked_stand = false, asked_caster = false;
  {
    testing::AllocationWindow window;
    for (int k = 0; k < 700; ++k) {   // 250 cycles a second (in.t_s)
      if (k == 100) m.gait = GaitType::kTrot;
      if (k == 200) m.gait = GaitType::kStand;
      if (k == 400) m.state = MachineState::kCaster;
      command = ControlCommand{};
      in.t_s = 1.0 + 0.004 * k;
      carry.Update(in, nullptr, m, &command);
      asked_trot = asked_trot || (command.gait.requested && command.gait.gait == GaitType::kTrot);
      asked_stand = asked_stand || (command.gait.requested && command.gait.gait == GaitType::kStand);
      asked_caster = asked_caster || command.mode.requested;
      still.Tick(1);
    }
    allocations = window.count();
  }
  EXPECT_EQ(allocations, 0);
  ASSERT_EQ(carry.count(), 1);
  end = carry.record(0).status == TaskStatus::kOk ? ManipApproach::Phase::kDone : ManipApproach::Phase::kIdle;
  EXPECT_TRUE(asked_trot);
  EXPECT_TRUE(asked_stand);
  EXPECT_TRUE(asked_caster);
  EXPECT_EQ(end, ManipApproach::Phase::kDone) << carry.record(0).reason;
}

}  // namespace
}  // namespace alphred

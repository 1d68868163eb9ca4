// The caster mode's control cycle allocates nothing (STYLE 11), in every stage: the whole
// closed-loop tick of tests/behavior/caster_rig.h (contact stage, EKF, CasterMode, MuJoCo
// step) under an allocation counter, from the sit through the roll, the turn, the brake
// and the rise.
#include <gtest/gtest.h>

#include "../testing/allocation_counter.h"
#include "../testing/default_robot.h"
#include "caster_rig.h"

namespace alphred {
namespace {

ControlCommand Velocity(double vx, double yaw_rate) {
  ControlCommand c;
  c.velocity.vx_mps = vx;
  c.velocity.yaw_rate_radps = yaw_rate;
  return c;
}

TEST(CasterModeAllocation, EveryStageOfTheCycleAllocatesNothing) {
  testing::CasterRig rig(alphred::testing::DefaultRobot(), testing::CasterRigConfig{});
  rig.RunFor(0.3, Velocity(0, 0));   // past every first-call latch
  rig.Start();
  struct Leg { double seconds, vx, yaw_rate; bool exit; };
  // The exit is asked for at speed: brake, untuck, rise (the command stays, the mode brakes).
  const Leg legs[] = {{2.5, 0, 0, false}, {4.0, 2.1, 0, false}, {2.0, 2.1, 0.5, false},
                      {2.0, 2.1, 0, false}, {6.0, 2.1, 0, true}};
  bool saw[static_cast<int>(CasterMode::Stage::kSafeSit) + 1] = {};
  for (const Leg& leg : legs) {
    if (leg.exit) rig.mutable_mode().RequestExit();
    long allocations = 0;
    const long n = static_cast<long>(leg.seconds / rig.robot().tick_s());
    {
      alphred::testing::AllocationWindow window;
      for (long k = 0; k < n; ++k) {
        rig.Tick(Velocity(leg.vx, leg.yaw_rate));
        saw[static_cast<int>(rig.mode().stage())] = true;
      }
      allocations = window.count();
    }
    EXPECT_EQ(allocations, 0) << "until t = " << rig.t_s() << " s, stage " << ToString(rig.mode().stage());
  }
  for (const CasterMode::Stage s : {CasterMode::Stage::kSit, CasterMode::Stage::kTuck, CasterMode::Stage::kRoll,
                                    CasterMode::Stage::kBrake, CasterMode::Stage::kRise, CasterMode::Stage::kDone})
    EXPECT_TRUE(saw[static_cast<int>(s)]) << ToString(s) << " was not run";
}

// The manipulation tasks taken while lying at rest (behavior/manip_task_desk.h): the pick's
// grasp check and placement, carry_to (not the desk's: ManipCarry takes it trotting) and drop,
// all inside the cycle, allocate nothing. A whole drop-off inside the cycle is counted in
// tests/scenarios/deliver_scenario_test.cc (after a real pick).
TEST(CasterModeAllocation, TakingManipulationTasksAllocatesNothing) {
  testing::CasterRig rig(alphred::testing::DefaultRobot(), testing::CasterRigConfig{});
  rig.RunFor(0.3, Velocity(0, 0));
  rig.Start();
  rig.RunFor(3.5, Velocity(0, 0));   // sat down and at rest on the casters
  ASSERT_EQ(rig.mode().stage(), CasterMode::Stage::kRoll);
  ControlCommand pick = Velocity(0, 0);
  pick.task.kind = TaskKind::kPick;
  pick.task.index = 0;
  pick.task.package = 0;
  pick.task.package_size_m = Vec3(0.31, 0.215, 0.14);   // box 4
  pick.task.package_yaw_rad = 0.75 * 3.14159265358979323846;
  pick.task.point_W_m = Vec3(0.35, 0.35, 0.07);
  ControlCommand carry = Velocity(0, 0), drop = Velocity(0, 0);
  carry.task.kind = TaskKind::kCarryTo;
  carry.task.index = 1;
  carry.task.point_W_m = Vec3(3.0, 0.0, 0.0);
  drop.task.kind = TaskKind::kDrop;
  drop.task.index = 2;
  long allocations = 0;
  {
    alphred::testing::AllocationWindow window;
    // The pick inside the reach window runs the whole IR scan (behavior/manip_scan.h: reach,
    // width, rise, length, retreat, return; ~17 s), then carry and drop come.
    for (const ControlCommand* c : {&pick, &carry, &drop})
      for (int k = 0, n = c == &pick ? 25000 : 300; k < n && (c != &pick || k < 300 || rig.mode().manipulation_tasks().active()); ++k)
        rig.Tick(*c);
    allocations = window.count();
  }
  EXPECT_EQ(allocations, 0);
  ASSERT_EQ(rig.mode().manipulation_tasks().count(), 2);
  EXPECT_EQ(rig.mode().manipulation_tasks().grasp(0).check.verdict, task::GraspVerdict::kGraspable);
  // No box in the rig: the scan sees no face and says so; the drop: nothing is held.
  EXPECT_FALSE(rig.mode().manipulation_tasks().active());
  EXPECT_EQ(rig.mode().task(0).status, TaskStatus::kFailed);
  EXPECT_STREQ(rig.mode().task(0).reason, "the scan did not see both clamped faces");
  EXPECT_EQ(rig.mode().task(1).kind, TaskKind::kDrop);
  EXPECT_EQ(rig.mode().task(1).status, TaskStatus::kRefused);
  EXPECT_STREQ(rig.mode().task(1).reason, "no package is held (no pick-up has completed)");
}

}  // namespace
}  // namespace alphred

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

}  // namespace
}  // namespace alphred

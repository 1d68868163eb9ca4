// STYLE 11 for the modes: the mode machine, omni's hub and the dynamic mode (the quasi-static
// FootReposition both ways, the trot between, the gait restarts and the request edges)
// allocate nothing in the control cycle. Its own binary: it replaces the global operator
// new to count (tests/testing/allocation_counter.h).
#include <gtest/gtest.h>

#include "../testing/allocation_counter.h"
#include "behavior/biped_mode.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred {
namespace {

TEST(ModeNoAlloc, TheWholeOmniDynamicOmniRunAllocatesNothingAfterStartUp) {
  Simulation sim(LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/mode_omni_dynamic.yaml"));
  for (int k = 0; k < 50; ++k) sim.Tick();   // past the first cycle's activation
  long allocations = 0;
  {
    testing::AllocationWindow window;
    while (!sim.Done()) sim.Tick();
    allocations = window.count();
  }
  EXPECT_EQ(allocations, 0);
  // The window saw both transitions and the trot between them.
  const ModeMachine& machine = sim.stack().machine();
  ASSERT_EQ(machine.transitions_size(), 2);
  EXPECT_TRUE(machine.transitions()[0].ok);
  EXPECT_TRUE(machine.transitions()[1].ok);
  EXPECT_GT(sim.metrics().distance_m, 1.0);
}

TEST(ModeNoAlloc, AFailedStepAndItsRecoveryAllocateNothing) {
  Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/mode_omni_dynamic.yaml");
  sim::Disturbance push;
  push.type = sim::DisturbanceType::kImpulse;
  push.t_s = 2.2;   // the first foot is up
  push.delta_v_W_mps = {0.5, 0.5, 0.0};
  s.disturbances = {push};
  s.duration_s = 12.0;
  s.commands.resize(2);   // the request for dynamic only
  Simulation sim(s);
  for (int k = 0; k < 50; ++k) sim.Tick();
  long allocations = 0;
  {
    testing::AllocationWindow window;
    while (!sim.Done()) sim.Tick();
    allocations = window.count();
  }
  EXPECT_EQ(allocations, 0);
  ASSERT_EQ(sim.stack().machine().transitions_size(), 1);
  EXPECT_FALSE(sim.stack().machine().transitions()[0].ok);   // the failure path ran
}

// The caster mode through the machine: the sit, the roll, the turn, the brake and the rise
// (scenarios/caster_roll.yaml).
TEST(ModeNoAlloc, TheWholeCasterRollAllocatesNothingAfterStartUp) {
  Simulation sim(LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/caster_roll.yaml"));
  for (int k = 0; k < 50; ++k) sim.Tick();
  long allocations = 0;
  {
    testing::AllocationWindow window;
    while (!sim.Done()) sim.Tick();
    allocations = window.count();
  }
  EXPECT_EQ(allocations, 0);
  ASSERT_EQ(sim.stack().machine().transitions_size(), 2);
  EXPECT_TRUE(sim.stack().machine().transitions()[0].ok);
  EXPECT_TRUE(sim.stack().machine().transitions()[1].ok);
}

// The biped mode through the machine with a pick request while it balances (scenarios/
// biped_shelf_pick.yaml): the entry, the shelf check and its refusal, the exit.
TEST(ModeNoAlloc, TheBipedShelfPickRequestAllocatesNothing) {
  Simulation sim(LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/biped_shelf_pick.yaml"));
  for (int k = 0; k < 50; ++k) sim.Tick();
  long allocations = 0;
  {
    testing::AllocationWindow window;
    while (!sim.Done()) sim.Tick();
    allocations = window.count();
  }
  EXPECT_EQ(allocations, 0);
  const auto* biped = dynamic_cast<const BipedMode*>(sim.stack().machine().mode_behavior(LocomotionMode::kBiped));
  ASSERT_NE(biped, nullptr);
  EXPECT_EQ(biped->picks().count(), 1);   // the window saw the request taken
}

}  // namespace
}  // namespace alphred

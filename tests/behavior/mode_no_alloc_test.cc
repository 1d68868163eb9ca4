// STYLE 11 for the modes: the mode machine, omni's hub and the dynamic mode (the quasi-static
// FootReposition both ways, the trot between, the gait restarts and the request edges)
// allocate nothing in the control cycle. Its own binary: it replaces the global operator
// new to count (tests/testing/allocation_counter.h).
#include <gtest/gtest.h>

#include "../testing/allocation_counter.h"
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

}  // namespace
}  // namespace alphred

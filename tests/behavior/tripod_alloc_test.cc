// STYLE 11 for the tripod mode: its control cycles (the stance force QP, the hybrid free
// limb, the task stages of a press and a strike) allocate nothing and write finite commands.
// Its own binary: it replaces malloc and the global operator new to count.
#include <gtest/gtest.h>

#include <vector>

#include "behavior/tripod_mode.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"
#include "tripod_harness.h"

#include "../testing/allocation_counter.h"

namespace alphred {
namespace {

TEST(TripodNoAlloc, PressAndStrikeCyclesAllocateNothing) {
  const RobotModel model = LoadRobotModel(ALPHRED_SOURCE_DIR "/robots/alphred2");
  sim::SimConfig c;
  c.start_pose = ModePoseId::kTripod;
  c.ground.elliptic_cone = true;
  c.ground.impratio = 10.0;
  sim::TerrainItem wall;
  wall.pos_W_m = {0.6, -0.3, 0.3};
  wall.size_m = {0.1, 0.6, 0.6};
  c.terrain.push_back(wall);
  testing::TripodHarness h(model, c);
  TaskRequest press;
  press.kind = TaskKind::kPress;
  press.limb = h.mode().free_limb();
  press.point_W_m = Vec3(0.55, -0.25, 0.3);
  press.direction_W = Vec3::UnitX();
  press.force_n = 60.0;
  press.duration_s = 1.0;
  TaskRequest strike = press;
  strike.kind = TaskKind::kStrike;
  strike.speed_mps = 1.0;
  const std::vector<testing::TimedTask> tasks = {{0.5, press}, {4.5, strike}};
  h.Run(0.4, tasks);   // past the first cycle's activation
  long allocations = 0;
  {
    testing::AllocationWindow window;
    h.Run(8.0, tasks);
    allocations = window.count();
  }
  EXPECT_EQ(allocations, 0);
  ASSERT_EQ(h.mode().task_count(), 2);
  EXPECT_EQ(h.mode().tasks()[0].status, TaskStatus::kOk);
  EXPECT_EQ(h.mode().tasks()[1].status, TaskStatus::kOk);
  EXPECT_FALSE(h.score().nonfinite_command);
}

TEST(TripodNoAlloc, TheScenarioThroughTheModeMachineAllocatesNothing) {
  // scenarios/tripod_press.yaml whole: omni, the entry (FootReposition), the press and the
  // strike, the exit, on the EKF, every tick (estimator, machine, HAL, log, score).
  Simulation sim(LoadScenario(ALPHRED_SOURCE_DIR "/scenarios/tripod_press.yaml"));
  for (int k = 0; k < 50; ++k) sim.Tick();
  long allocations = 0;
  {
    testing::AllocationWindow window;
    while (!sim.Done()) sim.Tick();
    allocations = window.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_FALSE(sim.metrics().fell);
  EXPECT_EQ(sim.stack().machine().transitions_size(), 2);
}

TEST(TripodNoAlloc, AnEntryTurnedClearOfTheWallAllocatesNothing) {
  // scenarios/mode_tour.yaml at seed 2 up to the press: the trot ends with limb 1's pose in
  // front of the wall, so the entry's placement (behavior/tripod_placement.h) searches and
  // turns the pose; the request, the search, the entry and the press all in the window.
  Scenario s = LoadScenario(ALPHRED_SOURCE_DIR "/scenarios/mode_tour.yaml");
  s.seed = 2;
  s.duration_s = 41.0;
  std::vector<Command> kept;
  for (const Command& c : s.commands)
    if (c.t_s < 40.0) kept.push_back(c);
  s.commands = kept;
  Simulation sim(s);
  while (sim.time_s() < 24.0) sim.Tick();
  long allocations = 0;
  {
    testing::AllocationWindow window;
    while (!sim.Done()) sim.Tick();
    allocations = window.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_FALSE(sim.metrics().fell);
  const auto* tripod = dynamic_cast<const TripodMode*>(sim.stack().machine().mode_behavior(LocomotionMode::kTripod));
  ASSERT_NE(tripod, nullptr);
  EXPECT_TRUE(tripod->placement().ok);
  EXPECT_NE(tripod->placement().turn_rad, 0.0);   // the search ran and turned the pose
  ASSERT_EQ(tripod->task_count(), 1);
  EXPECT_EQ(tripod->task(0).status, TaskStatus::kOk);
}

}  // namespace
}  // namespace alphred

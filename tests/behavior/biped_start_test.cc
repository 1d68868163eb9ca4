// A run that starts in the biped mode (scenarios/mode_biped_start.yaml): BipedMode's
// ActivateInMode balances from the first cycle on the two bars at the biped pose's height, and
// the exit from it reaches omni's stance. Before the fix its ground was the mean of all four
// feet, the two free ones up among them: the body was held 0.54 m up and the exit failed
// ("a free limb found no ground"). Measured on the simulator's ground truth against the robot
// model's pose heights.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred {
namespace {

TEST(BipedStart, ActivateInModeBalancesAtThePoseHeightAndTheExitReachesOmni) {
  const Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/mode_biped_start.yaml");
  ASSERT_EQ(s.mode, LocomotionMode::kBiped);
  Simulation sim(s);
  const double biped_height_m = sim.params().mode_pose(ModePoseId::kBiped).base_height_m;
  const double omni_height_m = sim.params().mode_pose(ModePoseId::kOmni).base_height_m;
  double max_height_error_m = 0.0;
  while (!sim.Done()) {
    sim.Tick();
    const double z = sim.robot_const().ground_truth()->p_WB_m.z();
    if (sim.time_s() > 1.0 && sim.time_s() < 4.0) max_height_error_m = std::max(max_height_error_m, std::abs(z - biped_height_m));
  }
  const RunMetrics m = sim.metrics();
  EXPECT_FALSE(m.fell) << m.fall_reason;
  EXPECT_LT(max_height_error_m, 0.01);
  const ModeMachine& machine = sim.stack().machine();
  ASSERT_EQ(machine.transitions_size(), 1);
  const TransitionRecord& r = machine.transitions()[0];
  EXPECT_EQ(r.from, MachineState::kBiped);
  EXPECT_EQ(r.to, MachineState::kOmni);
  EXPECT_TRUE(r.ok) << r.reason;
  EXPECT_GT(r.min_support_margin_m, 0.0);
  EXPECT_EQ(machine.state(), MachineState::kOmni);
  EXPECT_NEAR(m.final_base_height_m, omni_height_m, 0.01);
}

}  // namespace
}  // namespace alphred

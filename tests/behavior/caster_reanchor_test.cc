// After the caster mode's rise, omni's hub holds the body at the height it stood at before
// the sit (issue 12: it held 0.49 m instead of 0.40 m in the mode tour). The cause: while
// rolling no foot anchors the EKF, so its height drifts by centimetres, and where no
// flat-ground measurement pulls it back (terrain in the scenario) the hub, which holds the
// estimate's height, then stands that much too high. The fix: at the rise's settle the caster
// mode asks for the estimate's height to be re-anchored on the feet at the height they left
// when it sat down (ModeProgress::legs_anchor_height, StateEstimator::ReanchorHeight). Measured
// on the simulator's ground truth: scenarios/caster_roll.yaml with a block far off the path,
// so that the filter has no flat-ground measurement, as in the mode tour.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred {
namespace {

TEST(CasterReanchor, TheHubHoldsItsPreSitHeightAfterTheRiseWithoutAFlatGroundMeasurement) {
  Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/caster_roll.yaml");
  sim::TerrainItem block;   // nowhere near the roll: only turns the filter's flat ground off
  block.pos_W_m = {-20.0, -20.0, 0.05};
  block.size_m = {0.1, 0.1, 0.1};
  s.terrain.push_back(block);
  Simulation sim(s);
  double z_before_m = 0.0, z_err_before_m = 0.0, max_drift_m = 0.0;
  while (!sim.Done()) {
    sim.Tick();
    const double z = sim.robot_const().ground_truth()->p_WB_m.z();
    const double z_est = sim.stack().estimate().p_WB_m.z();
    if (std::abs(sim.time_s() - 0.45) < 0.5e-3) {   // omni, before the sit at 0.5 s
      z_before_m = z;
      z_err_before_m = z_est - z;
    }
    if (sim.time_s() > 4.0 && sim.time_s() < 17.5) max_drift_m = std::max(max_drift_m, std::abs(z_est - z));
  }
  const RunMetrics m = sim.metrics();
  ASSERT_FALSE(m.fell) << m.fall_reason;
  const ModeMachine& machine = sim.stack().machine();
  ASSERT_EQ(machine.transitions_size(), 2);
  ASSERT_TRUE(machine.transitions()[1].ok) << machine.transitions()[1].reason;
  EXPECT_EQ(machine.height_anchor_requests(), 1);
  // The roll does drift the estimate (else this test proves nothing) ...
  EXPECT_GT(max_drift_m, 0.02);
  // ... and back in omni the body stands where it stood before the sit.
  EXPECT_NEAR(m.final_base_height_m, z_before_m, 0.01);
  const double z_err_end_m = sim.stack().estimate().p_WB_m.z() - sim.robot_const().ground_truth()->p_WB_m.z();
  EXPECT_NEAR(z_err_end_m, z_err_before_m, 0.01);
}

}  // namespace
}  // namespace alphred

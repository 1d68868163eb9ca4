// Issue 12 item 4's acceptance through the mode machine: scenarios/biped_balance.yaml on the
// EKF, omni -> biped (a `commands[].mode` request), more than 30 s of balance with the free
// limbs moving, a lateral and a forward 0.3 m/s impulse during it, back to omni on a second
// request. No fall (Simulation's criteria, from MuJoCo's state), both transitions complete
// with a positive least support margin, and the margin the mode reports stays positive at
// every controller cycle it holds a support (entry, balance, exit).
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "behavior/biped_mode.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred {
namespace {

TEST(BipedBalance, ScenarioBalancesThroughBothPushesAndReturnsToOmni) {
  const Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/biped_balance.yaml");
  ASSERT_EQ(s.estimator, EstimatorKind::kEkf);
  Simulation sim(s);
  double min_margin = std::numeric_limits<double>::infinity(), t_balance = 0.0;
  int margins = 0;
  while (!sim.Done()) {
    sim.Tick();
    const auto* biped = dynamic_cast<const BipedMode*>(&sim.stack().machine().controller());
    if (biped == nullptr) continue;
    const ModeProgress p = biped->progress();
    if (p.phase == ModePhase::kActive) t_balance += sim.robot().tick_s();
    if (std::isfinite(p.support_margin_m) && p.phase != ModePhase::kDone) {
      min_margin = std::min(min_margin, p.support_margin_m);
      ++margins;
    }
  }
  EXPECT_FALSE(sim.metrics().fell) << sim.metrics().fall_reason;
  std::vector<ModeInterval> timeline;
  std::vector<TransitionRecord> transitions;
  sim.stack().machine().Report(sim.time_s(), &timeline, &transitions);
  ASSERT_EQ(timeline.size(), 3u);
  EXPECT_EQ(timeline[0].mode, MachineState::kOmni);
  EXPECT_EQ(timeline[1].mode, MachineState::kBiped);
  EXPECT_EQ(timeline[2].mode, MachineState::kOmni);
  ASSERT_EQ(transitions.size(), 2u);
  for (const TransitionRecord& t : transitions) {
    EXPECT_TRUE(t.ok) << ToString(t.from) << " -> " << ToString(t.to) << ": " << t.reason;
    EXPECT_GT(t.min_support_margin_m, 0.0) << ToString(t.from) << " -> " << ToString(t.to);
  }
  EXPECT_GT(t_balance, 30.0);
  EXPECT_GT(margins, 10000);
  EXPECT_GT(min_margin, 0.0);
  std::printf("biped_balance: %.1f s of balance, least support margin %.4f m (entry %.4f, exit %.4f)\n", t_balance,
              min_margin, transitions[0].min_support_margin_m, transitions[1].min_support_margin_m);
}

}  // namespace
}  // namespace alphred

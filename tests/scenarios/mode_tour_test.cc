// Issue 12 item 7: scenarios/mode_tour.yaml in one run on the EKF: every transition
// completes, no fall, the timeline holds every state of the tour in order, and the trot
// covers its metre.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred {
namespace {

TEST(ModeTour, EveryTransitionCompletesWithoutAFall) {
  const Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/mode_tour.yaml");
  ASSERT_EQ(s.estimator, EstimatorKind::kEkf);
  Simulation sim(s);
  while (!sim.Done()) sim.Tick();
  EXPECT_FALSE(sim.metrics().fell) << sim.metrics().fall_reason;
  std::vector<ModeInterval> timeline;
  std::vector<TransitionRecord> transitions;
  sim.stack().machine().Report(sim.time_s(), &timeline, &transitions);
  // The tour's states, in order: lying, then omni between every two modes.
  std::vector<MachineState> want{MachineState::kLying, MachineState::kOmni};
  for (const Command& c : s.commands) {
    if (!c.has_mode) continue;
    // A change between two modes goes through omni (D 2.1).
    if (c.mode != Mode::kOmni && want.back() != MachineState::kOmni) want.push_back(MachineState::kOmni);
    want.push_back(StateOf(c.mode));
  }
  ASSERT_EQ(timeline.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(timeline[i].mode, want[i]) << i;
  ASSERT_EQ(transitions.size(), want.size() - 1);
  for (const TransitionRecord& t : transitions) {
    EXPECT_TRUE(t.ok) << ToString(t.from) << " -> " << ToString(t.to) << ": " << t.reason;
    if (std::isfinite(t.min_support_margin_m)) {   // quasi-static transitions report one
      EXPECT_GT(t.min_support_margin_m, 0.0) << ToString(t.from) << " -> " << ToString(t.to);
    }
  }
  EXPECT_GT(sim.metrics().displacement_m, 0.9);   // the trot's metre
}

}  // namespace
}  // namespace alphred

// scenarios/tripod_press.yaml through the whole stack (the mode machine, the EKF, MuJoCo):
// issue 12 item 5's acceptance, measured on MuJoCo's ground truth.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred {
namespace {

TEST(TripodScenario, PressesSixtyNewtonsStrikesAtOneMetrePerSecondAndReturnsToOmni) {
  const Scenario s = LoadScenario(ALPHRED_SOURCE_DIR "/scenarios/tripod_press.yaml");
  ASSERT_EQ(s.estimator, EstimatorKind::kEkf);
  Simulation sim(s);
  while (!sim.Done()) sim.Tick();
  const RunMetrics m = sim.metrics();
  EXPECT_FALSE(m.fell) << m.fall_reason;
  EXPECT_LE(m.max_abs_roll_rad, 0.1);
  EXPECT_LE(m.max_abs_pitch_rad, 0.1);

  std::vector<ModeInterval> timeline;
  std::vector<TransitionRecord> transitions;
  sim.stack().machine().Report(m.sim_time_s, &timeline, &transitions);
  ASSERT_EQ(transitions.size(), 2u);
  EXPECT_EQ(transitions[0].to, MachineState::kTripod);
  EXPECT_EQ(transitions[1].to, MachineState::kOmni);
  for (const TransitionRecord& t : transitions) {
    EXPECT_TRUE(t.ok) << t.reason;
    EXPECT_GT(t.min_support_margin_m, 0.0);
  }
  EXPECT_EQ(sim.stack().machine().state(), MachineState::kOmni);

  const ModeBehavior* tripod = sim.stack().machine().mode_behavior(LocomotionMode::kTripod);
  ASSERT_NE(tripod, nullptr);
  ASSERT_EQ(tripod->task_count(), 2);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(tripod->task(k).status, TaskStatus::kOk) << tripod->task(k).reason;
    EXPECT_GT(tripod->task(k).t_start_s, transitions[0].t_end_s);   // performed in the tripod
    EXPECT_LT(tripod->task(k).t_end_s, transitions[1].t_start_s);
  }
  const TaskTruth& press = sim.task_scores().truth(0);
  EXPECT_GE(press.press_samples, 2990);   // 3 s at 1 kHz
  EXPECT_LE(press.press_force_rmse_frac, 0.10);
  EXPECT_NEAR(press.press_force_mean_n, 60.0, 6.0);
  EXPECT_LE(press.max_stance_slip_m, 0.01);
  const TaskTruth& strike = sim.task_scores().truth(1);
  EXPECT_GE(strike.strike_speed_mps, 1.0);
  EXPECT_GT(strike.strike_peak_force_n, 0.0);
  EXPECT_LE(strike.max_stance_slip_m, 0.01);
}

}  // namespace
}  // namespace alphred

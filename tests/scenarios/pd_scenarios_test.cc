// Acceptance scenarios of the position PD controller (issue 4, D 4.2.2): each runs the file
// under scenarios/ and checks the criterion its header states.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred {
namespace {

std::unique_ptr<Simulation> RunScenario(const std::string& name) {
  auto sim = std::make_unique<Simulation>(LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/" + name + ".yaml"));
  while (!sim->Done()) sim->Tick();
  return sim;
}

// Horizontal distance the base covered over the last `window_s` of the log, per second.
double MeanSpeedOverLast(const LogBuffer& log, double window_s) {
  const int t = log.Column("t_s"), x = log.Column("base_x_m"), y = log.Column("base_y_m");
  const std::size_t last = log.rows() - 1;
  std::size_t first = last;
  while (first > 0 && log.value(first - 1, t) >= log.value(last, t) - window_s) --first;
  const double dt = log.value(last, t) - log.value(first, t);
  return std::hypot(log.value(last, x) - log.value(first, x), log.value(last, y) - log.value(first, y)) / dt;
}

TEST(PdScenarios, TrotTurnTracksTheYawRate) {
  const auto sim = RunScenario("pd_trot_turn");
  const RunMetrics m = sim->metrics();
  EXPECT_STREQ(sim->controller().name(), "pd");
  EXPECT_FALSE(m.fell) << m.fall_reason << " at " << m.fall_time_s;
  EXPECT_NEAR(m.sim_time_s, 20.0, 1e-6);
  EXPECT_LE(m.yaw_rate_tracking_rmse_radps, 0.1);
}

TEST(PdScenarios, FastTrotReaches1_4MetresPerSecond) {
  const auto sim = RunScenario("pd_trot_fast");
  const RunMetrics m = sim->metrics();
  EXPECT_FALSE(m.fell) << m.fall_reason << " at " << m.fall_time_s;
  EXPECT_GE(MeanSpeedOverLast(sim->log(), 3.0), 1.4);
}

TEST(PdScenarios, CrossesTheScatteredBlocks) {
  const auto sim = RunScenario("pd_blocks");
  const RunMetrics m = sim->metrics();
  EXPECT_FALSE(m.fell) << m.fall_reason << " at " << m.fall_time_s;
  // The blocks cover x in [0.8, 4.8]: the whole body is past them (hip radius 0.2 m + feet).
  const LogBuffer& log = sim->log();
  EXPECT_GT(log.value(log.rows() - 1, log.Column("base_x_m")), 4.8 + 0.6);
}

TEST(PdScenarios, UpAndDownTheSlope) {
  const auto sim = RunScenario("pd_slope");
  const RunMetrics m = sim->metrics();
  EXPECT_FALSE(m.fell) << m.fall_reason << " at " << m.fall_time_s;
  // Up from x = 1.0 over 1.5 m at 15 deg, a 1 m top, down 1.5 m: back on the flat past x = 4.9.
  const LogBuffer& log = sim->log();
  EXPECT_GT(log.value(log.rows() - 1, log.Column("base_x_m")), 4.9 + 0.5);
}

}  // namespace
}  // namespace alphred

// Acceptance scenarios of the position PD controller (issue 4, D 4.2.2): each runs the file
// under scenarios/ and checks the criterion its header states.
#include <cmath>
#include <cstdio>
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

// A scenario written on the spot (the robot line points at the repository's robot), loaded.
std::unique_ptr<Simulation> LoadInline(const std::string& name, const std::string& body) {
  const std::string path = ::testing::TempDir() + "/" + name + ".yaml";
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return nullptr;
  std::fprintf(f, "name: %s\nrobot: %s/robots/alphred2\n%s", name.c_str(), ALPHRED_SOURCE_DIR, body.c_str());
  std::fclose(f);
  return std::make_unique<Simulation>(LoadScenario(path));
}

std::unique_ptr<Simulation> SimulateInline(const std::string& name, const std::string& body) {
  auto sim = LoadInline(name, body);
  while (sim && !sim->Done()) sim->Tick();
  return sim;
}

constexpr const char* kTrotInPlace =
    "duration_s: 5.0\nmode: dynamic\ngait: {name: trot, stance_s: 0.2, swing_s: 0.2}\ncontroller: pd\n";

TEST(PdScenarios, TorqueModeTrotsInPlace) {
  // controller: pd (D 4.2 stance PD, torque mode) on the same gait, footsteps, limb state
  // machines and swing law as the MPC.
  const auto sim = SimulateInline("pd_torque", std::string(kTrotInPlace) + "pd: {mode: torque}\n");
  ASSERT_NE(sim, nullptr);
  const RunMetrics m = sim->metrics();
  EXPECT_STREQ(sim->controller().name(), "pd");
  EXPECT_FALSE(m.fell) << m.fall_reason;
  EXPECT_LE(m.max_abs_roll_rad, 0.05);
  EXPECT_LE(m.max_abs_pitch_rad, 0.05);
  EXPECT_LE(m.displacement_m, 0.1);
}

TEST(PdScenarios, PositionModeTrotsInPlace) {
  // pd: {mode: position}: the stance legs are held by the modules' own PD (D 4.2).
  const auto sim = SimulateInline("pd_position", std::string(kTrotInPlace) + "pd: {mode: position}\n");
  ASSERT_NE(sim, nullptr);
  const RunMetrics m = sim->metrics();
  EXPECT_FALSE(m.fell) << m.fall_reason;
  EXPECT_LE(m.max_abs_roll_rad, 0.1);
  EXPECT_LE(m.max_abs_pitch_rad, 0.1);
  EXPECT_LE(m.displacement_m, 0.1);
}

TEST(PdScenarios, PositionModeSendsJointTargetsToTheModules) {
  const auto sim = LoadInline("pd_position_cmd", std::string(kTrotInPlace) + "pd: {mode: position}\n");
  ASSERT_NE(sim, nullptr);
  int position_ticks = 0;
  for (int k = 0; k < 1000; ++k) {
    sim->Tick();
    position_ticks += sim->last_command().mode == hal::CommandMode::kPositionPd ? 1 : 0;
  }
  EXPECT_GT(position_ticks, 900);
}

}  // namespace
}  // namespace alphred

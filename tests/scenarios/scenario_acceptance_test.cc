// Acceptance scenarios (issue 3, D 4.3.6): each runs the scenario file under scenarios/ in
// simulation and checks the criterion its header states.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred {
namespace {

struct ScenarioRun {
  RunMetrics metrics;
  std::unique_ptr<Simulation> sim;
};

ScenarioRun Simulate(const std::string& name) {
  ScenarioRun r;
  r.sim = std::make_unique<Simulation>(LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/" + name + ".yaml"));
  while (!r.sim->Done()) r.sim->Tick();
  r.metrics = r.sim->metrics();
  return r;
}

// Mean horizontal speed of the base over [t0, t1] from the log, m/s.
double MeanSpeed(const LogBuffer& log, double t0, double t1) {
  const int t = log.Column("t_s"), vx = log.Column("vx_W_mps"), vy = log.Column("vy_W_mps");
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < log.rows(); ++i) {
    const double ti = log.value(i, t);
    if (ti < t0 || ti > t1) continue;
    sum += std::hypot(log.value(i, vx), log.value(i, vy));
    ++n;
  }
  return n ? sum / n : NAN;
}

TEST(MpcScenarios, TrotAt0_4TracksVelocity) {
  const ScenarioRun r = Simulate("mpc_trot");
  EXPECT_FALSE(r.metrics.fell) << r.metrics.fall_reason << " at " << r.metrics.fall_time_s;
  EXPECT_NEAR(r.metrics.sim_time_s, 20.0, 1e-6);
  EXPECT_LE(r.metrics.velocity_tracking_rmse_mps, 0.05);
}

TEST(MpcScenarios, FlyingTrotReaches1MetrePerSecond) {
  const ScenarioRun r = Simulate("mpc_flying_trot");
  EXPECT_FALSE(r.metrics.fell) << r.metrics.fall_reason << " at " << r.metrics.fall_time_s;
  EXPECT_GE(MeanSpeed(r.sim->log(), r.metrics.sim_time_s - 3.0, r.metrics.sim_time_s), 0.95);
}

TEST(MpcScenarios, HeavyFeetSwingDynamicsHelp) {
  // D 4.3.6.3: with 2.02 kg tibiae, the MPC with swing-leg dynamics stays up and holds yaw
  // better than the one without.
  for (const char* gait : {"amble", "trot"}) {
    const ScenarioRun with = Simulate(std::string("mpc_heavy_") + gait + "_swing_true");
    const ScenarioRun without = Simulate(std::string("mpc_heavy_") + gait + "_swing_false");
    EXPECT_FALSE(with.metrics.fell) << gait << ": " << with.metrics.fall_reason;
    EXPECT_LT(with.metrics.yaw_error_rmse_rad, without.metrics.yaw_error_rmse_rad) << gait;
  }
}

}  // namespace
}  // namespace alphred

// Acceptance scenarios (issue 3, D 4.3.6): each runs the scenario file under scenarios/ in
// simulation and checks the criterion its header states.
#include <algorithm>
#include <cmath>
#include <cstdio>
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

// The deepest a foot in contact sinks into the ground over a run, m (the log's true foot
// centres against the foot radius).
double MaxFootSink(const LogBuffer& log, double foot_radius_m) {
  double sink = 0.0;
  for (int i = 1; i <= kNumLimbs; ++i) {
    const int z = log.Column("foot_z_limb" + std::to_string(i) + "_m");
    const int c = log.Column("contact_limb" + std::to_string(i));
    for (std::size_t k = 0; k < log.rows(); ++k)
      if (log.value(k, c) > 0.5) sink = std::max(sink, foot_radius_m - log.value(k, z));
  }
  return sink;
}

// sim/terrain.h GroundConfig: MuJoCo's default soft contact (0.02 s) lets trotting feet sink
// more than 5 mm at impact, by an amount that changes through each stance; ours 1.2 mm at
// impact and 0.2-0.3 mm through the stance.
TEST(MpcScenarios, TrottingFeetSinkAFewTenthsOfAMillimetre) {
  Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/mpc_trot.yaml");
  s.duration_s = 4.0;
  auto sink = [](const Scenario& sc) {
    Simulation sim(sc);
    while (!sim.Done()) sim.Tick();
    return MaxFootSink(sim.log(), 0.02);
  };
  const double ours = sink(s);
  s.ground.contact_time_constant_s = 0.02;
  const double mujoco_default = sink(s);
  std::printf("deepest foot sink while trotting: %.2f mm (MuJoCo's default contact: %.2f mm)\n", 1e3 * ours,
              1e3 * mujoco_default);
  EXPECT_LT(ours, 1.5e-3);
  EXPECT_GT(mujoco_default, 3.0 * ours);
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

// Largest horizontal speed of the base over [t0, t1] from the log, m/s.
double MaxSpeed(const LogBuffer& log, double t0, double t1) {
  const int t = log.Column("t_s"), vx = log.Column("vx_W_mps"), vy = log.Column("vy_W_mps");
  double m = 0;
  for (std::size_t i = 0; i < log.rows(); ++i) {
    const double ti = log.value(i, t);
    if (ti >= t0 && ti <= t1) m = std::max(m, std::hypot(log.value(i, vx), log.value(i, vy)));
  }
  return m;
}

TEST(MpcScenarios, PushRecovery) {
  // D 4.3.6.1: +0.7 m/s in +Y at 3 s, -0.7 m/s in -Y at 5.5 s while trotting in place; 1.5 s
  // after each push the speed stays within 0.1 m/s of the command (zero) until the next.
  const ScenarioRun r = Simulate("mpc_push");
  EXPECT_FALSE(r.metrics.fell) << r.metrics.fall_reason << " at " << r.metrics.fall_time_s;
  const LogBuffer& log = r.sim->log();
  EXPECT_GT(MaxSpeed(log, 3.0, 3.1), 0.5);   // the push happened
  EXPECT_LE(MaxSpeed(log, 3.0 + 1.5, 5.5 - 0.01), 0.1);
  EXPECT_GT(MaxSpeed(log, 5.5, 5.6), 0.5);
  EXPECT_LE(MaxSpeed(log, 5.5 + 1.5, r.metrics.sim_time_s), 0.1);
}

TEST(MpcScenarios, FastTrotAt1_5) {
  // Beyond D 4.3.6.2's 1.0 m/s: trot at 1.5 m/s without a fall.
  const ScenarioRun r = Simulate("mpc_fast_trot");
  EXPECT_FALSE(r.metrics.fell) << r.metrics.fall_reason << " at " << r.metrics.fall_time_s;
  EXPECT_NEAR(r.metrics.sim_time_s, 10.0, 1e-6);
  EXPECT_GE(MeanSpeed(r.sim->log(), r.metrics.sim_time_s - 3.0, r.metrics.sim_time_s), 1.4);
}

TEST(MpcScenarios, MpcRunsAreDeterministic) {
  // Lockstep simulation: the same scenario and seed give the same log, bit for bit, with the
  // MPC in the loop too (no wall-clock deadline in simulated time).
  const ScenarioRun a = Simulate("mpc_push");
  const ScenarioRun b = Simulate("mpc_push");
  const LogBuffer& la = a.sim->log();
  const LogBuffer& lb = b.sim->log();
  ASSERT_EQ(la.rows(), lb.rows());
  ASSERT_GT(la.rows(), 100u);
  for (std::size_t i = 0; i < la.rows(); ++i)
    for (std::size_t c = 0; c < la.columns(); ++c)
      ASSERT_EQ(la.value(i, c), lb.value(i, c)) << "row " << i << " column " << la.name(c);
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

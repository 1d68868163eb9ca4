// Acceptance scenarios (issue 3, D 4.3.6): each runs the scenario file under scenarios/ in
// simulation and checks the criterion its header states.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred {
namespace {

struct ScenarioRun {
  RunMetrics metrics;
  std::unique_ptr<Simulation> sim;
};

// scenarios/NAME.yaml run to its end; with swing_force_reference the MPC's force weight on the
// swing-centred forces (mpc: swing_force_reference, off in the files).
ScenarioRun Simulate(const std::string& name, bool swing_force_reference = false) {
  ScenarioRun r;
  Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
  s.mpc.swing_force_reference = swing_force_reference;
  r.sim = std::make_unique<Simulation>(std::move(s));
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

// How far foot centres rise through their stances, m (median over the stances of at least
// 150 ms, from 20 ms after touchdown to 25 ms before liftoff, the log's true foot heights):
// what leg odometry reads as the body sinking.
double MedianStanceRise(const LogBuffer& log) {
  std::vector<double> rises;
  for (int i = 1; i <= kNumLimbs; ++i) {
    const int z = log.Column("foot_z_limb" + std::to_string(i) + "_m");
    const int c = log.Column("contact_limb" + std::to_string(i));
    const int t = log.Column("t_s");
    std::size_t k = 0;
    while (k < log.rows()) {
      if (log.value(k, c) < 0.5) {
        ++k;
        continue;
      }
      std::size_t j = k;
      while (j < log.rows() && log.value(j, c) > 0.5) ++j;
      if (log.value(j - 1, t) - log.value(k, t) >= 0.15) {
        std::size_t a = k, b = j - 1;
        while (log.value(a, t) < log.value(k, t) + 0.02) ++a;
        while (log.value(b, t) > log.value(j - 1, t) - 0.025) --b;
        rises.push_back(log.value(b, z) - log.value(a, z));
      }
      k = j;
    }
  }
  if (rises.empty()) return NAN;
  std::nth_element(rises.begin(), rises.begin() + rises.size() / 2, rises.end());
  return rises[rises.size() / 2];
}

// sim/terrain.h GroundConfig: in MuJoCo's default soft contact (0.02 s) a trotting foot rises
// 2.8 mm through every stance, which the EKF reads as the body sinking; ours 0.4 mm.
TEST(MpcScenarios, TrottingFeetStayPutThroughTheirStances) {
  Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/mpc_trot.yaml");
  s.duration_s = 6.0;
  auto rise = [](const Scenario& sc) {
    Simulation sim(sc);
    while (!sim.Done()) sim.Tick();
    return MedianStanceRise(sim.log());
  };
  const double ours = rise(s);
  s.ground.contact_time_constant_s = 0.02;
  s.ground.contact_damping_ratio = 1.0;
  const double mujoco_default = rise(s);
  std::printf("median rise of a foot through its stance: %.2f mm (MuJoCo's default contact: %.2f mm)\n",
              1e3 * ours, 1e3 * mujoco_default);
  EXPECT_LT(std::abs(ours), 0.5e-3);
  EXPECT_GT(mujoco_default, 2e-3);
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

// Issue 17: the MPC at 1 kHz (scenarios/*_1khz.yaml, otherwise the same files) holds and
// tracks the commanded velocity at least as well as at 250 Hz; with the swing-centred force
// cost (mpc: swing_force_reference, docs/performance.md "fifth pass") the yaw rate too.
TEST(MpcScenarios, OneKilohertzTracksAtLeastAsWellAs250Hz) {
  for (const std::string name : {"mpc_trot", "mpc_flying_trot"}) {
    for (const bool centred : {false, true}) {
      const std::string label = name + (centred ? "_swing_centred" : "");
      const ScenarioRun slow = Simulate(name, centred);
      const ScenarioRun fast = Simulate(name + "_1khz", centred);
      EXPECT_FALSE(fast.metrics.fell) << label << ": " << fast.metrics.fall_reason << " at " << fast.metrics.fall_time_s;
      EXPECT_LE(fast.metrics.velocity_tracking_rmse_mps, slow.metrics.velocity_tracking_rmse_mps) << label;
      if (centred) {
        EXPECT_LE(fast.metrics.yaw_rate_tracking_rmse_radps, slow.metrics.yaw_rate_tracking_rmse_radps) << label;
      }
      RecordProperty(label + "_velocity_rmse_250hz", std::to_string(slow.metrics.velocity_tracking_rmse_mps));
      RecordProperty(label + "_velocity_rmse_1khz", std::to_string(fast.metrics.velocity_tracking_rmse_mps));
      RecordProperty(label + "_yaw_rate_rmse_250hz", std::to_string(slow.metrics.yaw_rate_tracking_rmse_radps));
      RecordProperty(label + "_yaw_rate_rmse_1khz", std::to_string(fast.metrics.yaw_rate_tracking_rmse_radps));
    }
  }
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

// Acceptance scenarios of issue 5's contact estimator: the MPC trot with faulty foot switches
// (false closures in 10 % of swings, 10 ms late on touchdown), with the contact estimator and,
// for the report, without it; and the trot on mu = 0.3 ground.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred {
namespace {

Scenario Load(const std::string& name) {
  return LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
}

std::unique_ptr<Simulation> Simulate(const Scenario& s) {
  auto sim = std::make_unique<Simulation>(s);
  while (!sim->Done()) sim->Tick();
  return sim;
}

// Fraction of the time after the gait started in which the decision fed to the limb state
// machines (the logged contact probability above 1/2) disagrees with MuJoCo's contact force
// (above the switch's 10 N), and the same for the switch.
struct ContactErrors {
  double fused = 0.0, switch_only = 0.0;
};
ContactErrors Disagreement(const LogBuffer& log) {
  ContactErrors e;
  int n = 0;
  const int t = log.Column("t_s");
  for (int i = 1; i <= kNumLimbs; ++i) {
    const std::string l = "limb" + std::to_string(i);
    const int fz = log.Column("fz_" + l + "_n"), sw = log.Column("contact_" + l), p = log.Column("contact_p_" + l);
    for (std::size_t r = 0; r < log.rows(); ++r) {
      if (log.value(r, t) < 1.0) continue;
      const bool truth = log.value(r, fz) > 10.0;
      e.fused += (log.value(r, p) > 0.5) != truth ? 1.0 : 0.0;
      e.switch_only += (log.value(r, sw) > 0.5) != truth ? 1.0 : 0.0;
      ++n;
    }
  }
  e.fused /= n;
  e.switch_only /= n;
  return e;
}

void Report(const char* what, const RunMetrics& m) {
  std::printf("[ report   ] %s: fell %s%s, velocity RMSE %.4f m/s, yaw-rate RMSE %.4f rad/s, max |roll| %.3f rad, "
              "max |pitch| %.3f rad\n",
              what, m.fell ? "yes at " : "no", m.fell ? std::to_string(m.fall_time_s).c_str() : "",
              m.velocity_tracking_rmse_mps, m.yaw_rate_tracking_rmse_radps, m.max_abs_roll_rad, m.max_abs_pitch_rad);
  ::testing::Test::RecordProperty(std::string(what) + "_fell", m.fell ? 1 : 0);
}

TEST(ContactScenarios, FaultySwitchesNoFallWithTheContactEstimator) {
  const Scenario s = Load("mpc_contact_faults");
  ASSERT_EQ(s.contact_estimator, ContactSource::kFused);
  const auto sim = Simulate(s);
  const RunMetrics m = sim->metrics();
  Report("fused", m);
  EXPECT_FALSE(m.fell) << m.fall_reason << " at " << m.fall_time_s;
  EXPECT_NEAR(m.sim_time_s, 20.0, 1e-6);
  // The same tracking as the fault-free trot's acceptance (issue 3).
  EXPECT_LE(m.velocity_tracking_rmse_mps, 0.05);

  // The faults were there: about 10 % of the swings got a false closure.
  int swings = 0, pulses = 0;
  for (int i = 0; i < kNumLimbs; ++i) {
    swings += sim->robot().contact_switch(i).swings();
    pulses += sim->robot().contact_switch(i).false_pulses();
  }
  std::printf("[ report   ] false closures: %d in %d swings\n", pulses, swings);
  ASSERT_GT(swings, 100);
  // Binomial: ~150 swings, std of the fraction ~0.025.
  EXPECT_NEAR(static_cast<double>(pulses) / swings, 0.1, 0.075) << pulses << " pulses in " << swings << " swings";

  // And the estimator saw through them: its decision agrees with the true contact more
  // often than the switch does.
  const ContactErrors e = Disagreement(sim->log());
  std::printf("[ report   ] disagreement with MuJoCo's contact: fused %.3f, switch %.3f\n", e.fused, e.switch_only);
  EXPECT_LT(e.fused, e.switch_only);
}

TEST(ContactScenarios, FaultySwitchesWithoutTheContactEstimatorIsReported) {
  // The same run with the raw switch driving the limb state machines. Reported, not judged:
  // with these faults it falls (the 15 ms closing delay swallows the touchdown bounces, so
  // the landing pair is never stance-owned), but that is the switch path's behaviour, not a
  // contract. What is asserted is that the fused run does at least as well.
  Scenario s = Load("mpc_contact_faults");
  s.contact_estimator = ContactSource::kSwitch;
  const RunMetrics without = Simulate(s)->metrics();
  Report("switch", without);
  s.contact_estimator = ContactSource::kFused;
  const RunMetrics with = Simulate(s)->metrics();
  EXPECT_FALSE(with.fell);
  EXPECT_LE(with.velocity_tracking_rmse_mps, without.velocity_tracking_rmse_mps);
}

TEST(ContactScenarios, LowFrictionTrotNoFall) {
  const Scenario s = Load("mpc_trot_low_friction");
  ASSERT_DOUBLE_EQ(s.ground.friction, 0.3);
  const auto sim = Simulate(s);
  const RunMetrics m = sim->metrics();
  Report("low_friction", m);
  EXPECT_FALSE(m.fell) << m.fall_reason << " at " << m.fall_time_s;
  EXPECT_NEAR(m.sim_time_s, 20.0, 1e-6);
  EXPECT_LE(m.velocity_tracking_rmse_mps, 0.05);
  // The feet did slip: some loaded foot moved over the ground faster than 5 cm/s.
  const LogBuffer& log = sim->log();
  const int t = log.Column("t_s");
  int slipping = 0;
  for (int i = 1; i <= kNumLimbs; ++i) {
    const std::string l = "limb" + std::to_string(i);
    const int fz = log.Column("fz_" + l + "_n"), fx = log.Column("fx_" + l + "_n"), fy = log.Column("fy_" + l + "_n");
    for (std::size_t r = 0; r < log.rows(); ++r) {
      if (log.value(r, t) < 1.0 || log.value(r, fz) < 20.0) continue;
      // On the friction cone's edge: the tangential force is mu f_n, the foot slides.
      if (std::hypot(log.value(r, fx), log.value(r, fy)) > 0.295 * log.value(r, fz)) ++slipping;
    }
  }
  std::printf("[ report   ] loaded log rows at the friction limit (sliding): %d\n", slipping);
  EXPECT_GT(slipping, 0);
}

}  // namespace
}  // namespace alphred

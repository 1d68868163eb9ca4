// scenarios/pronk.yaml (issue 12 item 6) on the EKF, through the mode machine: omni -> pronk
// -> omni; pronks in place for 5 s and forward at 0.5 m/s for 5 s; every hop has a flight
// phase >= 0.05 s with all four feet off, read from the ground-truth contact forces in the log
// (fz_limb<i>_n, MuJoCo's contact solver); both transitions complete; no fall.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "behavior/pronk_mode.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred {
namespace {

constexpr double kMinFlightS = 0.05;     // the acceptance's flight phase
constexpr double kLogStepS = 0.001;      // the scenario logs at 1 kHz
// A hop that had no flight of kMinFlightS leaves two periods or more between flights.
constexpr double kMaxGapPeriods = 1.5;

struct Flight {
  double t0_s, t1_s;
  double duration_s() const { return t1_s - t0_s; }
};

// Stretches of [t0, t1] in which no foot carries any ground force.
std::vector<Flight> Flights(const LogBuffer& log, double t0, double t1) {
  const int t = log.Column("t_s");
  int fz[kNumLimbs];
  for (int i = 0; i < kNumLimbs; ++i) fz[i] = log.Column("fz_limb" + std::to_string(i + 1) + "_n");
  std::vector<Flight> out;
  double start = -1;
  for (std::size_t k = 0; k < log.rows(); ++k) {
    const double tk = log.value(k, t);
    if (tk < t0 || tk > t1) continue;
    bool air = true;
    for (int i = 0; i < kNumLimbs; ++i) air = air && log.value(k, fz[i]) == 0.0;
    if (air && start < 0) start = tk;
    if (!air && start >= 0) {
      out.push_back({start, tk});
      start = -1;
    }
  }
  return out;
}

double MeanVx(const LogBuffer& log, double t0, double t1) {
  const int t = log.Column("t_s"), vx = log.Column("vx_W_mps");
  double sum = 0;
  int n = 0;
  for (std::size_t k = 0; k < log.rows(); ++k) {
    if (log.value(k, t) < t0 || log.value(k, t) > t1) continue;
    sum += log.value(k, vx);
    ++n;
  }
  return n ? sum / n : NAN;
}

// Every hop of [t0, t1] (period T) flew: flights of kMinFlightS follow each other at most
// kMaxGapPeriods T apart, from t0 to t1, and there is one per period.
void ExpectEveryHopFlies(const LogBuffer& log, double t0, double t1, double period_s, const char* what) {
  std::vector<Flight> flights;
  for (const Flight& f : Flights(log, t0, t1))
    if (f.duration_s() >= kMinFlightS - kLogStepS / 2) flights.push_back(f);
  ASSERT_FALSE(flights.empty()) << what;
  double last = t0;
  for (const Flight& f : flights) {
    EXPECT_LE(f.t0_s - last, kMaxGapPeriods * period_s) << what << ": no flight between " << last << " and " << f.t0_s;
    last = f.t0_s;
  }
  EXPECT_LE(t1 - last, kMaxGapPeriods * period_s) << what << ": no flight after " << last;
  const int hops = static_cast<int>(std::floor((t1 - t0) / period_s));
  EXPECT_GE(static_cast<int>(flights.size()), hops) << what;
  EXPECT_LE(static_cast<int>(flights.size()), hops + 1) << what;
  double shortest = 1e9;
  for (const Flight& f : flights) shortest = std::min(shortest, f.duration_s());
  std::printf("%s: %zu hops in [%.2f, %.2f] s, shortest flight %.3f s\n", what, flights.size(), t0, t1, shortest);
}

TEST(PronkScenario, PronksInPlaceAndForwardWithAFlightEveryHop) {
  const Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/pronk.yaml");
  ASSERT_EQ(s.estimator, EstimatorKind::kEkf);
  ASSERT_EQ(s.commands.size(), 4u);
  Simulation sim(s);
  while (!sim.Done()) sim.Tick();
  const RunMetrics m = sim.metrics();
  EXPECT_FALSE(m.fell) << m.fall_reason;
  EXPECT_EQ(sim.simulation_failure(), nullptr);
  // omni -> pronk -> omni, both transitions complete with the CoM inside the support.
  std::vector<ModeInterval> timeline;
  std::vector<TransitionRecord> transitions;
  sim.stack().machine().Report(sim.time_s(), &timeline, &transitions);
  ASSERT_EQ(timeline.size(), 3u);
  EXPECT_EQ(timeline[1].mode, MachineState::kPronk);
  EXPECT_EQ(timeline[2].mode, MachineState::kOmni);
  ASSERT_EQ(transitions.size(), 2u);
  for (const TransitionRecord& t : transitions) {
    EXPECT_TRUE(t.ok) << ToString(t.from) << " -> " << ToString(t.to) << ": " << t.reason;
    EXPECT_GT(t.min_support_margin_m, 0.0);
  }
  // The hops: from the end of the entry (the mode active: hopping) to the forward command,
  // and from one ramp (0.5 m/s at 0.5 m/s^2) after it to the exit request.
  const PronkConfig pronk;
  const double period = pronk.stance_s + pronk.flight_s;
  const double t_hop = transitions[0].t_end_s, t_forward = s.commands[2].t_s, t_exit = s.commands[3].t_s;
  const double t_at_speed = t_forward + s.commands[2].vx_mps / pronk.max_accel_mps2;
  EXPECT_GE(t_forward - t_hop, 5.0);
  EXPECT_GE(t_exit - t_at_speed, 5.0);
  ExpectEveryHopFlies(sim.log(), t_hop, t_forward, period, "in place");
  ExpectEveryHopFlies(sim.log(), t_at_speed, t_exit, period, "forward");
  // In place, and forward at the command: the mean base velocity over whole hops (the base
  // moves back and forth within each hop as the legs swing).
  EXPECT_LT(std::abs(MeanVx(sim.log(), t_hop + 1.0, t_hop + 1.0 + 10 * period)), 0.05);
  EXPECT_NEAR(MeanVx(sim.log(), t_exit - 10 * period, t_exit), 0.5, 0.05);
  // No flight once the exit's ramp down is over and the next mid-stance has passed.
  for (const Flight& f : Flights(sim.log(), t_exit + s.commands[2].vx_mps / pronk.max_accel_mps2 + period, s.duration_s))
    EXPECT_LT(f.duration_s(), kMinFlightS) << "a flight at " << f.t0_s;
}

}  // namespace
}  // namespace alphred

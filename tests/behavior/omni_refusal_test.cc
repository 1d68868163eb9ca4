// A refused request leaves the robot standing in omni whatever the user's velocity
// (scenarios/mode_refused_request.yaml; behavior/omni_velocity_limit.h). The refusal is read
// from the machine's report, the records summary.json's `transitions` are written from
// (app/summary_json.cc); the stand from the simulator's ground truth.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred {
namespace {

struct Outcome {
  RunMetrics metrics;
  std::vector<TransitionRecord> transitions;
  double max_travel_m = 0.0;   // from where the body stood when vx was commanded (5 s)
};

Outcome RunScenario(const Scenario& s) {
  Simulation sim(s);
  Vec3 p0 = Vec3::Zero();
  Outcome o;
  while (!sim.Done()) {
    sim.Tick();
    const Vec3& p = sim.robot_const().ground_truth()->p_WB_m;
    if (std::abs(sim.time_s() - 5.0) < 0.5e-3) p0 = p;
    if (sim.time_s() > 5.0) o.max_travel_m = std::max(o.max_travel_m, (p - p0).head<2>().norm());
  }
  o.metrics = sim.metrics();
  std::vector<ModeInterval> timeline;
  sim.stack().machine().Report(o.metrics.sim_time_s, &timeline, &o.transitions);
  return o;
}

Scenario Load() { return LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/mode_refused_request.yaml"); }

TEST(OmniRefusal, ARefusedBipedRequestThenACasterSpeedLeavesTheRobotStanding) {
  const Scenario s = Load();
  const Outcome o = RunScenario(s);
  ASSERT_EQ(o.transitions.size(), 1u);
  const TransitionRecord& r = o.transitions[0];
  EXPECT_EQ(r.to, MachineState::kBiped);
  EXPECT_FALSE(r.ok);
  EXPECT_STREQ(r.reason, "a foot is not on the ground");
  EXPECT_FALSE(o.metrics.fell) << o.metrics.fall_reason;
  EXPECT_LT(o.max_travel_m, 0.02);   // the stand gait: omni holds still
  EXPECT_NEAR(o.metrics.final_base_height_m, 0.40, 0.02);
}

// The same with a trot: refused, the trot comes back, and omni trots at its limit instead of
// 2.1 m/s (the MPC in omni's pose fell at 2.1 m/s).
TEST(OmniRefusal, ARefusedRequestThenACasterSpeedOnATrotWalksAtOmnisLimit) {
  Scenario s = Load();
  s.gait.name = GaitType::kTrot;
  const Outcome o = RunScenario(s);
  ASSERT_EQ(o.transitions.size(), 1u);
  EXPECT_FALSE(o.transitions[0].ok);
  EXPECT_FALSE(o.metrics.fell) << o.metrics.fall_reason;
  // 4 s at no more than 1.0 m/s (OmniVelocityLimit's default), and moving.
  EXPECT_LT(o.max_travel_m, 4.0 * OmniVelocityLimit{}.max_speed_mps);
  EXPECT_GT(o.max_travel_m, 1.0);
}

}  // namespace
}  // namespace alphred

// scenarios/biped_exit_ekf.yaml: the biped's exit to omni on the EKF after 6 s of balance, the
// request that failed on 447fe24 ("a stepping foot found no ground"; docs/modes.md "The exit
// on the EKF"). Against MuJoCo's state: no fall, both transitions complete, the hind bar holds
// its place on the ground while the faced foot steps out (on 447fe24 its hip stood 1.1 cm from
// the foot, the hip yaw swung through a radian and the bar slid 7 cm), and the robot ends on
// four loaded feet at omni's height.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "behavior/biped_mode.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred {
namespace {

TEST(BipedExitEkf, TheExitAfterAShortBalanceCompletesAndTheHindBarHolds) {
  const Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/biped_exit_ekf.yaml");
  ASSERT_EQ(s.estimator, EstimatorKind::kEkf);
  Simulation sim(s);
  const RobotModel& robot = sim.params();
  const int hind = robot.roles.biped_stance[1];
  bool exiting = false, hind_stepped = false;
  Vec3 p_hind_W = Vec3::Zero();
  double hind_slide_m = 0.0;
  while (!sim.Done()) {
    sim.Tick();
    const auto* biped = dynamic_cast<const BipedMode*>(&sim.stack().machine().controller());
    if (biped == nullptr) continue;
    const hal::GroundTruth& g = *sim.robot_const().ground_truth();
    if (!exiting && biped->progress().phase == ModePhase::kExiting) {
      exiting = true;
      p_hind_W = g.p_WF_m[hind];
    }
    if (exiting && biped->step_limb() == hind && !biped->stepping_to_biped()) hind_stepped = true;
    if (exiting && !hind_stepped) hind_slide_m = std::max(hind_slide_m, (g.p_WF_m[hind] - p_hind_W).head<2>().norm());
  }
  EXPECT_FALSE(sim.metrics().fell) << sim.metrics().fall_reason;
  std::vector<ModeInterval> timeline;
  std::vector<TransitionRecord> transitions;
  sim.stack().machine().Report(sim.time_s(), &timeline, &transitions);
  ASSERT_EQ(transitions.size(), 2u);
  for (const TransitionRecord& t : transitions) {
    EXPECT_TRUE(t.ok) << ToString(t.from) << " -> " << ToString(t.to) << ": " << t.reason;
    EXPECT_GT(t.min_support_margin_m, 0.0) << ToString(t.from) << " -> " << ToString(t.to);
  }
  ASSERT_EQ(timeline.size(), 3u);
  EXPECT_EQ(timeline[2].mode, MachineState::kOmni);
  EXPECT_TRUE(exiting);
  EXPECT_TRUE(hind_stepped);
  EXPECT_LT(hind_slide_m, 0.01);
  const hal::GroundTruth& g = *sim.robot_const().ground_truth();
  for (int i = 0; i < kNumLimbs; ++i) EXPECT_GT(g.f_WF_n[i].z(), 10.0) << "limb " << i;
  EXPECT_NEAR(g.p_WB_m.z(), robot.mode_pose(ModePoseId::kOmni).base_height_m, 0.02);
  std::printf("biped_exit_ekf figure: exit %.3f -> %.3f s, least margins %.4f / %.4f m, hind bar slid %.4f m\n",
              transitions[1].t_start_s, transitions[1].t_end_s, transitions[0].min_support_margin_m,
              transitions[1].min_support_margin_m, hind_slide_m);
}

}  // namespace
}  // namespace alphred

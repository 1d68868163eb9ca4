// scenarios/caster_roll.yaml through the mode machine, on the EKF (issue 12's acceptance for
// the caster mode): omni -> caster (sit onto the casters), the roll at D's 2.1 m/s (mean
// speed over 3 s), a 90 deg turn on the yaw-rate command, the stop within 2 m of the zero
// command, caster -> omni (the rise); both transitions complete; no fall; nothing but the
// casters and the feet touches the ground. Measured on the simulator's ground truth.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/so3.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(CasterScenario, SitsRollsTurnsStopsAndRisesThroughTheModeMachine) {
  const Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/caster_roll.yaml");
  ASSERT_EQ(s.estimator, EstimatorKind::kEkf);
  Simulation sim(s);
  // The scenario's timeline: vx 2.1 from 4 s, yaw rate 0.5 over [10, 13.14] s, zero at
  // 14.5 s, omni requested at 17.5 s.
  constexpr double kCruiseFromS = 6.5, kCruiseToS = 9.5, kTurnFromS = 10.0, kTurnEndS = 14.1416;
  constexpr double kStopAtS = 14.5, kRestByS = 17.5;
  Vec3 p_cruise0 = Vec3::Zero(), p_cruise1 = Vec3::Zero(), p_stop = Vec3::Zero(), p_rest = Vec3::Zero();
  double yaw_turn0 = 0.0, yaw_turn1 = 0.0, rest_speed = 0.0;
  bool body_touched = false;
  auto at = [&](double t_mark) { return std::abs(sim.time_s() - t_mark) < 0.5e-3; };
  while (!sim.Done()) {
    sim.Tick();
    const hal::GroundTruth& truth = *sim.robot_const().ground_truth();
    body_touched |= truth.body_contact;
    const double yaw = YawOf(truth.q_WB.toRotationMatrix());
    if (at(kCruiseFromS)) p_cruise0 = truth.p_WB_m;
    if (at(kCruiseToS)) p_cruise1 = truth.p_WB_m;
    if (at(kTurnFromS)) yaw_turn0 = yaw;
    if (at(kTurnEndS)) yaw_turn1 = yaw;
    if (at(kStopAtS)) p_stop = truth.p_WB_m;
    if (at(kRestByS)) {
      p_rest = truth.p_WB_m;
      rest_speed = truth.v_WB_mps.head<2>().norm();
    }
  }
  const double speed = (p_cruise1 - p_cruise0).head<2>().norm() / (kCruiseToS - kCruiseFromS);
  const double turn = std::atan2(std::sin(yaw_turn1 - yaw_turn0), std::cos(yaw_turn1 - yaw_turn0));
  const double stop = (p_rest - p_stop).head<2>().norm();
  const RunMetrics m = sim.metrics();
  std::printf("caster_roll: mean speed %.3f m/s over [%.1f, %.1f] s, turn %.1f deg, stop %.2f m, fell %d, "
              "final height %.3f m, whole-run cost of transport %.3f\n",
              speed, kCruiseFromS, kCruiseToS, turn * 180.0 / kPi, stop, m.fell ? 1 : 0, m.final_base_height_m,
              m.cost_of_transport);
  EXPECT_GE(speed, 2.1);
  EXPECT_NEAR(turn, 0.5 * kPi, 10.0 * kPi / 180.0);
  EXPECT_LE(stop, 2.0);
  EXPECT_LT(rest_speed, 0.05);
  EXPECT_FALSE(body_touched);
  EXPECT_FALSE(m.fell) << m.fall_reason;
  const ModeMachine& machine = sim.stack().machine();
  ASSERT_EQ(machine.transitions_size(), 2);
  EXPECT_TRUE(machine.transitions()[0].ok) << machine.transitions()[0].reason;
  EXPECT_EQ(machine.transitions()[0].to, MachineState::kCaster);
  EXPECT_TRUE(machine.transitions()[1].ok) << machine.transitions()[1].reason;
  EXPECT_EQ(machine.transitions()[1].to, MachineState::kOmni);
  EXPECT_EQ(machine.state(), MachineState::kOmni);
  EXPECT_NEAR(m.final_base_height_m, sim.params().mode_pose(ModePoseId::kOmni).base_height_m, 0.03);
}

}  // namespace
}  // namespace alphred

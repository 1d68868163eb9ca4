// Faults in lockstep (issue 14 item 5, runtime/faults.h), each on the MPC trot of
// scenarios/mpc_trot.yaml on the EKF, each printing its figure:
//   estimator killed mid-trot  -> the HAL damps within 20 ms of the heartbeat timeout, then a
//                                 safe sit; no runaway, no non-finite command reaches the motors;
//   controller stalled 200 ms  -> the same;
//   MPC killed                 -> the same (its requests go unanswered);
//   planner killed (zmp_qp)    -> the plan's safe stop, the HAL untouched;
//   NaN into the command       -> rejected, counted, tripped;
//   sensor delay 20 ms / 100 ms -> the trot holds at 20 ms; at 100 ms it holds or ends in a
//                                 controlled stop (no fall).
// References: the loop's last output time (the estimate's stamp, the joint command's), the
// documented timeouts, the robot model's sit pose and caster height, MuJoCo's ground truth
// (fault_test_util.h). The same faults on the loops as processes: fault_process_test.cc.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "fault_test_util.h"

namespace alphred {
namespace {

using namespace fault_test;

TEST(FaultInjection, EstimatorKilledMidTrotDampsThenSits) {
  Scenario s = Trot(7.0, {ProcessFault(FaultType::kKill, FaultProcess::kEstimator, kFaultT)});
  Simulation sim(s);
  const Outcome o = RunFaulty(sim);
  const SafetyLayer& layer = *sim.safety_layer();
  // The estimator's last output is its last estimate's stamp: the timeout runs from there.
  double timeout_at = 0.0;
  ASSERT_NO_FATAL_FAILURE(ExpectDampedAfterTimeout(layer, o, &timeout_at));
  std::printf("estimator killed at %.3f s (last estimate %.4f s, timeout %.0f ms): trip at %.3f s, damping %.1f ms after "
              "the timeout; max body speed after %.3f m/s, travel %.3f m\n",
              kFaultT, o.estimate_stamp_s, 1e3 * layer.config().estimator_timeout_s, layer.trip(0).t_s,
              1e3 * std::max(0.0, o.first_damping_s - timeout_at), o.max_speed_after_mps, o.travel_after_m);
  ExpectSat(sim);
}

TEST(FaultInjection, ControllerStalled200msDampsThenSits) {
  Scenario s = Trot(7.0, {ProcessFault(FaultType::kStall, FaultProcess::kController, kFaultT, 0.2)});
  Simulation sim(s);
  double last_command_s = -1;   // the controller's last output before the stall
  const SafetyLayer& layer = *sim.safety_layer();
  Outcome o;
  while (!sim.Done()) {
    const double t = sim.time_s();
    sim.Tick();
    if (t < kFaultT) last_command_s = t;   // it runs every tick (1 kHz) until the stall
    o.all_finite = o.all_finite && Finite(layer.last_passed());
    if (o.first_damping_s < 0 && layer.damping()) o.first_damping_s = t;
    if (t >= kFaultT) o.max_speed_after_mps = std::max(o.max_speed_after_mps, sim.robot_const().ground_truth()->v_WB_mps.head<2>().norm());
  }
  ASSERT_GE(layer.trips(), 1u);
  EXPECT_EQ(layer.trip(0).kind, HalTripKind::kControllerHeartbeat);
  const double timeout_at = last_command_s + layer.config().controller_timeout_s;
  EXPECT_GT(layer.trip(0).t_s, timeout_at - 1e-9);
  EXPECT_LE(layer.trip(0).t_s, timeout_at + kTickS + 1e-9);
  EXPECT_LE(o.first_damping_s - timeout_at, kMaxDampingLagS);
  EXPECT_TRUE(o.all_finite);
  EXPECT_LT(o.max_speed_after_mps, kRunawaySpeedMps);
  // The controller is back after 200 ms; the latch holds (until reset).
  EXPECT_GT(sim.stack().heartbeats().controller, 0u);
  std::printf("controller stalled %.3f..%.3f s: trip at %.3f s, damping %.1f ms after the %.0f ms timeout; max body speed "
              "after %.3f m/s; the controller resumed and the latch held\n",
              kFaultT, kFaultT + 0.2, layer.trip(0).t_s, 1e3 * std::max(0.0, o.first_damping_s - timeout_at),
              1e3 * layer.config().controller_timeout_s, o.max_speed_after_mps);
  ExpectSat(sim);
}

TEST(FaultInjection, MpcKilledDampsThenSits) {
  Scenario s = Trot(7.0, {ProcessFault(FaultType::kKill, FaultProcess::kMpc, kFaultT)});
  Simulation sim(s);
  const Outcome o = RunFaulty(sim);
  const SafetyLayer& layer = *sim.safety_layer();
  ASSERT_GE(layer.trips(), 1u);
  EXPECT_EQ(layer.trip(0).kind, HalTripKind::kMpcHeartbeat);
  // The first request the dead MPC leaves unanswered is the first posted from kFaultT on.
  EXPECT_GT(layer.trip(0).t_s, kFaultT + layer.config().mpc_timeout_s - 1e-9);
  EXPECT_LE(layer.trip(0).t_s, kFaultT + layer.config().mpc_timeout_s + 1.0 / s.mpc.rate_hz + kTickS + 1e-9);
  EXPECT_TRUE(o.all_finite);
  EXPECT_LT(o.max_speed_after_mps, kRunawaySpeedMps);
  std::printf("MPC killed at %.3f s: trip at %.3f s (timeout %.0f ms), max body speed after %.3f m/s\n", kFaultT,
              layer.trip(0).t_s, 1e3 * layer.config().mpc_timeout_s, o.max_speed_after_mps);
  ExpectSat(sim);
}

TEST(FaultInjection, PlannerKilledEndsInThePlansSafeStop) {
  Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/zmp_cinder_block.yaml");
  s.terrain.clear();   // flat: the stop is the plan's, not the block's
  s.camera = hal::DepthCameraConfig{};
  s.duration_s = 7.0;
  s.faults = {ProcessFault(FaultType::kKill, FaultProcess::kPlanner, kFaultT)};
  Simulation sim(s);
  const Outcome o = RunFaulty(sim);
  ASSERT_NE(sim.planning(), nullptr);
  const double v_end = ExpectPlansSafeStop(sim, kFaultT, o);
  std::printf("planner killed at %.3f s: %zu plans before it, the last one's safe stop: body speed %.4f m/s at %.1f s, "
              "travel after the kill %.3f m, no HAL trip\n",
              kFaultT, sim.plan_records().size(), v_end, sim.time_s(), o.travel_after_m);
}

TEST(FaultInjection, NanIntoTheCommandIsRejectedAndCounted) {
  Scenario s = Trot(7.0, {StreamFault(FaultType::kNan, FaultStream::kCommand, kFaultT, 0.0)});
  Simulation sim(s);
  const Outcome o = RunFaulty(sim);
  const SafetyLayer& layer = *sim.safety_layer();
  EXPECT_TRUE(o.all_finite) << "the NaN command never reaches the motors";
  ASSERT_GE(layer.trips(), 1u);
  EXPECT_EQ(layer.trip(0).kind, HalTripKind::kNonFiniteCommand);
  EXPECT_NEAR(layer.trip(0).t_s, kFaultT, kTickS + 1e-9);
  EXPECT_EQ(layer.rejected_commands() - sim.robot_const().rejected_commands(), 1);
  std::printf("NaN command at %.3f s: rejected (%d), trip '%s' at %.3f s, the motors never saw it\n", kFaultT,
              layer.rejected_commands() - sim.robot_const().rejected_commands(), ToString(layer.trip(0).kind),
              layer.trip(0).t_s);
  ExpectSat(sim);
}

// The delay line: the estimator's frame is the HAL's of delay_s ago, to the tick. 20 ms as the
// plain key from the start (sensors.latency_s, issue 16's sweep) and as a fault mid-trot.
TEST(FaultInjection, SensorDelayHoldsAt20ms) {
  for (const bool as_fault : {false, true}) {
    Scenario s = Trot(6.0);
    if (as_fault) s.faults = {StreamFault(FaultType::kDelay, FaultStream::kSensors, kFaultT, kForever, 0.02)};
    else s.sensors.latency_s = 0.02;
    Simulation sim(s);
    bool lag_ok = true;
    while (!sim.Done()) {
      sim.Tick();
      const double lag = sim.robot_const().sensors().t_s - sim.stack().estimator_sensors().t_s;
      if (sim.time_s() > (as_fault ? kFaultT : 0.0) + 0.1) lag_ok = lag_ok && std::abs(lag - 0.02) < 1e-9;
    }
    EXPECT_TRUE(lag_ok);
    const RunMetrics m = sim.metrics();
    EXPECT_FALSE(m.fell);
    EXPECT_EQ(sim.safety_layer() != nullptr, as_fault) << "a latency alone is no fault";
    if (as_fault) {
      EXPECT_EQ(sim.safety_layer()->trips(), 0u) << ToString(sim.safety_layer()->trip(0).kind);
    }
    EXPECT_LT(m.velocity_tracking_rmse_mps, 0.1);
    std::printf("sensor delay 20 ms (%s): no fall, no trip, velocity RMSE %.3f m/s, max |roll| %.3f, |pitch| %.3f rad, "
                "%.2f m\n",
                as_fault ? "fault from 3 s" : "sensors.latency_s", m.velocity_tracking_rmse_mps, m.max_abs_roll_rad,
                m.max_abs_pitch_rad, m.distance_m);
  }
}

TEST(FaultInjection, SensorDelay100msHoldsOrStopsInControl) {
  Scenario s = Trot(8.0, {StreamFault(FaultType::kDelay, FaultStream::kSensors, kFaultT, kForever, 0.1)});
  Simulation sim(s);
  const Outcome o = RunFaulty(sim);
  const RunMetrics m = sim.metrics();
  const SafetyLayer& layer = *sim.safety_layer();
  EXPECT_FALSE(m.fell) << m.fall_reason;
  EXPECT_TRUE(o.all_finite);
  EXPECT_LT(o.max_speed_after_mps, kRunawaySpeedMps);
  if (layer.trips() == 0) {
    std::printf("sensor delay 100 ms from 3 s: the trot holds (velocity RMSE %.3f m/s, max |roll| %.3f rad, %.2f m)\n",
                m.velocity_tracking_rmse_mps, m.max_abs_roll_rad, m.distance_m);
  } else {
    std::printf("sensor delay 100 ms from 3 s: a controlled stop, trip '%s' at %.3f s, max body speed after %.3f m/s\n",
                ToString(layer.trip(0).kind), layer.trip(0).t_s, o.max_speed_after_mps);
    ExpectSat(sim);
  }
}

}  // namespace
}  // namespace alphred

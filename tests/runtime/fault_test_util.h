// What the fault tests share (fault_injection_test.cc in one process, fault_process_test.cc
// with the loops as processes): the MPC trot of scenarios/mpc_trot.yaml with a fault list,
// a run that records what reached the motors tick by tick, and the safe sit's end state.
// References: the documented timeouts, the robot model's sit pose and caster height,
// MuJoCo's ground truth.
#pragma once

#include <sys/types.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "runtime/safe_sit.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred::fault_test {

inline constexpr double kFaultT = 3.0;
inline constexpr double kTickS = 0.001;
inline constexpr double kMaxDampingLagS = 0.020;    // the acceptance: damping within 20 ms of the timeout
inline constexpr double kRunawaySpeedMps = 0.8;     // twice the trot's 0.4 m/s: faster is a runaway
inline constexpr double kSitHeightTolM = 0.02;      // the body on its casters
inline constexpr double kSitJointTolRad = 0.1;
inline constexpr double kForever = std::numeric_limits<double>::infinity();

// scenarios/mpc_trot.yaml for duration_s with `faults`; processes: runtime: {processes: true}.
inline Scenario Trot(double duration_s, std::vector<Fault> faults = {}, bool processes = false) {
  Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/mpc_trot.yaml");
  s.duration_s = duration_s;
  s.faults = std::move(faults);
  s.runtime.processes = processes;
  return s;
}

// A kill or stall of a loop (kill: duration_s stays infinite).
inline Fault ProcessFault(FaultType type, FaultProcess p, double t_s, double duration_s = kForever) {
  Fault f;
  f.t_s = t_s;
  f.type = type;
  f.process = p;
  f.duration_s = duration_s;
  return f;
}

// A delay, drop or NaN of a stream.
inline Fault StreamFault(FaultType type, FaultStream stream, double t_s, double duration_s = kForever,
                         double delay_s = 0.0) {
  Fault f;
  f.t_s = t_s;
  f.type = type;
  f.stream = stream;
  f.duration_s = duration_s;
  f.delay_s = delay_s;
  return f;
}

inline bool Finite(const hal::JointCommand& c) {
  return c.tau_ff_nm.allFinite() && c.q_des_rad.allFinite() && c.qd_des_radps.allFinite() &&
         c.kp_nm_per_rad.allFinite() && c.kd_nms_per_rad.allFinite();
}

// What a faulty run did, tick by tick.
struct Outcome {
  double first_damping_s = -1;        // the first tick the motors got the damping command
  double max_speed_after_mps = 0;     // ground-truth horizontal body speed after the fault
  double travel_after_m = 0;          // ground-truth horizontal travel from the fault to the end
  bool all_finite = true;             // every command passed to the motors
  double estimate_stamp_s = -1;       // the last estimate's stamp at the end
};

// Runs `sim` to the end; each_tick(t) after each tick of simulated time t (may be empty).
inline Outcome RunFaulty(Simulation& sim, const std::function<void(double)>& each_tick = {}) {
  Outcome o;
  const SafetyLayer* layer = sim.safety_layer();
  EXPECT_NE(layer, nullptr) << "faults: builds the HAL-side safety layer";
  Vec3 p_fault = Vec3::Zero();
  while (!sim.Done()) {
    const double t = sim.time_s();
    sim.Tick();
    if (each_tick) each_tick(t);
    if (!layer) continue;
    o.all_finite = o.all_finite && Finite(layer->last_passed());
    const hal::JointCommand& c = layer->last_passed();
    if (o.first_damping_s < 0 && layer->damping() && c.mode == hal::CommandMode::kPositionPd && c.kp_nm_per_rad.isZero())
      o.first_damping_s = t;
    const hal::GroundTruth& g = *sim.robot_const().ground_truth();
    if (t < kFaultT) p_fault = g.p_WB_m;
    else o.max_speed_after_mps = std::max(o.max_speed_after_mps, g.v_WB_mps.head<2>().norm());
  }
  o.travel_after_m = (sim.robot_const().ground_truth()->p_WB_m - p_fault).head<2>().norm();
  o.estimate_stamp_s = sim.stack().estimate().t_s;
  return o;
}

// After the estimator stopped (killed in one process or as a process): the HAL tripped on its
// heartbeat within a tick of the timeout, counted from the last estimate's stamp; the
// damping command reached the motors within kMaxDampingLagS of it; every command was
// finite; no runaway. Returns the timeout's time through *timeout_at_s. Call it inside
// ASSERT_NO_FATAL_FAILURE: it stops at a missing trip or missing damping.
inline void ExpectDampedAfterTimeout(const SafetyLayer& layer, const Outcome& o, double* timeout_at_s) {
  ASSERT_GE(layer.trips(), 1u);
  EXPECT_EQ(layer.trip(0).kind, HalTripKind::kEstimatorHeartbeat);
  const double timeout_at = o.estimate_stamp_s + layer.config().estimator_timeout_s;
  *timeout_at_s = timeout_at;
  EXPECT_LT(o.estimate_stamp_s, kFaultT);
  EXPECT_GT(layer.trip(0).t_s, timeout_at - 1e-9);
  EXPECT_LE(layer.trip(0).t_s, timeout_at + kTickS + 1e-9);
  ASSERT_GE(o.first_damping_s, 0.0);
  EXPECT_LE(o.first_damping_s - timeout_at, kMaxDampingLagS);
  EXPECT_TRUE(o.all_finite);
  EXPECT_LT(o.max_speed_after_mps, kRunawaySpeedMps);
}

// A stall of a process for stall_s from kFaultT, as the kernel showed it (/proc/PID/stat's state
// letter: 'T' stopped) in the stall and after.
struct StallSeen {
  char in_stall = '?', after = '?';
  double last_output_before_s = -1;   // the loop's last output before the stall
};

// The figure of a stalled process's trip (docs/runtime.md "Measured"): the stall as the kernel
// showed it, the loop's last output (`last_output`: "last estimate", "last cycle"), the trip
// against the same run in one process, the damping's lag after the heartbeat's timeout (from
// timeout_at_s), the body's speed and travel after, then `then` (what happened after the stall).
inline void PrintFaultFigure(const char* process, pid_t pid, double stall_s, const StallSeen& seen,
                             const char* last_output, const SafetyLayer& layer, double single_process_trip_s,
                             double timeout_s, double timeout_at_s, const Outcome& o, const std::string& then) {
  std::printf("%s process (pid %d) stopped %.3f..%.3f s (state '%c' in the stall, '%c' after): %s %.4f s, trip '%s' at "
              "%.3f s (one process: %.3f s), damping %.1f ms after the %.0f ms timeout; max body speed after %.3f m/s, "
              "travel %.3f m; every command finite: %s; %s\n",
              process, static_cast<int>(pid), kFaultT, kFaultT + stall_s, seen.in_stall, seen.after, last_output,
              seen.last_output_before_s, ToString(layer.trip(0).kind), layer.trip(0).t_s, single_process_trip_s,
              1e3 * std::max(0.0, o.first_damping_s - timeout_at_s), 1e3 * timeout_s, o.max_speed_after_mps,
              o.travel_after_m, o.all_finite ? "yes" : "NO", then.c_str());
}

// After the planner stopped at kill_s (killed in one process or as a process): every plan was
// made before the kill, the robot came to rest at the last plan's end (the plan's safe stop,
// D 3.4.3.2: ground-truth horizontal speed under 0.05 m/s), with no fall, no HAL trip and
// every command finite. min_plans: the plans the run must hold. Returns the final speed.
inline constexpr double kPlanStopSpeedMps = 0.05;
inline double ExpectPlansSafeStop(const Simulation& sim, double kill_s, const Outcome& o, std::size_t min_plans = 1) {
  EXPECT_NE(sim.planning(), nullptr);
  EXPECT_GE(sim.plan_records().size(), min_plans);
  for (const PlanRecord& r : sim.plan_records()) EXPECT_LT(r.t_request_s, kill_s);
  const double v_end = sim.robot_const().ground_truth()->v_WB_mps.head<2>().norm();
  EXPECT_LT(v_end, kPlanStopSpeedMps);
  EXPECT_FALSE(sim.metrics().fell) << sim.metrics().fall_reason;
  EXPECT_EQ(sim.safety_layer()->trips(), 0u) << "the plan's stop needs no HAL trip";
  EXPECT_TRUE(o.all_finite);
  return v_end;
}

// The safe sit's end state: held, the body on its casters, the joints at the sit pose.
inline void ExpectSat(const Simulation& sim) {
  const SafetyLayer& layer = *sim.safety_layer();
  EXPECT_EQ(layer.state(), HalSafetyState::kSat);
  const double caster_h = sim.params().mode_pose(ModePoseId::kCaster).base_height_m;
  const double h = sim.robot_const().ground_truth()->p_WB_m.z();
  EXPECT_NEAR(h, caster_h, kSitHeightTolM);
  const JointVector err = sim.robot_const().sensors().q_rad - SitPoseJoints(sim.params());
  EXPECT_LT(err.cwiseAbs().maxCoeff(), kSitJointTolRad);
  EXPECT_FALSE(sim.metrics().fell) << sim.metrics().fall_reason;
  std::printf("  safe sit from %.3f s, held: base %.3f m (caster pose %.3f m), joints within %.3f rad of the sit pose\n",
              layer.sit_start_s(), h, caster_h, err.cwiseAbs().maxCoeff());
}

}  // namespace alphred::fault_test

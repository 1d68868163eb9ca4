// Faults on the loops as processes (issue 14 items 2 and 4, `runtime: {processes: true}`):
// the state estimator and the MPC each run in their own process and publish their heartbeat
// in shared memory; a `kill` is a real SIGKILL, a `stall` a real SIGSTOP then SIGCONT. On the
// MPC trot (scenarios/mpc_trot.yaml, EKF), each printing its figure:
//   estimator process SIGKILLed mid-trot -> the pid is gone; the HAL damps within 20 ms of the
//                                           heartbeat timeout, then a safe sit; no runaway, no
//                                           non-finite command reaches the motors;
//   estimator process stopped 200 ms    -> the kernel reports it stopped ('T') in the stall and
//                                           running after; the same trip, its beat back after;
//   MPC process stopped 200 ms          -> the same, on the MPC's heartbeat;
//   controller process stopped 200 ms   -> the same, on the controller's heartbeat (20 ms);
//   controller process SIGKILLed        -> the pid is gone; the same trip;
//   controller process SIGKILLed in the tripod press (tripod_press.yaml, a scenario with
//                                           tasks) -> the same trip; the HAL keeps the
//                                           record the child last sent, as one process;
//   planner process SIGKILLed (zmp_qp)  -> the pid is gone; no plan after it; the robot runs
//                                           the last plan to its end at rest (its safe stop,
//                                           D 3.4.3.2): no fall, no HAL trip, finite commands,
//                                           the single-process run's log byte for byte.
// References: the kernel's process state (/proc/PID/stat), the documented timeouts, and the
// same fault in one process (fault_injection_test.cc): the lockstep run over processes must
// trip at the same tick.
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <fstream>
#include <memory>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "../testing/shm_names.h"
#include "fault_test_util.h"

namespace alphred {
namespace {

using namespace fault_test;

// The state letter of /proc/PID/stat ('R', 'S', 'T' stopped, ...), '?' if there is none.
char ProcessState(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(f, line)) return '?';
  const std::size_t close = line.rfind(')');   // the name may hold spaces
  return close == std::string::npos || close + 2 >= line.size() ? '?' : line[close + 2];
}

// The first trip of the same scenario in one process (the reference for the tick).
HalTrip SingleProcessTrip(Scenario s) {
  s.runtime.processes = false;
  Simulation sim(s);
  while (!sim.Done()) sim.Tick();
  EXPECT_GE(sim.safety_layer()->trips(), 1u);
  return sim.safety_layer()->trips() ? sim.safety_layer()->trip(0) : HalTrip{};
}

// The shared-memory names of this test process's runs (their children's topics).
std::set<std::string> SharedMemoryNamesOfOurPid() { return testing::SharedMemoryNamesOf(getpid()); }

// Names of our pid that were there before this process made any: left by an earlier process
// that had the same pid (pids are reused), not by this test's children.
const std::set<std::string> kNamesAtStart = SharedMemoryNamesOfOurPid();

int OurSharedMemoryNames() {
  int n = 0;
  for (const std::string& name : SharedMemoryNamesOfOurPid()) n += kNamesAtStart.count(name) == 0;
  return n;
}

TEST(FaultProcess, EstimatorProcessSigkilledDampsThenSits) {
  const Scenario s = Trot(7.0, {ProcessFault(FaultType::kKill, FaultProcess::kEstimator, kFaultT)}, true);
  auto owned = std::make_unique<Simulation>(s);
  Simulation& sim = *owned;
  ASSERT_NE(sim.process_estimator(), nullptr);
  const pid_t pid = sim.process_estimator()->process().pid();
  ASSERT_GT(pid, 0);
  EXPECT_NE(ProcessState(pid), '?');
  const Outcome o = RunFaulty(sim);
  EXPECT_EQ(sim.process_estimator()->process().killed_pid(), pid);
  EXPECT_NEAR(sim.process_estimator()->process().killed_s(), kFaultT, kTickS + 1e-9);
  errno = 0;
  EXPECT_EQ(kill(pid, 0), -1);   // SIGKILLed and reaped: no such process
  EXPECT_EQ(errno, ESRCH);
  const SafetyLayer& layer = *sim.safety_layer();
  // The process's last beat went with its last estimate: the timeout runs from its stamp.
  double timeout_at = 0.0;
  ASSERT_NO_FATAL_FAILURE(ExpectDampedAfterTimeout(layer, o, &timeout_at));
  const HalTrip single = SingleProcessTrip(s);
  EXPECT_EQ(single.kind, layer.trip(0).kind);
  EXPECT_EQ(single.t_s, layer.trip(0).t_s) << "lockstep over processes trips at the single-process tick";
  std::printf("estimator process (pid %d) SIGKILLed at %.3f s, gone; last estimate %.4f s, trip '%s' at %.3f s (one "
              "process: %.3f s), damping %.1f ms after the %.0f ms timeout; max body speed after %.3f m/s, travel "
              "%.3f m; every command finite\n",
              static_cast<int>(pid), kFaultT, o.estimate_stamp_s, ToString(layer.trip(0).kind), layer.trip(0).t_s,
              single.t_s, 1e3 * std::max(0.0, o.first_damping_s - timeout_at),
              1e3 * layer.config().estimator_timeout_s, o.max_speed_after_mps, o.travel_after_m);
  ExpectSat(sim);
  owned.reset();
  EXPECT_EQ(OurSharedMemoryNames(), 0) << "the killed child's topics are removed with the run";
}

// A stall of `process` for 200 ms from kFaultT: SIGSTOP seen by the kernel, SIGCONT after.
StallSeen RunStalled(Simulation& sim, pid_t pid, Outcome* o, const std::function<double()>& last_output_s) {
  StallSeen seen;
  *o = RunFaulty(sim, [&](double t) {
    if (t < kFaultT) seen.last_output_before_s = last_output_s();
    if (std::abs(t - (kFaultT + 0.1)) < 0.5 * kTickS) seen.in_stall = ProcessState(pid);
    if (std::abs(t - (kFaultT + 0.3)) < 0.5 * kTickS) seen.after = ProcessState(pid);
  });
  return seen;
}

TEST(FaultProcess, EstimatorProcessStopped200msDampsThenSits) {
  const Scenario s =
      Trot(7.0, {ProcessFault(FaultType::kStall, FaultProcess::kEstimator, kFaultT, 0.2)}, true);
  Simulation sim(s);
  ASSERT_NE(sim.process_estimator(), nullptr);
  const pid_t pid = sim.process_estimator()->process().pid();
  Outcome o;
  const StallSeen seen = RunStalled(sim, pid, &o, [&] { return sim.stack().estimate().t_s; });
  EXPECT_EQ(seen.in_stall, 'T') << "SIGSTOP: the kernel has it stopped";
  EXPECT_NE(seen.after, 'T') << "SIGCONT after the stall";
  EXPECT_NE(seen.after, '?');
  EXPECT_GT(o.estimate_stamp_s, kFaultT + 0.2) << "it estimates again after the stall";
  const SafetyLayer& layer = *sim.safety_layer();
  ASSERT_GE(layer.trips(), 1u);
  EXPECT_EQ(layer.trip(0).kind, HalTripKind::kEstimatorHeartbeat);
  const double timeout_at = seen.last_output_before_s + layer.config().estimator_timeout_s;
  EXPECT_GT(layer.trip(0).t_s, timeout_at - 1e-9);
  EXPECT_LE(layer.trip(0).t_s, timeout_at + kTickS + 1e-9);
  EXPECT_LE(o.first_damping_s - timeout_at, kMaxDampingLagS);
  EXPECT_TRUE(o.all_finite);
  EXPECT_LT(o.max_speed_after_mps, kRunawaySpeedMps);
  const HalTrip single = SingleProcessTrip(s);
  EXPECT_EQ(single.t_s, layer.trip(0).t_s);
  char then[96];
  std::snprintf(then, sizeof(then), "it estimated again (last %.3f s) and the latch held", o.estimate_stamp_s);
  PrintFaultFigure("estimator", pid, 0.2, seen, "last estimate", layer, single.t_s, layer.config().estimator_timeout_s,
                   timeout_at, o, then);
  ExpectSat(sim);
}

TEST(FaultProcess, MpcProcessStopped200msDampsThenSits) {
  const Scenario s = Trot(7.0, {ProcessFault(FaultType::kStall, FaultProcess::kMpc, kFaultT, 0.2)}, true);
  Simulation sim(s);
  ASSERT_NE(sim.process_mpc(), nullptr);
  const pid_t pid = sim.process_mpc()->process().pid();
  Outcome o;
  const StallSeen seen = RunStalled(sim, pid, &o, [] { return 0.0; });
  EXPECT_EQ(seen.in_stall, 'T');
  EXPECT_NE(seen.after, 'T');
  EXPECT_NE(seen.after, '?');
  const SafetyLayer& layer = *sim.safety_layer();
  ASSERT_GE(layer.trips(), 1u);
  EXPECT_EQ(layer.trip(0).kind, HalTripKind::kMpcHeartbeat);
  // The first request left unanswered is the first posted from kFaultT on (one MPC period).
  const double timeout_at = kFaultT + layer.config().mpc_timeout_s;
  EXPECT_GT(layer.trip(0).t_s, timeout_at - 1e-9);
  EXPECT_LE(layer.trip(0).t_s, timeout_at + 1.0 / s.mpc.rate_hz + kTickS + 1e-9);
  EXPECT_LE(o.first_damping_s - timeout_at, kMaxDampingLagS);
  EXPECT_TRUE(o.all_finite);
  EXPECT_LT(o.max_speed_after_mps, kRunawaySpeedMps);
  const HalTrip single = SingleProcessTrip(s);
  EXPECT_EQ(single.t_s, layer.trip(0).t_s);
  std::printf("MPC process (pid %d) stopped %.3f..%.3f s (state '%c' in the stall, '%c' after): trip '%s' at %.3f s "
              "(one process: %.3f s, timeout %.0f ms), damping %.1f ms after it; max body speed after %.3f m/s\n",
              static_cast<int>(pid), kFaultT, kFaultT + 0.2, seen.in_stall, seen.after, ToString(layer.trip(0).kind),
              layer.trip(0).t_s, single.t_s, 1e3 * layer.config().mpc_timeout_s,
              1e3 * std::max(0.0, o.first_damping_s - timeout_at), o.max_speed_after_mps);
  ExpectSat(sim);
}

// The controller's last cycle before the stall, from its heartbeat: the stack's count changes
// only when the controller's process has published a cycle.
struct ControllerBeatWatch {
  std::uint64_t last_count = 0;
  double last_change_s = -1;
};

TEST(FaultProcess, ControllerProcessStopped200msDampsThenSits) {
  const Scenario s =
      Trot(7.0, {ProcessFault(FaultType::kStall, FaultProcess::kController, kFaultT, 0.2)}, true);
  Simulation sim(s);
  ASSERT_NE(sim.process_controller(), nullptr) << "the MPC trot fits the controller's process";
  ASSERT_NE(sim.process_mpc(), nullptr);
  const pid_t pid = sim.process_controller()->process().pid();
  ASSERT_GT(pid, 0);
  ControllerBeatWatch watch;
  watch.last_count = sim.stack().heartbeats().controller;
  Outcome o;
  const StallSeen seen = RunStalled(sim, pid, &o, [&] {
    if (sim.stack().heartbeats().controller != watch.last_count) {
      watch.last_count = sim.stack().heartbeats().controller;
      watch.last_change_s = sim.time_s() - kTickS;   // the tick just run
    }
    return watch.last_change_s;
  });
  EXPECT_EQ(seen.in_stall, 'T') << "SIGSTOP: the kernel has it stopped";
  EXPECT_NE(seen.after, 'T') << "SIGCONT after the stall";
  EXPECT_NE(seen.after, '?');
  EXPECT_GT(sim.stack().heartbeats().controller, watch.last_count) << "it runs cycles again after the stall";
  const SafetyLayer& layer = *sim.safety_layer();
  ASSERT_GE(layer.trips(), 1u);
  EXPECT_EQ(layer.trip(0).kind, HalTripKind::kControllerHeartbeat);
  ASSERT_GE(seen.last_output_before_s, 0.0);
  const double timeout_at = seen.last_output_before_s + layer.config().controller_timeout_s;
  EXPECT_GT(layer.trip(0).t_s, timeout_at - 1e-9);
  EXPECT_LE(layer.trip(0).t_s, timeout_at + kTickS + 1e-9);
  ASSERT_GE(o.first_damping_s, 0.0);
  EXPECT_LE(o.first_damping_s - timeout_at, kMaxDampingLagS);
  EXPECT_TRUE(o.all_finite);
  EXPECT_LT(o.max_speed_after_mps, kRunawaySpeedMps);
  const HalTrip single = SingleProcessTrip(s);
  EXPECT_EQ(single.kind, layer.trip(0).kind);
  EXPECT_EQ(single.t_s, layer.trip(0).t_s) << "lockstep over processes trips at the single-process tick";
  PrintFaultFigure("controller", pid, 0.2, seen, "last cycle", layer, single.t_s, layer.config().controller_timeout_s,
                   timeout_at, o, "it ran again after and the latch held");
  ExpectSat(sim);
}

TEST(FaultProcess, ControllerProcessSigkilledDampsThenSits) {
  const Scenario s = Trot(7.0, {ProcessFault(FaultType::kKill, FaultProcess::kController, kFaultT)}, true);
  auto owned = std::make_unique<Simulation>(s);
  Simulation& sim = *owned;
  ASSERT_NE(sim.process_controller(), nullptr);
  const pid_t pid = sim.process_controller()->process().pid();
  ASSERT_GT(pid, 0);
  const Outcome o = RunFaulty(sim);
  EXPECT_EQ(sim.process_controller()->process().killed_pid(), pid);
  errno = 0;
  EXPECT_EQ(kill(pid, 0), -1);   // SIGKILLed and reaped: no such process
  EXPECT_EQ(errno, ESRCH);
  const SafetyLayer& layer = *sim.safety_layer();
  ASSERT_GE(layer.trips(), 1u);
  EXPECT_EQ(layer.trip(0).kind, HalTripKind::kControllerHeartbeat);
  // The last cycle ran in the tick before the kill (1 kHz limb control): the timeout runs from it.
  const double timeout_at = kFaultT - kTickS + layer.config().controller_timeout_s;
  EXPECT_GT(layer.trip(0).t_s, timeout_at - 1e-9);
  EXPECT_LE(layer.trip(0).t_s, timeout_at + kTickS + 1e-9);
  EXPECT_LE(o.first_damping_s - timeout_at, kMaxDampingLagS);
  EXPECT_TRUE(o.all_finite);
  EXPECT_LT(o.max_speed_after_mps, kRunawaySpeedMps);
  const HalTrip single = SingleProcessTrip(s);
  EXPECT_EQ(single.t_s, layer.trip(0).t_s);
  std::printf("controller process (pid %d) SIGKILLed at %.3f s, gone; trip '%s' at %.3f s (one process: %.3f s), "
              "damping %.1f ms after the timeout; max body speed after %.3f m/s; every command finite\n",
              static_cast<int>(pid), kFaultT, ToString(layer.trip(0).kind), layer.trip(0).t_s, single.t_s,
              1e3 * std::max(0.0, o.first_damping_s - timeout_at), o.max_speed_after_mps);
  ExpectSat(sim);
  owned.reset();
  EXPECT_EQ(OurSharedMemoryNames(), 0) << "the killed child's topics are removed with the run";
}

TEST(FaultProcess, PlannerProcessSigkilledEndsInThePlansSafeStop) {
  // planner: zmp_qp (zmp_cinder_block.yaml) on flat ground, its camera on (depth frames cross
  // to the planner's process): plans every 0.6 s from 0.3 s, the planner's process SIGKILLed
  // mid-trot. Reference: the same fault in one process (fault_injection_test.cc's
  // PlannerKilledEndsInThePlansSafeStop), which the run over processes must repeat exactly.
  Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/zmp_cinder_block.yaml");
  s.terrain.clear();   // flat: the stop is the plan's, not the block's
  s.duration_s = 7.0;
  s.faults = {ProcessFault(FaultType::kKill, FaultProcess::kPlanner, kFaultT)};
  s.runtime.processes = true;
  auto owned = std::make_unique<Simulation>(s);
  Simulation& sim = *owned;
  ASSERT_NE(sim.process_planner(), nullptr);
  const pid_t pid = sim.process_planner()->process().pid();
  ASSERT_GT(pid, 0);
  const Outcome o = RunFaulty(sim);
  EXPECT_EQ(sim.process_planner()->process().killed_pid(), pid);
  errno = 0;
  EXPECT_EQ(kill(pid, 0), -1);   // SIGKILLed and reaped: no such process
  EXPECT_EQ(errno, ESRCH);
  // Every plan was made (in the planner's process: at least 3 crossed) before the kill; the
  // robot came to rest at the last plan's end, with no HAL trip.
  ASSERT_NE(sim.planning(), nullptr);
  const double v_end = ExpectPlansSafeStop(sim, kFaultT, o, 3);
  // The same run in one process: the same plans, the same robot at the end, to the bit.
  Scenario one = s;
  one.runtime.processes = false;
  Simulation single(one);
  while (!single.Done()) single.Tick();
  ASSERT_EQ(single.plan_records().size(), sim.plan_records().size());
  for (std::size_t i = 0; i < sim.plan_records().size(); ++i) {
    EXPECT_EQ(single.plan_records()[i].t_start_s, sim.plan_records()[i].t_start_s);
    EXPECT_STREQ(single.plan_records()[i].status, sim.plan_records()[i].status);
    EXPECT_EQ(single.plan_records()[i].map.size(), sim.plan_records()[i].map.size());
  }
  EXPECT_EQ(single.robot_const().ground_truth()->p_WB_m, sim.robot_const().ground_truth()->p_WB_m);
  EXPECT_EQ(single.time_s(), sim.time_s());
  std::printf("planner process (pid %d) SIGKILLed at %.3f s, gone; %zu plans before it (one process: %zu); the last "
              "one's safe stop: body speed %.4f m/s at %.1f s, travel after the kill %.3f m, no HAL trip, every "
              "command finite, final position as in one process\n",
              static_cast<int>(pid), kFaultT, sim.plan_records().size(), single.plan_records().size(), v_end,
              sim.time_s(), o.travel_after_m);
  owned.reset();
  EXPECT_EQ(OurSharedMemoryNames(), 0) << "the killed child's topics are removed with the run";
}

}  // namespace
}  // namespace alphred

namespace alphred {
namespace {

using namespace fault_test;

// A scenario with tasks (tripod_press.yaml) runs its controller in its own process too: killed
// mid-press (10.5 s; the press started after 9 s), the process is gone, the HAL trips on its
// heartbeat, every command stays finite, and the HAL's copy of the tripod keeps the press's
// record as the child last sent it: the reference is the same fault in one process, where the
// unit stops running at the same tick and its record stays as it was.
TEST(FaultProcess, ControllerProcessSigkilledMidTaskKeepsItsRecord) {
  constexpr double kKillT = 10.5;
  Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/tripod_press.yaml");
  s.duration_s = 11.5;
  s.faults = {ProcessFault(FaultType::kKill, FaultProcess::kController, kKillT)};
  auto run = [](Scenario sc, bool processes, TaskRecord* press, HalTrip* trip, bool* finite, pid_t* pid) {
    sc.runtime.processes = processes;
    Simulation sim(sc);
    ASSERT_NE(sim.safety_layer(), nullptr) << "faults: builds the HAL-side safety layer";
    *pid = processes && sim.process_controller() ? sim.process_controller()->process().pid() : -1;
    *finite = true;
    while (!sim.Done()) {
      sim.Tick();
      *finite = *finite && Finite(sim.safety_layer()->last_passed());
    }
    const ModeBehavior* tripod = sim.stack().machine().mode_behavior(LocomotionMode::kTripod);
    ASSERT_NE(tripod, nullptr);
    ASSERT_GE(tripod->task_count(), 1);
    *press = tripod->task(0);
    ASSERT_GE(sim.safety_layer()->trips(), 1u);
    *trip = sim.safety_layer()->trip(0);
    if (processes) {
      EXPECT_EQ(sim.process_controller()->process().killed_pid(), *pid);
      errno = 0;
      EXPECT_EQ(kill(*pid, 0), -1);   // SIGKILLed and reaped
      EXPECT_EQ(errno, ESRCH);
    }
  };
  TaskRecord over, single;
  HalTrip trip_over, trip_single;
  bool finite_over = false, finite_single = false;
  pid_t pid = -1, none = -1;
  run(s, true, &over, &trip_over, &finite_over, &pid);
  run(s, false, &single, &trip_single, &finite_single, &none);
  ASSERT_GT(pid, 0) << "the controller ran in its own process";
  EXPECT_EQ(trip_over.kind, HalTripKind::kControllerHeartbeat);
  EXPECT_EQ(trip_over.t_s, trip_single.t_s) << "lockstep over processes trips at the single-process tick";
  EXPECT_TRUE(finite_over);
  EXPECT_EQ(over.kind, TaskKind::kPress);
  EXPECT_GT(over.t_start_s, 9.0 - 1e-9);
  EXPECT_LT(over.t_start_s, kKillT);
  EXPECT_EQ(over.status, single.status);
  EXPECT_EQ(over.t_start_s, single.t_start_s);
  EXPECT_EQ(over.t_contact_s, single.t_contact_s);
  EXPECT_EQ(over.t_hold_start_s, single.t_hold_start_s);
  EXPECT_EQ(over.t_end_s, single.t_end_s);
  std::printf("tripod press, controller process (pid %d) SIGKILLed at %.1f s: trip '%s' at %.3f s (one process: "
              "%.3f s); the press's record in the HAL's process: %s, started %.3f s, contact %.3f s (one process: "
              "%s, %.3f s, %.3f s); every command finite\n",
              static_cast<int>(pid), kKillT, ToString(trip_over.kind), trip_over.t_s, trip_single.t_s,
              ToString(over.status), over.t_start_s, over.t_contact_s, ToString(single.status), single.t_start_s,
              single.t_contact_s);
}

}  // namespace
}  // namespace alphred

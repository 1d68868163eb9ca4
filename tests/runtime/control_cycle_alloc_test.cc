// The control cycle allocates nothing after start-up: a whole simulation tick (estimator,
// controller, HAL command and physics step, logging, scoring) under an allocation counter.
#include <gtest/gtest.h>

#include "../testing/allocation_counter.h"
#include "../testing/still_stack.h"
#include "../behavior/biped_driver.h"
#include "../teleop/teleop_test_client.h"
#include "app/serve_teleop_process.h"
#include "control/mpc_stance.h"
#include "core/mailbox.h"
#include "runtime/loop_timing.h"
#include "runtime/process_link.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"
#include "runtime/stack.h"

#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <memory>

namespace alphred {
namespace {

TEST(ControlCycle, StandScenarioTickAllocatesNothing) {
  Simulation sim(LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/stand.yaml"));
  for (int k = 0; k < 50; ++k) sim.Tick();   // past the controller's first-call latch
  long allocations = 0;
  {
    testing::AllocationWindow window;
    for (int k = 0; k < 2000; ++k) sim.Tick();
    allocations = window.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(sim.time_s(), 2.0);
}

TEST(ControlCycle, MpcTrotTickAllocatesNothing) {
  // The MPC locomotion controller: gait, footsteps, limb state machines, swing law, MPC
  // input, formulate and solve, stance torques; trotting at 0.4 m/s on the EKF (the
  // scenario's estimator: prediction, touchdown re-seeding, leg-kinematics update).
  Simulation sim(LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/mpc_trot.yaml"));
  for (int k = 0; k < 1500; ++k) sim.Tick();   // into the trot (the command steps at 1 s)
  long allocations = 0;
  {
    testing::AllocationWindow window;
    for (int k = 0; k < 2000; ++k) sim.Tick();
    allocations = window.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_FALSE(sim.metrics().fell);
  EXPECT_STREQ(sim.estimator().name(), "ekf");
}

TEST(ControlCycle, MpcTrotOnTheUkfTickAllocatesNothing) {
  // mpc_trot.yaml runs the EKF (the default); the same ticks with the UKF's sigma points.
  Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/mpc_trot.yaml");
  s.estimator = EstimatorKind::kUkf;
  Simulation sim(s);
  for (int k = 0; k < 1500; ++k) sim.Tick();
  long allocations = 0;
  {
    testing::AllocationWindow window;
    for (int k = 0; k < 2000; ++k) sim.Tick();
    allocations = window.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_STREQ(sim.estimator().name(), "ukf");
}

TEST(ControlCycle, FaultsHeartbeatTripsAndTheSafeSitAllocateNothing) {
  // Issue 14: a sensor delay line from the start, the estimator killed at 2 s (heartbeat
  // trip, damping, the safe sit from 2.33 s on), a NaN command at 2.5 s rejected.
  Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/mpc_trot.yaml");
  Fault delay, kill, nan;
  delay.type = FaultType::kDelay;
  delay.stream = FaultStream::kSensors;
  delay.delay_s = 0.01;
  kill.t_s = 2.0;
  kill.type = FaultType::kKill;
  kill.process = FaultProcess::kEstimator;
  nan.t_s = 2.5;
  nan.type = FaultType::kNan;
  nan.stream = FaultStream::kCommand;
  nan.duration_s = 0.0;
  s.faults = {delay, kill, nan};
  Simulation sim(s);
  for (int k = 0; k < 1500; ++k) sim.Tick();
  long allocations = 0;
  {
    testing::AllocationWindow window;
    for (int k = 0; k < 2500; ++k) sim.Tick();
    allocations = window.count();
  }
  EXPECT_EQ(allocations, 0);
  ASSERT_NE(sim.safety_layer(), nullptr);
  EXPECT_EQ(sim.safety_layer()->state(), HalSafetyState::kSitting);
}

TEST(ControlCycle, PronkTickAllocatesNothing) {
  // The pronk (scenarios/pronk.yaml): flight stages with no force in the MPC's horizon, the
  // hop reference, every foot's liftoff and landing through the limb state machines, on the
  // EKF; 2 s = 5 hops, moving forward.
  Simulation sim(LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/pronk.yaml"));
  while (sim.time_s() < 6.5) sim.Tick();
  long allocations = 0;
  {
    testing::AllocationWindow window;
    for (int k = 0; k < 2000; ++k) sim.Tick();
    allocations = window.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_FALSE(sim.metrics().fell);
}

TEST(ControlCycle, ContactEstimatorAndSwitchFaultsAllocateNothing) {
  // The trot on faulty switches (false closures, late touchdowns) with the contact estimator
  // fusing them: the switch model's draws and the estimator's leg dynamics in the loop.
  Simulation sim(LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/mpc_contact_faults.yaml"));
  for (int k = 0; k < 1500; ++k) sim.Tick();
  long allocations = 0;
  {
    testing::AllocationWindow window;
    for (int k = 0; k < 3000; ++k) sim.Tick();
    allocations = window.count();
  }
  EXPECT_EQ(allocations, 0);
  int pulses = 0;
  for (int i = 0; i < kNumLimbs; ++i) pulses += sim.robot().contact_switch(i).false_pulses();
  EXPECT_GT(pulses, 0);   // the faults were exercised
  EXPECT_FALSE(sim.metrics().fell);
}

// The probe the children's loops count with (process_link::AllocationProbe): this binary's
// counter, started afresh in the child that calls it (the fork copied the parent's).
void StartCountingHere() {
  testing::g_allocations = 0;
  testing::g_counting = true;
}
long CountedHere() { return testing::g_allocations.load(); }

// The children's counts of their own loops' allocations after start-up.
struct ChildAllocations {
  std::int64_t estimator = -1, controller = -1, mpc = -1;
};
ChildAllocations ChildCounts(const Simulation& sim) {
  return {sim.process_estimator()->loop_allocations(), sim.process_controller()->loop_allocations(),
          sim.process_mpc()->loop_allocations()};
}

TEST(ControlCycle, ChildProbeSeesAChildsAllocation) {
  // The probe can fail: a forked child that allocates after its start counts it, and one that
  // does not counts zero (its exit code carries the count).
  process_link::SetChildAllocationProbe({&StartCountingHere, &CountedHere});
  for (const int n : {0, 3}) {
    const pid_t child = process_link::ForkChild("probe");
    if (child == 0) {
      process_link::StartLoopAllocationCount();
      for (int k = 0; k < n; ++k) {
        std::array<double, 64>* volatile block = new std::array<double, 64>;   // volatile: not elided
        delete block;
      }
      _exit(static_cast<int>(process_link::LoopAllocations()));
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), n);
  }
  process_link::SetChildAllocationProbe({});
  EXPECT_EQ(process_link::LoopAllocations(), -1) << "without a probe: not counted";
}

TEST(ControlCycle, LoopsAsProcessesAndTheirFaultsAllocateNothing) {
  // Issue 14: runtime: {processes: true}, the HAL's side of the estimator's, the controller's
  // and the MPC's processes (every message out and back over shared memory, the heartbeats
  // read from it): the MPC process stopped (SIGSTOP) at 2 s for 0.2 s, then the estimator
  // process SIGKILLed at 2.6 s (reaped; the trip, damping, the sit). This counts the parent's
  // ticks; each child counts its own loop with the probe and publishes the count with its
  // heartbeat: over the same window, every child's count stays where it was.
  process_link::SetChildAllocationProbe({&StartCountingHere, &CountedHere});
  Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/mpc_trot.yaml");
  s.runtime.processes = true;
  Fault stall, kill;
  stall.t_s = 2.0;
  stall.type = FaultType::kStall;
  stall.process = FaultProcess::kMpc;
  stall.duration_s = 0.2;
  kill.t_s = 2.6;
  kill.type = FaultType::kKill;
  kill.process = FaultProcess::kEstimator;
  s.faults = {stall, kill};
  Simulation sim(s);
  process_link::SetChildAllocationProbe({});   // the children have it; later forks need not
  ASSERT_NE(sim.process_estimator(), nullptr);
  ASSERT_NE(sim.process_mpc(), nullptr);
  ASSERT_NE(sim.process_controller(), nullptr);
  for (int k = 0; k < 1500; ++k) sim.Tick();
  const ChildAllocations before = ChildCounts(sim);
  long allocations = 0;
  {
    testing::AllocationWindow window;
    for (int k = 0; k < 2000; ++k) sim.Tick();
    allocations = window.count();
  }
  const ChildAllocations after = ChildCounts(sim);
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(sim.process_estimator()->process().killed_pid(), 0);
  ASSERT_NE(sim.safety_layer(), nullptr);
  EXPECT_GE(sim.safety_layer()->trips(), 1u);
  // Counted (not -1), none from each loop's start to the window (the children start at t = 0,
  // their loops from the first message), and none in it: the estimator's up to its SIGKILL at
  // 2.6 s (its last beat), the MPC's through its stall, the controller's through the trip and the sit.
  EXPECT_EQ(before.estimator, 0) << "-1: not counted";
  EXPECT_EQ(before.controller, 0);
  EXPECT_EQ(before.mpc, 0);
  EXPECT_EQ(after.estimator, before.estimator);
  EXPECT_EQ(after.controller, before.controller);
  EXPECT_EQ(after.mpc, before.mpc);
  std::printf("children's loops, allocations after start-up: estimator %lld, controller %lld, MPC %lld in the first "
              "1.5 s; %lld, %lld, %lld more in the counted 2 s\n",
              static_cast<long long>(before.estimator), static_cast<long long>(before.controller),
              static_cast<long long>(before.mpc), static_cast<long long>(after.estimator - before.estimator),
              static_cast<long long>(after.controller - before.controller),
              static_cast<long long>(after.mpc - before.mpc));
}

TEST(ControlCycle, FreeRunningLoopsAllocateNothing) {
  // serve --free-running's loops (process_link::FreeRunning): the estimator's, the controller's
  // and the MPC's processes each paced on their own clock at the scenario's rates
  // (process_link::ServePaced: absolute sleeps, the latest input, their own loop timing
  // published), the HAL's ticks paced here to 1 ms of wall time and sending without waiting.
  // Each child counts its loop from its own start-up (its timing topic and histogram made);
  // this counts the HAL's ticks for 1 s after a 1 s start.
  process_link::SetChildAllocationProbe({&StartCountingHere, &CountedHere});
  process_link::FreeRunning free;
  free.enabled = true;
  process_link::SetFreeRunning(free);
  Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/mpc_trot.yaml");
  s.runtime.processes = true;
  auto sim = std::make_unique<Simulation>(s);
  process_link::SetFreeRunning({});   // the proxies and children have it
  process_link::SetChildAllocationProbe({});
  ASSERT_NE(sim->process_estimator(), nullptr);
  ASSERT_NE(sim->process_mpc(), nullptr);
  ASSERT_NE(sim->process_controller(), nullptr);
  double release_s = process_link::MonotonicNowS();
  auto paced_ticks = [&](int n) {
    for (int k = 0; k < n; ++k) {
      release_s += 0.001;
      process_link::SleepUntilS(release_s);
      sim->Tick();
    }
  };
  paced_ticks(1000);
  const ChildAllocations before = ChildCounts(*sim);
  long allocations = 0;
  {
    testing::AllocationWindow window;
    paced_ticks(1000);
    allocations = window.count();
  }
  const ChildAllocations after = ChildCounts(*sim);
  LoopTimingStats est, ctl, mpc;
  ASSERT_TRUE(sim->process_estimator()->loop_stats(&est)) << "the child publishes its own loop timing";
  ASSERT_TRUE(sim->process_controller()->loop_stats(&ctl));
  ASSERT_TRUE(sim->process_mpc()->loop_stats(&mpc));
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(before.estimator, 0) << "-1: not counted";
  EXPECT_EQ(before.controller, 0);
  EXPECT_EQ(before.mpc, 0);
  EXPECT_EQ(after.estimator, 0);
  EXPECT_EQ(after.controller, 0);
  EXPECT_EQ(after.mpc, 0);
  EXPECT_GT(est.runs, 0u);
  EXPECT_GT(ctl.runs, 0u);
  EXPECT_GT(mpc.runs, 0u);
  std::printf("free-running: HAL ticks %ld allocations in 1 s; children's loops %lld, %lld, %lld; their own runs so far: "
              "estimator %llu, controller %llu, MPC %llu\n",
              allocations, static_cast<long long>(after.estimator), static_cast<long long>(after.controller),
              static_cast<long long>(after.mpc), static_cast<unsigned long long>(est.runs),
              static_cast<unsigned long long>(ctl.runs), static_cast<unsigned long long>(mpc.runs));
}

TEST(ControlCycle, ControllerProcessRunningTasksAllocatesNothing) {
  // tripod_press.yaml with runtime: {processes: true}: the controller's process runs the
  // tripod's press (from 9 s, 3 s at 60 N); after each cycle that changed the modes' task
  // records it sends them on the topic controller_tasks, and the HAL's process loads them into
  // its copy of the modes (Stack::LoadTasks) and scores the running task's activity each tick.
  // The HAL's ticks are counted from 8 s to 12.5 s, the children count their own loops.
  process_link::SetChildAllocationProbe({&StartCountingHere, &CountedHere});
  Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/tripod_press.yaml");
  s.runtime.processes = true;
  s.duration_s = 12.5;
  Simulation sim(s);
  process_link::SetChildAllocationProbe({});
  ASSERT_NE(sim.process_controller(), nullptr) << "a scenario with tasks runs its controller in its own process";
  ASSERT_TRUE(sim.stack().tasks());
  const ModeBehavior* tripod = sim.stack().machine().mode_behavior(LocomotionMode::kTripod);
  ASSERT_NE(tripod, nullptr);
  while (sim.time_s() < 8.0 && !sim.Done()) sim.Tick();
  EXPECT_EQ(tripod->task_count(), 0) << "no task before 9 s";
  long allocations = 0;
  {
    testing::AllocationWindow window;
    while (!sim.Done()) sim.Tick();
    allocations = window.count();
  }
  const ChildAllocations c = ChildCounts(sim);
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(c.estimator, 0) << "-1: not counted";
  EXPECT_EQ(c.controller, 0);
  EXPECT_EQ(c.mpc, 0);
  // The HAL's copy of the tripod never ran a cycle: its record came from the controller's process.
  ASSERT_GE(tripod->task_count(), 1);
  const TaskRecord& press = tripod->task(0);
  EXPECT_EQ(press.kind, TaskKind::kPress);
  EXPECT_GT(press.t_start_s, 9.0 - 1e-9);
  EXPECT_GT(press.t_hold_start_s, press.t_start_s) << "the force reached 60 N (the record updated as the task ran)";
  EXPECT_GT(sim.task_scores().truth(press.index).press_samples, 0) << "scored from the activity that crossed";
  EXPECT_FALSE(sim.metrics().fell);
  std::printf("tripod press over processes: record %s, hold from %.3f s; ControllerTasksMessage %zu bytes; "
              "allocations: HAL ticks 8-12.5 s %ld, estimator %lld, controller %lld, MPC %lld\n",
              ToString(press.status), press.t_hold_start_s, sizeof(ControllerTasksMessage), allocations,
              static_cast<long long>(c.estimator), static_cast<long long>(c.controller), static_cast<long long>(c.mpc));
}

TEST(ControlCycle, ControllerProcessTrackingPlansAllocatesNothing) {
  // planner: zmp_qp (zmp_cinder_block.yaml) with runtime: {processes: true}: the planner runs
  // in its own process (and allocates there, at each plan: its records); the HAL's process
  // passes each plan on to the controller's process over shared memory (topic
  // controller_plan, every 0.6 s from 0.3 s), which tracks it. Its loop, and the
  // estimator's and the MPC's, count their own allocations; the planner's counts its own.
  process_link::SetChildAllocationProbe({&StartCountingHere, &CountedHere});
  Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/zmp_cinder_block.yaml");
  s.runtime.processes = true;
  s.duration_s = 2.0;
  Simulation sim(s);
  process_link::SetChildAllocationProbe({});
  ASSERT_NE(sim.process_controller(), nullptr) << "a planning scenario's controller runs in its own process";
  ASSERT_NE(sim.process_mpc(), nullptr);
  ASSERT_NE(sim.process_planner(), nullptr) << "a planning scenario's planner runs in its own process";
  while (!sim.Done()) sim.Tick();
  const ChildAllocations c = ChildCounts(sim);
  const std::int64_t planner = sim.process_planner()->loop_allocations();
  EXPECT_GT(planner, 0) << "counted in the planner's process (-1: not), where each plan allocates";
  ASSERT_NE(sim.stack().planning(), nullptr);
  EXPECT_GE(sim.stack().planning()->records().size(), 3u) << "plans were made and sent";
  EXPECT_EQ(c.estimator, 0) << "-1: not counted";
  EXPECT_EQ(c.controller, 0);
  EXPECT_EQ(c.mpc, 0);
  EXPECT_FALSE(sim.metrics().fell);
  std::printf("zmp_qp plans over processes: %zu plans; allocations after start-up: estimator %lld, controller %lld, "
              "MPC %lld (planner, which allocates as it plans: %lld)\n",
              sim.stack().planning()->records().size(), static_cast<long long>(c.estimator),
              static_cast<long long>(c.controller), static_cast<long long>(c.mpc), static_cast<long long>(planner));
}

TEST(ControlCycle, TeleopServerProcessAllocatesNothingAfterItsStart) {
  // The teleop server's process (app/serve_teleop_process.h, `serve --teleop`): from its
  // server's start on, its 40 Hz server thread (accepting, reading frames, replying) and its
  // 1 ms bridge to shared memory count their allocations with the probe and publish the count
  // with the bridge's heartbeat. An operator connects and sends 1.5 s of 40 Hz frames with the
  // deadman held while the robot side publishes its state every 1 ms.
  process_link::SetChildAllocationProbe({&StartCountingHere, &CountedHere});
  app::TeleopServerProcess server(teleop::TeleopServerConfig{});   // port 0: any free port
  process_link::SetChildAllocationProbe({});
  EXPECT_EQ(server.beat().loop_allocations, -1) << "not counted before its server starts";
  server.Start();
  teleop::testing::Client op(server.port());
  ASSERT_TRUE(op.ok());
  teleop::TeleopFrame f;
  f.flags = teleop::kFlagDeadman;
  f.vx_mps = 0.3f;
  teleop::TeleopReply state;
  const timespec ms = {0, 1000000};
  for (int k = 0; k < 1500; ++k) {
    if (k % 25 == 0) {
      ++f.sequence;
      ASSERT_TRUE(op.Send(f));
    }
    state.t_s = 1e-3f * static_cast<float>(k);
    server.PublishState(state, 1e-3 * k);
    nanosleep(&ms, nullptr);
  }
  const HeartbeatMessage beat = server.beat();
  const teleop::TeleopCounters c = server.counters();
  server.Stop();
  EXPECT_GE(c.connections, 1u);
  EXPECT_GE(c.frames_ok, 50u) << "the frames reached the server";
  EXPECT_GT(c.replies_sent, 0u);
  EXPECT_GT(beat.count, 500u) << "the bridge ran";
  EXPECT_EQ(beat.loop_allocations, 0) << "-1: not counted";
  std::printf("teleop server's process: %llu frames, %llu replies, %llu bridge cycles, %lld allocations after its "
              "server's start\n",
              static_cast<unsigned long long>(c.frames_ok), static_cast<unsigned long long>(c.replies_sent),
              static_cast<unsigned long long>(beat.count), static_cast<long long>(beat.loop_allocations));
}

// Runs ticks [warmup, warmup + n) of a scenario under the counter; the simulation is kept.
std::unique_ptr<Simulation> RunCounted(const Scenario& s, int warmup, int n, long* allocations) {
  auto sim = std::make_unique<Simulation>(s);
  for (int k = 0; k < warmup; ++k) sim->Tick();
  testing::AllocationWindow window;
  for (int k = 0; k < n; ++k) sim->Tick();
  *allocations = window.count();
  return sim;
}

TEST(ControlCycle, PdTurningTrotAndPositionModeAllocateNothing) {
  // The PD stance (D 4.2) at 700 Hz: torque mode with the yaw-rate moment while turning at
  // speed over the ground plane, and position mode (inverse kinematics, joint targets).
  Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/pd_trot_turn.yaml");
  long allocations = -1;
  const auto turning = RunCounted(s, 3000, 2000, &allocations);
  EXPECT_EQ(allocations, 0);
  EXPECT_FALSE(turning->metrics().fell);
  s.pd.mode = PdOutput::kPosition;
  s.commands.resize(1);   // trot in place
  const auto position = RunCounted(s, 1000, 2000, &allocations);
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(position->last_command().mode, hal::CommandMode::kPositionPd);
}

TEST(ControlCycle, TrackingAPlanAllocatesNothingBetweenPlans) {
  // planner: zmp_qp with the camera on (zmp_cinder_block.yaml): the controller tracks the
  // plan (PlanTracker: CoM reference, MPC horizon, footholds, safe-stop stand) and the
  // planning loop fuses depth frames every cycle; it makes a plan (and allocates: IPOPT,
  // the records) only at each plan's start, every 0.6 s from 0.3 s. The window between.
  Simulation sim(LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/zmp_cinder_block.yaml"));
  while (sim.time_s() < 1.52) sim.Tick();   // plans requested at 0.3, 0.9, 1.5 s
  const std::size_t plans = sim.plan_records().size();
  long allocations = 0;
  {
    testing::AllocationWindow window;
    while (sim.time_s() < 2.08) sim.Tick();   // the next request is at 2.1 s
    allocations = window.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(sim.plan_records().size(), plans);
  EXPECT_GE(plans, 3u);
  EXPECT_FALSE(sim.metrics().fell);
}

TEST(ControlCycle, PlannerProcessAllocatesNothingBetweenPlans) {
  // The same window with runtime: {processes: true}: the planner in its own process fuses the
  // depth frames the HAL's process sends it (topic planner_image) every cycle and plans only at
  // each plan's start. Between plans neither the HAL's process (its side of the planner's,
  // the controller's, the estimator's and the MPC's exchanges) nor the planner's loop allocates.
  process_link::SetChildAllocationProbe({&StartCountingHere, &CountedHere});
  Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/zmp_cinder_block.yaml");
  s.runtime.processes = true;
  Simulation sim(s);
  process_link::SetChildAllocationProbe({});
  ASSERT_NE(sim.process_planner(), nullptr);
  while (sim.time_s() < 1.52) sim.Tick();   // plans requested at 0.3, 0.9, 1.5 s
  const std::size_t plans = sim.plan_records().size();
  const std::int64_t planner_before = sim.process_planner()->loop_allocations();
  long allocations = 0;
  {
    testing::AllocationWindow window;
    while (sim.time_s() < 2.08) sim.Tick();   // the next request is at 2.1 s
    allocations = window.count();
  }
  const std::int64_t planner_after = sim.process_planner()->loop_allocations();
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(planner_before, 0) << "counted in the planner's process (-1: not), where each plan allocates";
  EXPECT_EQ(planner_after, planner_before) << "the planner's loop between plans";
  EXPECT_EQ(sim.plan_records().size(), plans);
  EXPECT_GE(plans, 3u);
  EXPECT_FALSE(sim.metrics().fell);
  std::printf("planner process between plans (1.52-2.08 s): HAL process %ld allocations, planner's loop %lld "
              "(%lld over the %zu plans before)\n",
              allocations, static_cast<long long>(planner_after - planner_before),
              static_cast<long long>(planner_before), plans);
}

TEST(ControlCycle, StackUnitsOnAFakeHalAllocateNothing) {
  // The stack's units alone (commands, estimator, behaviour, contact stage, controller, the
  // MPC unit through its mailboxes, HAL write and step) on a fake HAL, no simulator.
  testing::StillStack still(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/mpc_trot.yaml");
  const std::size_t solves = still.stack().mpc()->timings().count;
  long allocations = 0;
  {
    testing::AllocationWindow window;
    still.Tick(1000);
    allocations = window.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(still.stack().mpc()->timings().count, solves + 200);   // the MPC unit ran in the window
  EXPECT_EQ(still.robot().writes, 1100);                            // 1100 ticks, the MPC controller at 1 kHz
}

TEST(ControlCycle, PayloadHandedToTheMpcMidRunAllocatesNothing) {
  // The stack's units on a fake HAL standing still (its state does not change), the MPC
  // controller running; mid-run a package's body is handed to its MPC (MpcStance::SetBody,
  // what the pick-up behaviour does after D 5.2.4's estimate) and later taken away again.
  // Nothing allocates, the requests carry the body, and their CoM moves by R_WB p_BC.
  testing::StillStack still(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/mpc_trot.yaml");
  MpcStance& stance = still.mpc_stance();
  const mpc::StateVec x0_alone = stance.last_input().x0;
  mpc::SrbBody body;
  body.params = mpc::RobotSrbParams(mpc::MakeMpcConfig(still.params()));
  body.params.mass_kg += 2.0;
  body.params.inertia_kgm2 += Vec3(0.06, 0.08, 0.04);
  body.params.inertia_products_kgm2 = Vec3(0.0, -0.01, 0.0);
  body.p_BC_m = Vec3(-0.02, 0.0, 0.03);
  long allocations = 0;
  bool accepted = false;
  mpc::StateVec x0_with_body;
  {
    testing::AllocationWindow window;
    still.Tick(300);
    accepted = stance.SetBody(body);
    still.Tick(300);
    x0_with_body = stance.last_input().x0;
    EXPECT_TRUE(stance.last_input().body_from_input);
    stance.ClearBody();
    still.Tick(300);
    allocations = window.count();
  }
  EXPECT_TRUE(accepted);
  EXPECT_EQ(allocations, 0);
  EXPECT_FALSE(stance.last_input().body_from_input);
  const Mat3 R_WB = mpc::RotationFromEuler(x0_alone.segment<3>(mpc::kTheta));
  const Vec3 shift = x0_with_body.segment<3>(mpc::kPos) - x0_alone.segment<3>(mpc::kPos);
  EXPECT_LT((shift - R_WB * body.p_BC_m).cwiseAbs().maxCoeff(), 1e-6) << shift.transpose();
  EXPECT_EQ(stance.last_input().x0, x0_alone);   // the robot alone again, bit for bit
  EXPECT_FALSE(stance.SetBody(mpc::SrbBody{}));   // zero mass: refused, nothing changed
  EXPECT_EQ(stance.body(), nullptr);
}

TEST(ControlCycle, BipedModeAllocatesNothingInAnyPhase) {
  // The biped mode on MuJoCo under the EKF (tests/behavior/biped_driver.h): every tick from
  // its activation to its return to omni's stance (wings, quasi-static steps, the balance
  // QP with the free limbs moving and a push, the way back), contact stage and physics in.
  const RobotModel params = LoadRobotModel(std::string(ALPHRED_SOURCE_DIR) + "/robots/alphred2");
  test::BipedRunConfig c;
  c.balance_s = 4.0;
  c.pushes = {{2.0, Vec3(0.0, 0.3, 0.0)}};
  long allocations = -1;
  c.on_mode_start = [] {
    testing::g_allocations = 0;
    testing::g_counting = true;
  };
  c.on_mode_end = [&allocations] {
    testing::g_counting = false;
    allocations = testing::g_allocations.load();
  };
  const test::BipedRunResult r = test::RunBiped(params, c);
  EXPECT_TRUE(r.exited) << r.reason;
  EXPECT_EQ(allocations, 0);
}

TEST(ControlCycle, MailboxesAllocateNothing) {
  auto box = std::make_unique<Mailbox<mpc::MpcInput>>();
  auto value = std::make_unique<mpc::MpcInput>();
  long allocations = 0;
  {
    testing::AllocationWindow window;
    box->Write(*value, 0.1);
    box->Loan().x0[0] = 1.0;
    box->Publish(0.2);
    EXPECT_TRUE(box->Read(value.get()));
    allocations = window.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(box->sequence(), 2u);
  EXPECT_EQ(value->x0[0], 1.0);
}

TEST(ControlCycle, CounterSeesAllocations) {
  // The counter itself can fail: a vector growth inside the window is counted.
  long allocations = 0;
  {
    testing::AllocationWindow window;
    std::vector<double> v(100, 1.0);
    allocations = window.count();
    EXPECT_EQ(v.size(), 100u);
  }
  EXPECT_GE(allocations, 1);
  // ... and so is Eigen's malloc of a dynamic matrix.
  {
    testing::AllocationWindow window;
    Eigen::MatrixXd m = Eigen::MatrixXd::Identity(20, 20);
    allocations = window.count();
    EXPECT_EQ(m.rows(), 20);
  }
  EXPECT_GE(allocations, 1);
}

}  // namespace
}  // namespace alphred

// Which scenarios run their controller in its own process (`runtime: {processes: true}`):
// every scenario of scenarios/, whatever its modes, start pose,
// planner or tasks. Each is built with processes and must have the controller's process, a
// running child, and (exactly when the scenario file has `tasks:`) the topic its modes' task
// records come back on. process_lockstep_test.py then shows each of them byte for byte the
// single-process run.
#include <signal.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "ipc/shm_topic.h"
#include "runtime/process_link.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred {
namespace {

TEST(ProcessControllerScenarios, EveryScenarioRunsItsControllerInItsOwnProcess) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(std::string(ALPHRED_SOURCE_DIR) + "/scenarios"))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 30u);
  int with_process = 0, with_tasks = 0, with_modes = 0, with_planner = 0;
  for (const std::string& file : files) {
    Scenario s = LoadScenario(file);
    s.runtime.processes = true;
    Simulation sim(s);
    const bool tasks = !s.tasks.empty();
    const bool modes = std::any_of(s.commands.begin(), s.commands.end(), [](const Command& c) { return c.has_mode; });
    EXPECT_NE(sim.process_controller(), nullptr) << file;
    EXPECT_EQ(sim.stack().tasks(), tasks) << file;
    if (const ProcessController* p = sim.process_controller()) {
      EXPECT_EQ(process_link::TopicExists(ipc::TopicName(p->process().session(), "controller_tasks")), tasks) << file;
      EXPECT_EQ(kill(p->process().pid(), 0), 0) << file << ": its process runs";
      ++with_process;
      with_modes += modes || s.start == StartPose::kLying || s.mode == Mode::kCaster;
      with_planner += s.planner != PlannerKind::kStraightLine;
      with_tasks += tasks;
    }
  }
  std::printf("%d of %zu scenarios run the controller in its own process (%d of them with mode requests, start: lying "
              "or the caster mode, %d with a trajectory planner, %d with tasks)\n",
              with_process, files.size(), with_modes, with_planner, with_tasks);
  EXPECT_EQ(with_process, static_cast<int>(files.size()));
  EXPECT_GE(with_tasks, 3);
}

// More mode requests than the old record in ControlCycleOutput held (14: 2 records each + 4
// within 32), now that the record crosses on its own topic (ControllerModesMessage, up to
// kMaxModeRequests): the controller runs in its own process, and the machine's record, its
// state and the robot are the single-process run's, field for field and to the bit.
// Reference: the same scenario in one process.
TEST(ProcessControllerScenarios, TwentyModeRequestsRunInTheControllersProcess) {
  Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/mode_tour.yaml");
  s.duration_s = 6.0;
  s.tasks.clear();
  Command c = s.commands.front();
  s.commands.resize(1);
  constexpr int kRequests = 20;
  for (int k = 0; k < kRequests; ++k) {   // the rise, then requests that replace each other, ending on dynamic
    c.t_s = 0.5 + 0.15 * k;
    c.has_mode = true;
    c.mode = k % 2 == 0 ? Mode::kOmni : Mode::kDynamic;
    s.commands.push_back(c);
  }
  Scenario one = s;
  s.runtime.processes = true;
  Simulation sim(s);
  ASSERT_NE(sim.process_controller(), nullptr) << kRequests << " mode requests: the controller in its own process";
  Simulation single(one);
  ASSERT_EQ(single.process_controller(), nullptr);
  while (!sim.Done()) {
    sim.Tick();
    single.Tick();
    ASSERT_EQ(sim.stack().machine_state(), single.stack().machine_state()) << "t = " << sim.time_s();
    ASSERT_EQ(sim.stack().open_transition() != nullptr, single.stack().open_transition() != nullptr);
  }
  std::vector<ModeInterval> timeline, timeline_one;
  std::vector<TransitionRecord> transitions, transitions_one;
  sim.stack().ReportModes(sim.time_s(), &timeline, &transitions);
  single.stack().ReportModes(single.time_s(), &timeline_one, &transitions_one);
  ASSERT_EQ(timeline.size(), timeline_one.size());
  ASSERT_EQ(transitions.size(), transitions_one.size());
  EXPECT_GE(transitions.size(), 2u) << "the rise and the entry to dynamic";
  for (std::size_t i = 0; i < timeline.size(); ++i) {
    EXPECT_EQ(timeline[i].mode, timeline_one[i].mode);
    EXPECT_EQ(timeline[i].t_enter_s, timeline_one[i].t_enter_s);
    EXPECT_EQ(std::isnan(timeline[i].t_exit_s) ? -1.0 : timeline[i].t_exit_s,
              std::isnan(timeline_one[i].t_exit_s) ? -1.0 : timeline_one[i].t_exit_s);
  }
  for (std::size_t i = 0; i < transitions.size(); ++i) {
    EXPECT_EQ(transitions[i].from, transitions_one[i].from);
    EXPECT_EQ(transitions[i].to, transitions_one[i].to);
    EXPECT_EQ(transitions[i].t_start_s, transitions_one[i].t_start_s);
    EXPECT_EQ(transitions[i].t_end_s, transitions_one[i].t_end_s);
    EXPECT_EQ(transitions[i].ok, transitions_one[i].ok);
    EXPECT_STREQ(transitions[i].reason, transitions_one[i].reason);
    EXPECT_EQ(std::isnan(transitions[i].min_support_margin_m), std::isnan(transitions_one[i].min_support_margin_m));
    if (!std::isnan(transitions[i].min_support_margin_m)) {
      EXPECT_EQ(transitions[i].min_support_margin_m, transitions_one[i].min_support_margin_m);
    }
  }
  EXPECT_EQ(sim.stack().mode_records_dropped(), 0);
  EXPECT_EQ(sim.robot_const().ground_truth()->p_WB_m, single.robot_const().ground_truth()->p_WB_m);
  std::printf("%d mode requests over processes: %zu timeline entries, %zu transitions, the single-process run's; final "
              "body position the same to the bit\n",
              kRequests, timeline.size(), transitions.size());
}

}  // namespace
}  // namespace alphred

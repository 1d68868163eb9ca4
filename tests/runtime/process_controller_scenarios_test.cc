// Which scenarios run their controller in its own process (`runtime: {processes: true}`,
// ControllerProcessFits): every scenario of scenarios/, whatever its modes, start pose,
// planner or tasks. Each is built with processes and must have the controller's process, a
// running child, and (exactly when the scenario file has `tasks:`) the topic its modes' task
// records come back on. process_lockstep_test.py then shows each of them byte for byte the
// single-process run.
#include <signal.h>

#include <algorithm>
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

}  // namespace
}  // namespace alphred

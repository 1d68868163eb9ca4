// The scenario's `tasks:` (DESIGN.md, docs/scenarios.md "tasks"): press and strike load
// strictly into TaskRequests; the manipulation tasks of issue 13 are a clear load error; the
// timeline hands every task to the command in order, each held long enough for a slower
// consumer.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/config_error.h"
#include "runtime/command_source.h"
#include "runtime/scenario.h"

namespace alphred {
namespace {

namespace fs = std::filesystem;

class Tasks : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("alphred_tasks_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& tasks) {
    const fs::path p = dir_ / "s.yaml";
    std::ofstream(p) << "robot: " ALPHRED_SOURCE_DIR "/robots/alphred2\nduration_s: 10\ntasks:\n" << tasks;
    return p.string();
  }
  ConfigError ErrorOf(const std::string& tasks) {
    const std::string path = Write(tasks);
    try {
      LoadScenario(path);
    } catch (const ConfigError& e) {
      return e;
    }
    return ConfigError(path, "", "loaded without error");
  }
  fs::path dir_;
};

TEST_F(Tasks, PressAndStrikeLoadIntoTaskRequests) {
  const Scenario s = LoadScenario(Write(
      "  - {t: 1.0, type: press, limb: 4, point: [0.75, 0.0, 0.3], force_n: 60, duration_s: 3}\n"
      "  - {type: strike, limb: 4, point: [0.7, -0.2, 0.35], speed_mps: 1.2, direction: [0, 0, -2]}\n"));
  ASSERT_EQ(s.tasks.size(), 2u);
  const TaskRequest& p = s.tasks[0].request;
  EXPECT_EQ(s.tasks[0].t_s, 1.0);
  EXPECT_EQ(p.kind, TaskKind::kPress);
  EXPECT_EQ(p.limb, 3);   // limb: 4 in the file, 0-based in code
  EXPECT_EQ(p.point_W_m, Vec3(0.75, 0.0, 0.3));
  EXPECT_EQ(p.force_n, 60.0);
  EXPECT_EQ(p.duration_s, 3.0);
  EXPECT_EQ(p.direction_W, Vec3::Zero());   // default: from the CoM towards the point
  EXPECT_EQ(p.index, 0);
  const TaskRequest& k = s.tasks[1].request;
  EXPECT_EQ(s.tasks[1].t_s, 1.0);   // t defaults to the previous entry's: run after it
  EXPECT_EQ(k.kind, TaskKind::kStrike);
  EXPECT_EQ(k.speed_mps, 1.2);
  EXPECT_EQ(k.direction_W, Vec3(0, 0, -1));   // normalized
  EXPECT_EQ(k.index, 1);
}

// The manipulation tasks' own keys (tests/task/manip_task_loader_test.cc has the rest): a
// pick names a package, a carry_to its point; each refuses the other kinds' keys.
TEST_F(Tasks, ManipulationTasksNeedTheirOwnKeys) {
  EXPECT_EQ(ErrorOf("  - {t: 1.0, type: pick}\n").key(), "tasks[0].package");
  EXPECT_EQ(ErrorOf("  - {t: 1.0, type: pick, package: nobox}\n").key(), "tasks[0].package");
  EXPECT_EQ(ErrorOf("  - {t: 1.0, type: carry_to}\n").key(), "tasks[0].pos");
  EXPECT_EQ(ErrorOf("  - {t: 1.0, type: drop, limb: 2}\n").key(), "tasks[0].limb");
  // The approach (behavior/manip_approach.h): a package's name, nothing else.
  EXPECT_EQ(ErrorOf("  - {t: 1.0, type: approach}\n").key(), "tasks[0].package");
  EXPECT_EQ(ErrorOf("  - {t: 1.0, type: approach, package: nobox}\n").key(), "tasks[0].package");
  EXPECT_EQ(ErrorOf("  - {t: 1.0, type: approach, package: nobox, pos: [1, 0]}\n").key(), "tasks[0].pos");
}

TEST_F(Tasks, AnApproachCarriesItsPackagesSizeAndPose) {
  const fs::path p = dir_ / "a.yaml";
  std::ofstream(p) << "robot: " ALPHRED_SOURCE_DIR "/robots/alphred2\nduration_s: 10\n"
                      "packages:\n  - {name: box4, size: [0.215, 0.31, 0.14], mass_kg: 1.0, pos: [0.5, 0.4, 0.07], yaw_deg: 30}\n"
                      "tasks:\n  - {t: 1.0, type: approach, package: box4}\n  - {t: 2.0, type: pick, package: box4}\n";
  const Scenario s = LoadScenario(p.string());
  ASSERT_EQ(s.tasks.size(), 2u);
  const TaskRequest& a = s.tasks[0].request;
  EXPECT_EQ(a.kind, TaskKind::kApproach);
  EXPECT_EQ(a.package, 0);
  EXPECT_EQ(a.package_size_m, Vec3(0.215, 0.31, 0.14));
  EXPECT_EQ(a.point_W_m, Vec3(0.5, 0.4, 0.07));
  EXPECT_NEAR(a.package_yaw_rad, 30.0 * 3.14159265358979323846 / 180.0, 1e-15);
  EXPECT_EQ(s.tasks[1].request.kind, TaskKind::kPick);
}

TEST_F(Tasks, BadEntriesNameTheirKey) {
  struct Case {
    const char* yaml;
    const char* key;
  };
  const Case cases[] = {
      {"  - {type: punch, limb: 4, point: [0, 0, 0]}\n", "tasks[0].type"},
      {"  - {limb: 4, point: [0, 0, 0], force_n: 1, duration_s: 1}\n", "tasks[0].type"},
      {"  - {type: press, limb: 5, point: [0, 0, 0], force_n: 60, duration_s: 3}\n", "tasks[0].limb"},
      {"  - {type: press, limb: 4, point: [0, 0], force_n: 60, duration_s: 3}\n", "tasks[0].point"},
      {"  - {type: press, limb: 4, point: [0, 0, 0], force_n: -1, duration_s: 3}\n", "tasks[0].force_n"},
      {"  - {type: press, limb: 4, point: [0, 0, 0], force_n: 9000, duration_s: 3}\n", "tasks[0].force_n"},
      {"  - {type: press, limb: 4, point: [0, 0, 0], force_n: 60}\n", "tasks[0].duration_s"},
      {"  - {type: press, limb: 4, point: [0, 0, 0], force_n: 60, duration_s: 3, speed_mps: 1}\n", "tasks[0].speed_mps"},
      {"  - {type: strike, limb: 4, point: [0, 0, 0]}\n", "tasks[0].speed_mps"},
      {"  - {type: strike, limb: 4, point: [0, 0, 0], speed_mps: 1, direction: [0, 0, 0]}\n", "tasks[0].direction"},
      {"  - {t: 11, type: strike, limb: 4, point: [0, 0, 0], speed_mps: 1}\n", "tasks[0].t"},
      {"  - {t: 5, type: strike, limb: 4, point: [0, 0, 0], speed_mps: 1}\n"
       "  - {t: 4, type: strike, limb: 4, point: [0, 0, 0], speed_mps: 1}\n", "tasks[1].t"},
  };
  for (const Case& c : cases) {
    const ConfigError e = ErrorOf(c.yaml);
    EXPECT_EQ(e.key(), c.key) << c.yaml << " -> " << e.what();
  }
}

TEST(TaskTimeline, HandsEveryTaskOverInOrderEachHeldTenMilliseconds) {
  std::vector<ScenarioTask> tasks(3);
  for (int i = 0; i < 3; ++i) {
    tasks[i].t_s = i == 2 ? 0.5 : 0.2;   // two at once, then one later
    tasks[i].request.kind = TaskKind::kPress;
    tasks[i].request.index = i;
  }
  ScenarioTimeline timeline({Command{}}, tasks);
  std::vector<std::pair<double, int>> seen;
  int last = -1;
  for (int k = 0; k <= 1000; ++k) {
    const double t = 0.001 * k;
    const ControlCommand& c = timeline.Poll(t);
    if (c.task.index != last) {
      seen.emplace_back(t, c.task.index);
      last = c.task.index;
    }
  }
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_NEAR(seen[0].first, 0.2, 1e-9);
  EXPECT_EQ(seen[0].second, 0);
  EXPECT_NEAR(seen[1].first, 0.21, 1e-9);   // the second waits the first's 10 ms hold
  EXPECT_EQ(seen[1].second, 1);
  EXPECT_NEAR(seen[2].first, 0.5, 1e-9);
  EXPECT_EQ(seen[2].second, 2);
}

}  // namespace
}  // namespace alphred

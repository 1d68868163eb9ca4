// The scenario's manipulation tasks (`tasks:` pick / carry_to / drop, runtime/scenario_loader.cc):
// they load with the package's scenario facts in the request, and bad entries are refused
// naming the file, the key and the problem (alphred run exits 2 on it).
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "runtime/scenario.h"
#include "testing/scenario_scratch.h"

namespace alphred {
namespace {

// Write(tasks) / Error(tasks): a scenario with one package, box4, whose `tasks:` are `tasks`.
class ManipTaskLoader : public testing::ScenarioScratch {
 protected:
  ManipTaskLoader()
      : ScenarioScratch("manip_tasks",
                        std::string("robot: ") + ALPHRED_SOURCE_DIR + "/robots/alphred2\nduration_s: 10\npackages:\n" +
                            "  - {name: box4, size: [0.31, 0.215, 0.14], mass_kg: 2.0, pos: [0.5, 0.4, 0.07], yaw_deg: 135}\n" +
                            "tasks:\n") {}
};

TEST_F(ManipTaskLoader, PickCarryToAndDropLoadWithThePackagesFacts) {
  const Scenario s = LoadScenario(
      Write("  - {t: 1.5, type: pick, package: box4}\n  - {type: carry_to, pos: [3.0, -0.5]}\n  - {type: drop}\n"));
  ASSERT_EQ(s.tasks.size(), 3u);
  const TaskRequest& pick = s.tasks[0].request;
  EXPECT_EQ(pick.kind, TaskKind::kPick);
  EXPECT_EQ(pick.package, 0);
  EXPECT_EQ(pick.index, 0);
  EXPECT_DOUBLE_EQ(s.tasks[0].t_s, 1.5);
  EXPECT_EQ(pick.package_size_m, Vec3(0.31, 0.215, 0.14));
  EXPECT_EQ(pick.point_W_m, Vec3(0.5, 0.4, 0.07));
  EXPECT_DOUBLE_EQ(pick.package_yaw_rad, 135.0 * std::numbers::pi / 180.0);
  EXPECT_EQ(s.tasks[1].request.kind, TaskKind::kCarryTo);
  EXPECT_EQ(s.tasks[1].request.point_W_m, Vec3(3.0, -0.5, 0.0));
  EXPECT_DOUBLE_EQ(s.tasks[1].t_s, 1.5);   // the previous entry's t
  EXPECT_EQ(s.tasks[2].request.kind, TaskKind::kDrop);
  EXPECT_EQ(s.tasks[2].request.index, 2);
  // The drop sets down the last pick's package at the last carry_to's point.
  EXPECT_EQ(s.tasks[2].request.package, 0);
  EXPECT_EQ(s.tasks[2].request.point_W_m, Vec3(3.0, -0.5, 0.0));
}

TEST_F(ManipTaskLoader, BadEntriesNameTheKeyAndTheProblem) {
  const std::string unknown = Error("  - {type: pick, package: box5}\n");
  EXPECT_NE(unknown.find("tasks[0].package"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("box5"), std::string::npos) << unknown;
  const std::string missing = Error("  - {type: pick}\n");
  EXPECT_NE(missing.find("tasks[0].package"), std::string::npos) << missing;
  const std::string extra = Error("  - {type: pick, package: box4, limb: 2}\n");
  EXPECT_NE(extra.find("tasks[0].limb"), std::string::npos) << extra;
  const std::string far = Error("  - {type: carry_to, pos: [1e6, 0]}\n");
  EXPECT_NE(far.find("tasks[0].pos"), std::string::npos) << far;
  const std::string short_pos = Error("  - {type: carry_to, pos: [1.0]}\n");
  EXPECT_NE(short_pos.find("tasks[0].pos"), std::string::npos) << short_pos;
  const std::string drop = Error("  - {type: drop, pos: [1, 0]}\n");
  EXPECT_NE(drop.find("tasks[0].pos"), std::string::npos) << drop;
  const std::string nan = Error("  - {type: carry_to, pos: [.nan, 0]}\n");
  EXPECT_NE(nan.find("tasks[0].pos"), std::string::npos) << nan;
  // drop takes no keys of its own (it sets down the last pick's package) and needs a pick before it.
  const std::string drop_package = Error("  - {type: pick, package: box4}\n  - {type: drop, package: box4}\n");
  EXPECT_NE(drop_package.find("tasks[1].package"), std::string::npos) << drop_package;
  const std::string drop_limb = Error("  - {type: pick, package: box4}\n  - {type: drop, limb: 2}\n");
  EXPECT_NE(drop_limb.find("tasks[1].limb"), std::string::npos) << drop_limb;
  const std::string drop_first = Error("  - {type: carry_to, pos: [1, 0]}\n  - {t: 3, type: drop}\n");
  EXPECT_NE(drop_first.find("tasks[1].type"), std::string::npos) << drop_first;
  EXPECT_NE(drop_first.find("needs a pick before it"), std::string::npos) << drop_first;
}

}  // namespace
}  // namespace alphred

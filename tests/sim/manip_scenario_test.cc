// The scenario's `packages:` (runtime/scenario_packages.h): entries load with their values,
// and bad entries are refused naming the file, the key and the problem.
#include <string>

#include <gtest/gtest.h>

#include "runtime/scenario.h"
#include "testing/scenario_scratch.h"

namespace alphred {
namespace {

// Write(entries) / Error(entries): a scenario whose `packages:` list is `entries`.
class ManipScenarioTest : public testing::ScenarioScratch {
 protected:
  ManipScenarioTest()
      : ScenarioScratch("manip", std::string("robot: ") + ALPHRED_SOURCE_DIR +
                                     "/robots/alphred2\nduration_s: 1\npackages:\n") {}
};

constexpr const char* kBox4 =
    "  - {name: box4, size: [0.31, 0.215, 0.14], mass_kg: 2.0, pos: [0.7, 0.0, 0.07], yaw_deg: 30, friction: 0.5,\n"
    "     compliance: {stiffness_npm: 1500, yield_n: 12}}\n";

TEST_F(ManipScenarioTest, LoadsEveryValue) {
  const Scenario s = LoadScenario(Write(std::string(kBox4) + "  - {name: shelf_box, size: [0.2, 0.15, 0.1], mass_kg: 0.5, pos: [1, 1, 1.07]}\n"));
  ASSERT_EQ(s.packages.size(), 2u);
  const sim::PackageConfig& p = s.packages[0];
  EXPECT_EQ(p.name, "box4");
  EXPECT_EQ(p.size_m[1], 0.215);
  EXPECT_EQ(p.mass_kg, 2.0);
  EXPECT_EQ(p.pos_W_m[0], 0.7);
  EXPECT_EQ(p.yaw_deg, 30.0);
  EXPECT_EQ(p.friction, 0.5);
  EXPECT_EQ(p.face_stiffness_npm, 1500.0);
  EXPECT_EQ(p.face_yield_n, 12.0);
  EXPECT_EQ(s.packages[1].friction, sim::PackageConfig{}.friction);   // defaults
}

TEST_F(ManipScenarioTest, BadEntriesNameTheKeyAndTheProblem) {
  struct Case {
    const char* entry;
    const char* key;
    const char* problem;
  };
  const Case cases[] = {
      {"  - {name: a, mass_kg: 1, pos: [0, 0, 0.1]}\n", "packages[0].size", "missing"},
      {"  - {name: a, size: [0.3, 0.2], mass_kg: 1, pos: [0, 0, 0.1]}\n", "packages[0].size", ""},
      {"  - {name: a, size: [1e9, 0.2, 0.1], mass_kg: 1, pos: [0, 0, 0.1]}\n", "packages[0].size", "each edge"},
      {"  - {name: a, size: [0.3, 0.2, 0.1], mass_kg: -1, pos: [0, 0, 0.1]}\n", "packages[0].mass_kg", ""},
      {"  - {name: a, size: [0.3, 0.2, 0.1], mass_kg: .nan, pos: [0, 0, 0.1]}\n", "packages[0].mass_kg", ""},
      {"  - {name: a, size: [0.3, 0.2, 0.1], mass_kg: 1, pos: [0, 0, 0.01]}\n", "packages[0].pos", "half the height"},
      {"  - {name: a, size: [0.3, 0.2, 0.1], mass_kg: 1, pos: [1e5, 0, 0.1]}\n", "packages[0].pos", "within"},
      {"  - {name: 'a b', size: [0.3, 0.2, 0.1], mass_kg: 1, pos: [0, 0, 0.1]}\n", "packages[0].name", "letters"},
      {"  - {name: a, size: [0.3, 0.2, 0.1], mass_kg: 1, pos: [0, 0, 0.1], colour: red}\n", "packages[0].colour", ""},
      {"  - {name: a, size: [0.3, 0.2, 0.1], mass_kg: 1, pos: [0, 0, 0.1], friction: 0}\n", "packages[0].friction", ""},
      {"  - {name: a, size: [0.3, 0.2, 0.1], mass_kg: 0.05, pos: [0, 0, 0.1], compliance: {stiffness_npm: 1e5}}\n",
       "packages[0].compliance.stiffness_npm", "too stiff"},
      {"  - {name: a, size: [0.3, 0.2, 0.1], mass_kg: 1, pos: [0, 0, 0.1]}\n  - {name: a, size: [0.3, 0.2, 0.1], mass_kg: 1, pos: [2, 0, 0.1]}\n",
       "packages[1].name", "two packages"},
  };
  for (const Case& c : cases) {
    const std::string e = Error(c.entry);
    EXPECT_NE(e.find(c.key), std::string::npos) << c.entry << " -> " << e;
    EXPECT_NE(e.find(c.problem), std::string::npos) << c.entry << " -> " << e;
  }
  // Too many entries (each a MuJoCo body): refused by count.
  std::string many;
  for (int k = 0; k < 17; ++k)
    many += "  - {name: p" + std::to_string(k) + ", size: [0.1, 0.1, 0.1], mass_kg: 1, pos: [" + std::to_string(k) +
            ", 3, 0.05]}\n";
  EXPECT_NE(Error(many).find("at most 16"), std::string::npos);
}

}  // namespace
}  // namespace alphred

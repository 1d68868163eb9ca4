// The sweep file and its expansion (issue 16 item 2): key paths, products of values, ranges
// and random draws against hand-computed manifests, bad sweep files, and the generated
// scenarios as the scenario loader reads them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/sweep_results.h"
#include "app/sweep_scenario.h"
#include "app/sweep_spec.h"
#include "core/config_error.h"
#include "runtime/scenario.h"

namespace alphred::app {
namespace {

namespace fs = std::filesystem;

const std::string kBase = std::string(ALPHRED_SOURCE_DIR) + "/tests/app/data/sweeps/stand_short.yaml";

class SweepSpecTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "alphred_sweep_spec_XXXXXX").string();
    ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { fs::remove_all(dir_); }
  // Writes a sweep file whose scenario is the tests' base scenario.
  std::string Sweep(const std::string& body) {
    const std::string path = (dir_ / "sweep.yaml").string();
    std::ofstream(path) << "scenario: " << kBase << "\n" << body;
    return path;
  }
  fs::path dir_;
};

TEST(SweepKeyPath, ParsesNamesAndIndices) {
  KeyPath p;
  std::string problem;
  ASSERT_TRUE(ParseKeyPath("disturbances[0].delta_v[2]", &p, &problem)) << problem;
  ASSERT_EQ(p.segments.size(), 4u);
  EXPECT_EQ(p.segments[0].name, "disturbances");
  EXPECT_EQ(p.segments[1].index, 0);
  EXPECT_EQ(p.segments[2].name, "delta_v");
  EXPECT_EQ(p.segments[3].index, 2);
  ASSERT_TRUE(ParseKeyPath("ground.friction", &p, &problem));
  EXPECT_EQ(p.segments.size(), 2u);
  for (const char* bad : {"", ".a", "a.", "a..b", "[0]", "a[", "a[x]", "a[-1]", "a[0]b", "a b", "1a"})
    EXPECT_FALSE(ParseKeyPath(bad, &p, &problem)) << bad;
}

// Two values x three range steps x two seeds, by hand: the first parameter outermost, the
// seeds innermost.
TEST_F(SweepSpecTest, ProductOfValuesAndRangeMatchesTheHandWrittenManifest) {
  SweepSpec spec = LoadSweepSpec(Sweep("seeds: [4, 5]\n"
                                       "vary:\n"
                                       "  - {key: ground.friction, values: [0.3, 0.6]}\n"
                                       "  - {key: sensors.contact_delay_s, range: [0.0, 0.01], steps: 3}\n"));
  const std::vector<SweepRun> runs = ExpandSweep(spec);
  const std::vector<std::string> expected = {
      R"({"run":0,"dir":"runs/00000","seed":4,"values":{"ground.friction":0.3,"sensors.contact_delay_s":0.0}})",
      R"({"run":1,"dir":"runs/00001","seed":5,"values":{"ground.friction":0.3,"sensors.contact_delay_s":0.0}})",
      R"({"run":2,"dir":"runs/00002","seed":4,"values":{"ground.friction":0.3,"sensors.contact_delay_s":0.005}})",
      R"({"run":3,"dir":"runs/00003","seed":5,"values":{"ground.friction":0.3,"sensors.contact_delay_s":0.005}})",
      R"({"run":4,"dir":"runs/00004","seed":4,"values":{"ground.friction":0.3,"sensors.contact_delay_s":0.01}})",
      R"({"run":5,"dir":"runs/00005","seed":5,"values":{"ground.friction":0.3,"sensors.contact_delay_s":0.01}})",
      R"({"run":6,"dir":"runs/00006","seed":4,"values":{"ground.friction":0.6,"sensors.contact_delay_s":0.0}})",
      R"({"run":7,"dir":"runs/00007","seed":5,"values":{"ground.friction":0.6,"sensors.contact_delay_s":0.0}})",
      R"({"run":8,"dir":"runs/00008","seed":4,"values":{"ground.friction":0.6,"sensors.contact_delay_s":0.005}})",
      R"({"run":9,"dir":"runs/00009","seed":5,"values":{"ground.friction":0.6,"sensors.contact_delay_s":0.005}})",
      R"({"run":10,"dir":"runs/00010","seed":4,"values":{"ground.friction":0.6,"sensors.contact_delay_s":0.01}})",
      R"({"run":11,"dir":"runs/00011","seed":5,"values":{"ground.friction":0.6,"sensors.contact_delay_s":0.01}})",
  };
  ASSERT_EQ(RunCount(spec), 12);
  ASSERT_EQ(runs.size(), expected.size());
  for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(ManifestLine(spec, runs[i]), expected[i]) << i;
  EXPECT_EQ(runs[5].combination, 2);
  EXPECT_EQ(runs[6].combination, 3);
}

// A range's inner points print as a person writes them; the ends are exactly as written.
TEST_F(SweepSpecTest, RangeStepsAreEvenAndReadable) {
  const SweepSpec spec = LoadSweepSpec(Sweep("vary:\n  - {key: ground.friction, range: [0.3, 1.0], steps: 8}\n"));
  std::vector<std::string> labels;
  for (const SweepValue& v : spec.parameters[0].values) labels.push_back(v.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"0.3", "0.4", "0.5", "0.6", "0.7", "0.8", "0.9", "1"}));
}

// The C++ standard fixes std::mt19937_64's sequence ([rand.predef]): with the default seed
// 5489 its first output is 14514284786278117030 and its 10000th 9981545732273789042. By hand
// (Python): (14514284786278117030 >> 11) * 2^-53 = 0.786820954868 (12 digits), and
// 0.02 * (9981545732273789042 >> 11) * 2^-53 = 0.0108220135677.
TEST_F(SweepSpecTest, RandomDrawsFollowTheStandardGenerator) {
  const std::vector<double> one = RandomDraws(5489, 0.0, 1.0, 1);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0], 0.786820954868);
  EXPECT_EQ(RandomDraws(5489, 2.0, 5.0, 1)[0], 4.3604628646);
  const std::vector<double> many = RandomDraws(5489, 0.0, 0.02, 10000);
  EXPECT_EQ(many.back(), 0.0108220135677);

  // Through the sweep file: the same seed draws the same values, another seed others.
  const auto draws = [&](int seed) {
    const SweepSpec spec = LoadSweepSpec(Sweep("vary:\n  - {key: sensors.contact_delay_s, random: [0.0, 0.02], draws: 5, seed: " +
                                               std::to_string(seed) + "}\n"));
    std::vector<double> v;
    for (const SweepValue& x : spec.parameters[0].values) {
      EXPECT_GE(x.number, 0.0);
      EXPECT_LE(x.number, 0.02);
      EXPECT_EQ(std::strtod(x.label.c_str(), nullptr), x.number) << x.label;
      v.push_back(x.number);
    }
    return v;
  };
  EXPECT_EQ(draws(5489), (std::vector<double>(many.begin(), many.begin() + 5)));
  EXPECT_EQ(draws(7), draws(7));
  EXPECT_NE(draws(7), draws(8));
}

// The generated scenario, as the loader reads it: the value at its key path, the run's seed
// in `seed` and in the seed keys, everything else from the base scenario.
TEST_F(SweepSpecTest, GeneratedScenariosLoadWithTheirValues) {
  SweepSpec spec = LoadSweepSpec(Sweep("seeds: [3, 4]\n"
                                       "vary:\n"
                                       "  - {key: ground.friction, values: [0.45]}\n"
                                       "  - key: disturbances[0].delta_v\n"
                                       "    values: [[0.0, 0.7, 0.0], [0.5, 0.0, 0.0]]\n"
                                       "  - {key: \"disturbances[0].t\", values: [0.15]}\n"
                                       "  - {key: controller, values: [stand]}\n"));
  SweepScenarios scenarios(&spec);
  const std::vector<SweepRun> runs = ExpandSweep(spec);
  ASSERT_EQ(runs.size(), 4u);
  scenarios.Validate(runs);
  const fs::path file = dir_ / "generated.yaml";
  std::ofstream(file) << scenarios.Text(runs[3]);
  const Scenario s = LoadScenario(file.string());
  EXPECT_EQ(s.seed, 4u);
  EXPECT_EQ(s.ground.friction, 0.45);
  ASSERT_EQ(s.disturbances.size(), 1u);
  EXPECT_EQ(s.disturbances[0].t_s, 0.15);
  EXPECT_EQ(s.disturbances[0].delta_v_W_mps[0], 0.5);
  EXPECT_EQ(s.disturbances[0].delta_v_W_mps[1], 0.0);
  EXPECT_EQ(s.duration_s, 0.2);
  EXPECT_EQ(s.name, "stand_short");
  EXPECT_EQ(spec.parameters[1].values[0].label, "[0.0, 0.7, 0.0]");
  EXPECT_EQ(ManifestLine(spec, runs[0]),
            R"({"run":0,"dir":"runs/00000","seed":3,"values":{"ground.friction":0.45,"disturbances[0].delta_v":[0.0,0.7,0.0],)"
            R"("disturbances[0].t":0.15,"controller":"stand"}})");
}

TEST_F(SweepSpecTest, WithoutSeedsTheBaseScenariosSeedRuns) {
  SweepSpec spec = LoadSweepSpec(Sweep("vary:\n  - {key: ground.friction, values: [0.5, 1.0]}\n"));
  SweepScenarios scenarios(&spec);
  EXPECT_EQ(spec.seed_lo, 1);
  EXPECT_EQ(spec.seed_hi, 1);
  EXPECT_EQ(ExpandSweep(spec).size(), 2u);
}

struct BadSweep {
  const char* name;
  const char* body;      // after "scenario: <base>\n"
  const char* key;       // the key the message names
  const char* problem;   // a part of the problem it must state
};

void PrintTo(const BadSweep& c, std::ostream* os) { *os << c.name; }

class BadSweepFile : public SweepSpecTest, public ::testing::WithParamInterface<BadSweep> {};

// Each bad file is rejected by LoadSweepSpec or, for what only the scenario loader knows, by
// the validation of the generated scenarios, with the sweep file and the key in the message.
TEST_P(BadSweepFile, NamesFileKeyAndProblem) {
  const BadSweep& c = GetParam();
  const std::string path = Sweep(c.body);
  try {
    SweepSpec spec = LoadSweepSpec(path);
    SweepScenarios scenarios(&spec);
    scenarios.Validate(ExpandSweep(spec));
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), path) << e.what();
    EXPECT_EQ(e.key(), c.key) << e.what();
    EXPECT_NE(e.problem().find(c.problem), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Files, BadSweepFile,
    ::testing::Values(
        BadSweep{"unknown_top_key", "sedes: [1, 2]\n", "sedes", "unknown key"},
        BadSweep{"unknown_parameter_key", "vary:\n  - {key: ground.friction, rnage: [0, 1]}\n", "vary[0].rnage", "unknown key"},
        BadSweep{"no_form", "vary:\n  - {key: ground.friction}\n", "vary[0].key", "exactly one of"},
        BadSweep{"two_forms", "vary:\n  - {key: ground.friction, values: [1], range: [0, 1], steps: 2}\n", "vary[0].key",
                 "exactly one of"},
        BadSweep{"steps_without_range", "vary:\n  - {key: ground.friction, values: [1], steps: 2}\n", "vary[0].steps",
                 "only with range"},
        BadSweep{"empty_values", "vary:\n  - {key: ground.friction, values: []}\n", "vary[0].values", "non-empty list"},
        BadSweep{"duplicate_value", "vary:\n  - {key: ground.friction, values: [0.5, 0.5]}\n", "vary[0].values[1]",
                 "duplicate value 0.5"},
        BadSweep{"range_inverted", "vary:\n  - {key: ground.friction, range: [1, 0.5], steps: 3}\n", "vary[0].range",
                 "lo < hi"},
        BadSweep{"one_step", "vary:\n  - {key: ground.friction, range: [0.5, 1], steps: 1}\n", "vary[0].steps",
                 "expected an integer in [2, 10000]"},
        BadSweep{"too_many_draws", "vary:\n  - {key: ground.friction, random: [0.5, 1], draws: 20000}\n",
                 "vary[0].draws", "expected an integer in [1, 10000]"},
        BadSweep{"too_many_runs", "seeds: [1, 1000]\nvary:\n  - {key: ground.friction, range: [0.1, 1], steps: 101}\n",
                 "vary", "more than 100000 runs"},
        BadSweep{"seeds_inverted", "seeds: [5, 2]\n", "seeds", "before the first"},
        BadSweep{"seed_negative", "seeds: [-1, 2]\n", "seeds", "expected an integer seed"},
        BadSweep{"bad_key_path", "vary:\n  - {key: \"ground..friction\", values: [1]}\n", "vary[0].key",
                 "not a scenario key path"},
        BadSweep{"varied_twice", "vary:\n  - {key: ground.friction, values: [1]}\n  - {key: ground.friction, values: [2]}\n",
                 "vary[1].key", "varied twice"},
        BadSweep{"vary_seed", "vary:\n  - {key: seed, values: [1, 2]}\n", "vary[0].key", "seeds: [first, last]"},
        // What only the scenario loader knows: keys it does not have, values it rejects.
        BadSweep{"no_such_block", "vary:\n  - {key: cargo.mass_kg, values: [0, 1]}\n", "vary[0].key",
                 "'cargo.mass_kg' names no scenario key (the scenario loader: cargo: unknown key)"},
        BadSweep{"no_such_key", "vary:\n  - {key: sensors.latency_ms, values: [10]}\n", "vary[0].key",
                 "'sensors.latency_ms' names no scenario key (the scenario loader: sensors.latency_ms: unknown key)"},
        BadSweep{"no_such_item_key", "vary:\n  - {key: \"disturbances[0].magnitude\", values: [1]}\n", "vary[0].key",
                 "names no scenario key"},
        BadSweep{"no_such_list_item", "vary:\n  - {key: \"disturbances[1].t\", values: [0.1]}\n", "vary[0].key",
                 "the base scenario has no disturbances[1]"},
        BadSweep{"value_rejected", "vary:\n  - {key: ground.friction, values: [0.5, -1]}\n", "vary[0]",
                 "value -1 of 'ground.friction' makes an invalid scenario (the scenario loader: ground.friction: value -1 out of range"},
        BadSweep{"combination_rejected", "vary:\n  - {key: duration_s, values: [0.2, 0.05]}\n", "vary",
                 "disturbances[0].t: 0.1 is outside"},
        BadSweep{"seed_key_unknown", "seed_keys: [terrain_seed]\n", "seed_keys[0]", "names no scenario key"}));

TEST(SweepBadFile, MissingAndNotYaml) {
  EXPECT_THROW(LoadSweepSpec("/nonexistent/sweep.yaml"), ConfigError);
  const std::string path = (fs::temp_directory_path() / "alphred_sweep_not_yaml.yaml").string();
  std::ofstream(path) << "vary: [\n";
  try {
    LoadSweepSpec(path);
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(e.problem().find("not valid YAML"), std::string::npos) << e.what();
  }
  fs::remove(path);
}

// Wilson's interval by hand: 0 of 20 gives [0, z^2 / (n + z^2)] = [0, 0.16112]; 10 of 20
// gives 0.5 ± z sqrt(0.25/20 + z^2/1600) / (1 + z^2/20) = [0.29930, 0.70070].
TEST(SweepHoldRates, WilsonIntervalMatchesTheClosedForm) {
  double lo = 0, hi = 0;
  Wilson95(0, 20, &lo, &hi);
  EXPECT_NEAR(lo, 0.0, 1e-12);
  EXPECT_NEAR(hi, 3.841458820694124 / 23.841458820694124, 1e-12);
  Wilson95(10, 20, &lo, &hi);
  EXPECT_NEAR(lo, 0.299298, 1e-6);
  EXPECT_NEAR(hi, 0.700702, 1e-6);
}

}  // namespace
}  // namespace alphred::app

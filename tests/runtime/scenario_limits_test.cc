// Every input the loader accepts runs to a clear end (issue 15): hostile but fair scenario
// files each fail at load, with the key named, before anything is allocated or simulated.
// One row per defect of the list that the loader now catches, plus the edges of the
// new ranges (the largest accepted value loads, the next one out fails).
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/config_error.h"
#include "core/yaml_reader.h"
#include "runtime/control_cycle.h"
#include "runtime/scenario.h"

namespace alphred {
namespace {

namespace fs = std::filesystem;

const std::string kRobot = std::string(ALPHRED_SOURCE_DIR) + "/robots/alphred2";

struct Case {
  const char* what;
  std::string yaml;
  const char* key;       // expected ConfigError::key(), "" for file-level errors
  const char* problem;   // a substring of ConfigError::problem()
};

std::string WriteTemp(const std::string& text) {
  static int n = 0;
  const fs::path p = fs::temp_directory_path() /
                     ("alphred_limits_" + std::to_string(::getpid()) + "_" + std::to_string(n++) + ".yaml");
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

// `commands:` with n entries, each a mode request (omni: always available), 0.01 s apart.
std::string ModeRequests(int n) {
  std::string yaml = "commands:\n";
  for (int k = 0; k < n; ++k) yaml += "  - {t: " + std::to_string(0.01 * k) + ", mode: omni}\n";
  return yaml;
}

std::vector<Case> Cases() {
  return {
      {"more mode requests than the record holds", ModeRequests(kMaxModeRequests + 1), "commands",
       "127 mode requests (entries with mode:); at most 126"},
      {"quoted number", "duration_s: \"1\"\n", "duration_s", "quoted string"},
      {"!!str tag", "duration_s: !!str 1\n", "duration_s", "tagged"},
      {"local tag", "duration_s: !foo 1\n", "duration_s", "tagged !foo"},
      {"hex seed", "seed: 0x10\n", "seed", "expected an integer"},
      {"octal seed", "seed: 0o10\n", "seed", "expected an integer"},
      {"quoted bool", "sensors: {imu_noise: \"true\"}\n", "sensors.imu_noise", "expected true or false"},
      {"payload model not a bool", "mpc: {payload_model: 3}\n", "mpc.payload_model", "expected true or false, got '3'"},
      {"list as key", "? [a]\n: 1\n", "", "a list used as a key (line 2"},
      {"map as key", "? {a: 1}\n: 1\n", "", "a mapping used as a key"},
      {"second document", "duration_s: 1\n---\nduration_s: 2\n", "", "2 YAML documents"},
      {"non-UTF-8 name", "name: \"\xff\xfe\"\n", "name", "not UTF-8"},
      {"escaping name", "name: ../../../escaped\n", "name", "not a plain file name"},
      {"dot name", "name: ..\n", "name", "not a plain file name"},
      {"below one tick", "duration_s: 1e-9\n", "duration_s", "shorter than one"},
      {"friction 1e300", "ground: {friction: 1e300}\n", "ground.friction", "out of range"},
      {"damping 1e-300", "ground: {contact_damping_ratio: 1e-300}\n", "ground.contact_damping_ratio", "out of range"},
      {"time constant below two steps", "ground: {contact_time_constant_s: 0.0015}\n",
       "ground.contact_time_constant_s", "out of range"},
      {"box 1e300", "terrain: [{type: box, pos: [0, 0, 0], size: [1e300, 1, 1]}]\n", "terrain[0].size",
       "out of range"},
      {"box far away", "terrain: [{type: box, pos: [1e17, 0, 0], size: [1, 1, 1]}]\n", "terrain[0].pos",
       "out of range"},
      {"slope top 1e300", "terrain: [{type: slope, x: 1, angle_deg: 10, top_m: 1e300}]\n", "terrain[0].top_m",
       "out of range"},
      {"1e12 blocks", "terrain: [{type: random_blocks, min: [-1000, -1000], max: [1000, 1000], size: 0.001, "
                      "height: [0.01, 0.02]}]\n",
       "terrain[0].min", "out of range"},
      {"blocks over the count limit", "terrain: [{type: random_blocks, min: [-50, -50], max: [50, 50], size: 0.1, "
                                      "height: [0.01, 0.02]}]\n",
       "terrain[0].size", "blocks over [min, max]"},
      {"blocks that never advance", "terrain: [{type: random_blocks, min: [1e17, 0], max: [2e17, 1], size: 0.2, "
                                    "height: [0.01, 0.02]}]\n",
       "terrain[0].min", "out of range"},
      {"1e6 m/s impulse", "disturbances: [{t: 0.5, type: impulse, delta_v: [1e6, 0, 0]}]\n",
       "disturbances[0].delta_v", "out of range"},
      {"5e5 N push", "disturbances: [{t: 0.5, type: push, force: [5e5, 0, 0], duration_s: 0.1}]\n",
       "disturbances[0].force", "out of range"},
      {"estimator at 1e8 Hz", "estimator_rate_hz: 1e8\n", "estimator_rate_hz", "out of range"},
      {"log at 2 kHz", "log_rate_hz: 2000\n", "log_rate_hz", "out of range"},
      {"gyro noise 1e300", "sensors: {gyro_noise_radps: 1e300}\n", "sensors.gyro_noise_radps", "out of range"},
      {"command at 1e3 m/s", "commands: [{t: 0, vx: 1000}]\n", "commands[0].vx", "out of range"},
      {"mpc weight 1e300", "mpc: {weights: {force: 1e300}}\n", "mpc.weights.force", "out of range"},
      {"mpc dt below a tick", "mpc: {dt_s: 1e-6}\n", "mpc.dt_s", "out of range"},
      {"gait phase 1e-9 s", "gait: {name: trot, stance_s: 1e-9}\n", "gait.stance_s", "out of range"},
  };
}

// The mode-request capacity is a limit, not an off-by-one: kMaxModeRequests load (the
// hostile-input case above has one more).
TEST(ScenarioLimits, AsManyModeRequestsAsTheRecordHoldsLoad) {
  const std::string path = WriteTemp("robot: " + kRobot + "\n" + ModeRequests(kMaxModeRequests));
  const Scenario s = LoadScenario(path);
  int requests = 0;
  for (const Command& c : s.commands) requests += c.has_mode ? 1 : 0;
  EXPECT_EQ(requests, kMaxModeRequests);
  fs::remove(path);
}

TEST(ScenarioLimits, EveryHostileInputFailsAtLoadWithItsKey) {
  for (const Case& c : Cases()) {
    const std::string path = WriteTemp("robot: " + kRobot + "\n" + c.yaml);
    try {
      LoadScenario(path);
      ADD_FAILURE() << c.what << ": loaded without error";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.file(), path) << c.what;
      EXPECT_EQ(e.key(), c.key) << c.what << ": " << e.what();
      EXPECT_NE(e.problem().find(c.problem), std::string::npos) << c.what << ": " << e.what();
    }
    fs::remove(path);
  }
}

// The ranges' edges: the limit itself is accepted, so the checks bound, not forbid.
TEST(ScenarioLimits, ValuesAtTheLimitsLoad) {
  const std::string path = WriteTemp("robot: " + kRobot +
                                     "\nduration_s: 0.001\nestimator_rate_hz: 1000\nground: {friction: 10, "
                                     "contact_time_constant_s: 0.002}\nmpc: {rate_hz: 1000}\nterrain: [{type: "
                                     "random_blocks, min: [0, 0], max: [19.8, 19.8], size: 0.1, height: [0.01, "
                                     "0.02]}]\ncommands: [{t: 0, vx: 10, yaw_rate: -10}]\n");
  const Scenario s = LoadScenario(path);
  EXPECT_DOUBLE_EQ(s.duration_s, 0.001);
  EXPECT_DOUBLE_EQ(s.ground.friction, 10.0);
  EXPECT_DOUBLE_EQ(s.mpc.rate_hz, 1000.0);
  EXPECT_DOUBLE_EQ(s.commands[0].vx_mps, 10.0);
  fs::remove(path);
}

TEST(ScenarioLimits, ASizeLimitRefusesEndlessFilesBeforeParsing) {
  try {
    LoadScenario("/dev/zero");
    ADD_FAILURE() << "/dev/zero loaded";
  } catch (const ConfigError& e) {
    EXPECT_NE(e.problem().find("larger than"), std::string::npos) << e.what();
  }
  // A file one byte over the limit, made of valid YAML comments: refused for its size alone.
  const std::string path = WriteTemp(std::string(kMaxConfigFileBytes + 1, '#'));
  try {
    LoadScenario(path);
    ADD_FAILURE() << "an oversized file loaded";
  } catch (const ConfigError& e) {
    EXPECT_NE(e.problem().find("larger than"), std::string::npos) << e.what();
  }
  fs::remove(path);
}

TEST(ScenarioLimits, TooManyCommandsOrTerrainItemsAreNamed) {
  std::string commands = "robot: " + kRobot + "\nduration_s: 3600\ncommands:\n";
  for (int i = 0; i <= 100000; ++i) commands += "- {t: " + std::to_string(i * 0.01) + "}\n";
  const std::string path = WriteTemp(commands);
  try {
    LoadScenario(path);
    ADD_FAILURE() << "100001 commands loaded";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "commands") << e.what();
  }
  fs::remove(path);
  std::string terrain = "robot: " + kRobot + "\nterrain:\n";
  for (int i = 0; i <= 1000; ++i) terrain += "- {type: step, x: 50, height: 0.01}\n";
  const std::string tpath = WriteTemp(terrain);
  try {
    LoadScenario(tpath);
    ADD_FAILURE() << "1001 terrain items loaded";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "terrain") << e.what();
  }
  fs::remove(tpath);
}

TEST(Utf8, AcceptsTextAndRejectsMalformedBytes) {
  EXPECT_TRUE(IsValidUtf8("trot"));
  EXPECT_TRUE(IsValidUtf8("\xc3\xa9t\xc3\xa9"));              // été
  EXPECT_TRUE(IsValidUtf8("\xf0\x9f\xa6\xbe"));                // U+1F9BE
  EXPECT_FALSE(IsValidUtf8("\xff"));
  EXPECT_FALSE(IsValidUtf8("\xc3"));                           // truncated
  EXPECT_FALSE(IsValidUtf8("\xc0\xaf"));                       // overlong '/'
  EXPECT_FALSE(IsValidUtf8("\xed\xa0\x80"));                   // a UTF-16 surrogate
  EXPECT_FALSE(IsValidUtf8("\xf4\x90\x80\x80"));               // past U+10FFFF
}

}  // namespace
}  // namespace alphred

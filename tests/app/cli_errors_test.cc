// Bad input through the command line (issue 2 item 6): every bad scenario gets exit status 2,
// one line on stderr naming the file, the key and the problem, and nothing in the output
// folder (nor a default out/ in the working directory). Also bad command lines and --help.
#include <string>
#include <vector>

#include "app_test_util.h"

namespace alphred::app_test {
namespace {

struct BadFile {
  const char* name;      // test name
  const char* path;      // relative to the checkout
  const char* key;       // the key the message names; empty for whole-file problems
  const char* problem;   // what it must say about it (a prefix of the rest of the line; "" for any)
};

void PrintTo(const BadFile& c, std::ostream* os) { *os << c.name; }

class BadScenarioCli : public ScratchTest, public ::testing::WithParamInterface<BadFile> {};

TEST_P(BadScenarioCli, ExitTwoOneLineNothingWritten) {
  const BadFile& c = GetParam();
  const std::string path = kSource + "/" + c.path;
  ASSERT_TRUE(fs::exists(path)) << path;
  const fs::path out = dir_ / "out";
  const RunResult r = RunAlphred({"run", path, "--out", out.string()}, cwd(), io());
  EXPECT_EQ(r.exit_status, 2) << Describe(r);
  EXPECT_EQ(LineCount(r.err), 1) << Describe(r);
  EXPECT_TRUE(!r.err.empty() && r.err.back() == '\n') << Describe(r);
  // "FILE: KEY: PROBLEM", after the command's own prefix.
  const std::string key_part = std::string(c.key).empty() ? "" : std::string(c.key) + ": ";
  const std::string expected = path + ": " + key_part + c.problem;
  EXPECT_NE(r.err.find(expected), std::string::npos) << "expected stderr to contain\n  " << expected
                                                     << "\n" << Describe(r);
  EXPECT_TRUE(FolderMissingOrEmpty(out)) << out;
  EXPECT_TRUE(fs::is_empty(cwd())) << "the run wrote into its working directory";
  EXPECT_TRUE(r.out.empty()) << Describe(r);
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, BadScenarioCli,
    ::testing::Values(
        BadFile{"misspelled_key", "tests/runtime/data/bad/misspelled_key.yaml", "durration_s", "unknown key"},
        BadFile{"nested_misspelled_key", "tests/runtime/data/bad/nested_misspelled_key.yaml", "mpc.horizn",
                "unknown key"},
        BadFile{"wrong_type", "tests/runtime/data/bad/duration_not_number.yaml", "duration_s",
                "expected a number, got 'abc'"},
        BadFile{"wrong_type_bool", "tests/runtime/data/bad/sensor_wrong_type.yaml", "sensors.imu_noise",
                "expected true or false, got 'maybe'"},
        BadFile{"negative_duration", "tests/runtime/data/bad/duration_negative.yaml", "duration_s",
                "must be positive, got -2"},
        BadFile{"unknown_robot", "tests/runtime/data/bad/unknown_robot.yaml", "robot", "unknown robot 'xyz'"},
        BadFile{"unknown_gait", "tests/runtime/data/bad/unknown_gait.yaml", "gait.name",
                "unknown value 'gallop'"},
        BadFile{"commands_out_of_order", "tests/runtime/data/bad/commands_out_of_order.yaml", "commands[2].t",
                "1 is not after commands[1].t = 1.5"},
        BadFile{"not_yaml", "tests/runtime/data/bad/not_yaml.yaml", "", "not valid YAML (line 3)"},
        BadFile{"not_a_mapping", "tests/runtime/data/bad/not_a_mapping.yaml", "",
                "expected a mapping at the top level"},
        BadFile{"folder", "tests/runtime/data/bad", "", "is a folder, not a scenario file"},
        // Full, otherwise runnable scenarios (copies of stand.yaml with one fault), so a
        // loader that stopped at the first good-looking part would start a run.
        BadFile{"stand_misspelled_key", "tests/app/data/bad/stand_misspelled_key.yaml", "estimater",
                "unknown key"},
        BadFile{"stand_wrong_type", "tests/app/data/bad/stand_wrong_type.yaml", "duration_s",
                "expected a number, got 'five'"},
        BadFile{"stand_negative_duration", "tests/app/data/bad/stand_negative_duration.yaml", "duration_s",
                "must be positive, got -5"},
        BadFile{"stand_unknown_robot", "tests/app/data/bad/stand_unknown_robot.yaml", "robot",
                "unknown robot 'alphred3'"},
        BadFile{"stand_unknown_gait", "tests/app/data/bad/stand_unknown_gait.yaml", "gait.name",
                "unknown value 'canter'"},
        BadFile{"stand_commands_out_of_order", "tests/app/data/bad/stand_commands_out_of_order.yaml",
                "commands[3].t", "2 is not after commands[2].t = 3"},
        // problem "" accepts any wording: these only pin the file and the key.
        BadFile{"stand_duplicate_key", "tests/app/data/bad/stand_duplicate_key.yaml", "duration_s", ""},
        BadFile{"stand_empty_value", "tests/app/data/bad/stand_empty_value.yaml", "duration_s", ""},
        BadFile{"stand_disturbance_unknown_key", "tests/app/data/bad/stand_disturbance_unknown_key.yaml",
                "disturbances[1].forse", "unknown key"}),
    [](const ::testing::TestParamInfo<BadFile>& info) { return std::string(info.param.name); });

class CommandLine : public ScratchTest {};

TEST_F(CommandLine, BadScenarioWithVideoAndPlotsWritesNothing) {
  const std::string path = kData + "/bad/stand_unknown_gait.yaml";
  const fs::path out = dir_ / "out";
  const RunResult r = RunAlphred({"run", path, "--video", "--plots", "--out", out.string()}, cwd(), io());
  EXPECT_EQ(r.exit_status, 2) << Describe(r);
  EXPECT_EQ(LineCount(r.err), 1) << Describe(r);
  EXPECT_TRUE(FolderMissingOrEmpty(out)) << out;
  EXPECT_TRUE(fs::is_empty(cwd()));
}

TEST_F(CommandLine, OutThatIsAFileIsBadInput) {
  const fs::path out = dir_ / "a_file";
  std::ofstream(out) << "not a folder\n";
  const RunResult r = RunAlphred({"run", kStandScenario, "--out", out.string()}, cwd(), io());
  EXPECT_EQ(r.exit_status, 2) << Describe(r);
  EXPECT_NE(r.err.find(out.string()), std::string::npos) << Describe(r);
  EXPECT_EQ(ReadFile(out), "not a folder\n");
}

TEST_F(CommandLine, MissingScenarioFileIsBadInput) {
  const std::string path = kData + "/no_such_scenario.yaml";
  const fs::path out = dir_ / "out";
  const RunResult r = RunAlphred({"run", path, "--out", out.string()}, cwd(), io());
  EXPECT_EQ(r.exit_status, 2) << Describe(r);
  EXPECT_EQ(LineCount(r.err), 1) << Describe(r);
  EXPECT_NE(r.err.find(path + ": no such file"), std::string::npos) << Describe(r);
  EXPECT_TRUE(FolderMissingOrEmpty(out));
  EXPECT_TRUE(fs::is_empty(cwd()));
}

TEST_F(CommandLine, NoScenarioArgumentIsBadInput) {
  const RunResult r = RunAlphred({"run"}, cwd(), io());
  EXPECT_EQ(r.exit_status, 2) << Describe(r);
  EXPECT_NE(r.err.find("no scenario"), std::string::npos) << Describe(r);
  EXPECT_TRUE(fs::is_empty(cwd()));
}

TEST_F(CommandLine, UnknownRunOptionIsBadInput) {
  const fs::path out = dir_ / "out";
  const RunResult r = RunAlphred({"run", kStandScenario, "--frobnicate", "--out", out.string()}, cwd(), io());
  EXPECT_EQ(r.exit_status, 2) << Describe(r);
  EXPECT_NE(r.err.find("--frobnicate"), std::string::npos) << Describe(r);
  EXPECT_TRUE(FolderMissingOrEmpty(out));
  EXPECT_TRUE(fs::is_empty(cwd()));
}

TEST_F(CommandLine, OutWithoutFolderIsBadInput) {
  const RunResult r = RunAlphred({"run", kStandScenario, "--out"}, cwd(), io());
  EXPECT_EQ(r.exit_status, 2) << Describe(r);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << Describe(r);
  EXPECT_TRUE(fs::is_empty(cwd()));
}

TEST_F(CommandLine, TwoScenariosAreBadInput) {
  const RunResult r = RunAlphred({"run", kStandScenario, kStandScenario}, cwd(), io());
  EXPECT_EQ(r.exit_status, 2) << Describe(r);
  EXPECT_TRUE(fs::is_empty(cwd()));
}

TEST_F(CommandLine, NoCommandOrUnknownCommandIsBadInput) {
  const RunResult none = RunAlphred({}, cwd(), io());
  EXPECT_EQ(none.exit_status, 2) << Describe(none);
  EXPECT_NE(none.err.find("usage:"), std::string::npos) << Describe(none);
  const RunResult unknown = RunAlphred({"fly"}, cwd(), io());
  EXPECT_EQ(unknown.exit_status, 2) << Describe(unknown);
  EXPECT_NE(unknown.err.find("fly"), std::string::npos) << Describe(unknown);
}

TEST_F(CommandLine, UnknownOptionsOfOtherCommandsAreBadInput) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"plot", "--frobnicate"}, {"plot"}, {"plot", (dir_ / "nothing_here").string()},
        {"bench", "sim", "--frobnicate"}, {"bench", "warp_drive"}, {"view"}}) {
    const RunResult r = RunAlphred(args, cwd(), io());
    std::string joined;
    for (const std::string& a : args) joined += a + " ";
    EXPECT_EQ(r.exit_status, 2) << "alphred " << joined << "\n" << Describe(r);
    EXPECT_FALSE(r.err.empty()) << "alphred " << joined << ": no message";
  }
  EXPECT_TRUE(fs::is_empty(cwd()));
}

TEST_F(CommandLine, HelpOfEveryCommandExitsZeroWithUsage) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--help"}, {"run", "--help"}, {"plot", "--help"}, {"view", "--help"},
        {"bench", "--help"}, {"report", "--help"}, {"bench", "sim", "--help"}, {"bench", "mpc", "--help"},
        {"bench", "plan", "--help"}, {"bench", "perception", "--help"}, {"help"}, {"-h"}, {"run", "-h"}}) {
    const RunResult r = RunAlphred(args, cwd(), io());
    std::string what = "alphred";
    for (const std::string& a : args) what += " " + a;
    EXPECT_EQ(r.exit_status, 0) << what << "\n" << Describe(r);
    EXPECT_EQ(r.out.rfind("usage: alphred", 0), 0u) << what << " should print its usage first\n" << Describe(r);
    if (args.size() > 1) {
      // The usage line names the command (and the part): "usage: alphred bench sim [OPTIONS]".
      std::string command = "usage: alphred";
      for (std::size_t i = 0; i + 1 < args.size(); ++i) command += " " + args[i];
      EXPECT_EQ(r.out.rfind(command, 0), 0u) << what << "\n" << Describe(r);
    }
  }
  EXPECT_TRUE(fs::is_empty(cwd()));
}

// Every command, and every part of bench: an unknown option, a value option without its value,
// an option where a value belongs and an empty value are refused before any work starts: exit
// status 2, one line on stderr naming the option, nothing on stdout, nothing written.
struct BadCommandLine {
  std::vector<std::string> args;
  std::string names;   // what the line must contain
};

TEST_F(CommandLine, EveryCommandRefusesBadArgumentsInOneLine) {
  const std::string S = kStandScenario;
  const std::string run_dir = (dir_ / "no_run_here").string();
  const std::vector<BadCommandLine> cases = {
      {{"--bogus"}, "--bogus"},
      {{"fly"}, "fly"},
      {{"run", S, "--bogus"}, "--bogus"},
      {{"run", S, "--out"}, "--out"},
      {{"run", S, "--out", "--plots"}, "--out"},
      {{"run", S, "--out", "-x"}, "--out"},
      {{"run", S, "--out", ""}, "--out"},
      {{"run", ""}, "scenario"},
      {{"run"}, "no scenario"},
      {{"run", S, S}, S},
      {{"run", "--video", "--bogus", S}, "--bogus"},
      {{"plot", run_dir, "--bogus"}, "--bogus"},
      {{"plot", run_dir, "--out"}, "--out"},
      {{"plot", run_dir, "--out", "--bogus"}, "--out"},
      {{"plot", run_dir, "--out", ""}, "--out"},
      {{"plot"}, "no log"},
      {{"view", S, "--bogus"}, "--bogus"},
      {{"view"}, "no scenario"},
      {{"view", S, S}, S},
      {{"report", "--bogus"}, "--bogus"},
      {{"report", "--out"}, "--out"},
      {{"report", "--out", "--scenarios", "x"}, "--out"},
      {{"report", "--scenarios"}, "--scenarios"},
      {{"report", "--scenarios", ""}, "--scenarios"},
      {{"report", "extra"}, "extra"},
      {{"bench"}, "no part"},
      {{"bench", "--bogus"}, "--bogus"},
      {{"bench", "warp_drive"}, "warp_drive"},
      {{"bench", "sim", "--bogus"}, "--bogus"},
      {{"bench", "sim", "--scenario"}, "--scenario"},
      {{"bench", "sim", "--scenario", "--json"}, "--scenario"},
      {{"bench", "sim", "--samples", "3"}, "--samples"},
      {{"bench", "mpc", "--bogus"}, "--bogus"},
      {{"bench", "mpc", "--samples"}, "--samples"},
      {{"bench", "mpc", "--samples", "0"}, "--samples"},
      {{"bench", "mpc", "--samples", "-3"}, "--samples"},
      {{"bench", "mpc", "--samples", "many"}, "--samples"},
      {{"bench", "mpc", "--samples", "--json"}, "--samples"},
      {{"bench", "mpc", "--scenario", ""}, "--scenario"},
      {{"bench", "mpc", "--repeat", "0"}, "--repeat"},
      {{"bench", "mpc", "--repeat", "17"}, "--repeat"},
      {{"bench", "mpc", "--repeat", "x"}, "--repeat"},
      {{"bench", "mpc", "--callgrind-inputs", "5-2"}, "--callgrind-inputs"},
      {{"bench", "mpc", "--callgrind-inputs", "x"}, "--callgrind-inputs"},
      {{"bench", "plan", "--bogus"}, "--bogus"},
      {{"bench", "plan", "--samples"}, "--samples"},
      {{"bench", "plan", "--scenario"}, "--scenario"},
      {{"bench", "perception", "--bogus"}, "--bogus"},
      {{"bench", "perception", "--scenario"}, "--scenario"},
      {{"bench", "perception", "--scenario", "--json"}, "--scenario"},
  };
  for (const BadCommandLine& c : cases) {
    const RunResult r = RunAlphred(c.args, cwd(), io());
    std::string what = "alphred";
    for (const std::string& a : c.args) what += " '" + a + "'";
    EXPECT_EQ(r.exit_status, 2) << what << "\n" << Describe(r);
    EXPECT_EQ(LineCount(r.err), 1) << what << "\n" << Describe(r);
    EXPECT_NE(r.err.find(c.names), std::string::npos) << what << ": should name " << c.names << "\n" << Describe(r);
    EXPECT_TRUE(r.out.empty()) << what << "\n" << Describe(r);
  }
  EXPECT_TRUE(fs::is_empty(cwd()));
  EXPECT_FALSE(fs::exists(run_dir));
}

}  // namespace
}  // namespace alphred::app_test

// Bad input found before the work, not after it (issue 15 items 5, 8, 16, 17): each command
// here ends at once with one line and exit status 2, and nothing aborts. References: the
// exit status and the message the OS or the loader gives for the path.
#include "app_test_util.h"

namespace alphred::app_test {
namespace {

using EarlyErrors = ScratchTest;

void ExpectOneLineExit2(const RunResult& r, const std::string& says) {
  EXPECT_EQ(r.exit_status, 2) << Describe(r);
  EXPECT_EQ(r.signal, 0) << Describe(r);
  EXPECT_EQ(LineCount(r.err), 1) << Describe(r);
  EXPECT_NE(r.err.find(says), std::string::npos) << Describe(r);
}

TEST_F(EarlyErrors, ReportIntoAMissingFolderFailsBeforeAnySimulation) {
  const RunResult r = RunAlphred({"report", "--out", "/nonexistent/x.md"}, cwd(), io());
  ExpectOneLineExit2(r, "cannot write into '/nonexistent/'");
  EXPECT_EQ(r.out, "") << "a simulation ran first";
}

TEST_F(EarlyErrors, RunIntoAFolderThatCannotExistFailsBeforeTheRun) {
  std::ofstream(cwd() / "a_file") << "x";
  const RunResult r = RunAlphred({"run", kStandScenario, "--out", (cwd() / "a_file" / "sub").string()}, cwd(), io());
  ExpectOneLineExit2(r, "--out: cannot create folder");
  EXPECT_EQ(r.out, "");
}

TEST_F(EarlyErrors, BenchPlanRejectsAMissingScenarioFirst) {
  const RunResult r = RunAlphred({"bench", "plan", "--scenario", "/nonexistent.yaml"}, cwd(), io());
  ExpectOneLineExit2(r, "/nonexistent.yaml: no such file");
  EXPECT_EQ(r.out, "") << "benchmarks ran first";
}

// Issue 15 item 4: `bench mpc --samples 2000000000` grew to 7.8 GB before the cap.
TEST_F(EarlyErrors, BenchSampleCountsAreCappedBeforeAnyWork) {
  const RunResult mpc = RunAlphred({"bench", "mpc", "--samples", "100001"}, cwd(), io());
  ExpectOneLineExit2(mpc, "at most 100000, got 100001");
  EXPECT_EQ(mpc.out, "") << "benchmarks ran first";
  const RunResult plan = RunAlphred({"bench", "plan", "--samples", "2000000000"}, cwd(), io());
  ExpectOneLineExit2(plan, "at most 10000, got 2000000000");
  EXPECT_EQ(plan.out, "");
}

TEST_F(EarlyErrors, AListUsedAsAKeyIsBadInputForEveryCommandThatLoadsAScenario) {
  const fs::path bad = cwd() / "bad.yaml";
  std::ofstream(bad) << "? [a]\n: 1\n";
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"run", bad.string()}, {"bench", "mpc", "--scenario", bad.string()},
        {"bench", "sim", "--scenario", bad.string()}, {"bench", "perception", "--scenario", bad.string()}}) {
    const RunResult r = RunAlphred(args, cwd(), io());
    ExpectOneLineExit2(r, "a list used as a key (line 1");
  }
}

TEST_F(EarlyErrors, PlotOfALogWithoutThePlottedColumnsFails) {
  const fs::path log = cwd() / "log.csv";
  std::ofstream(log) << "t_s,a\n0,1\n0.1,2\n";
  const RunResult r = RunAlphred({"plot", log.string(), "--out", (cwd() / "plots").string()}, cwd(), io());
  ExpectOneLineExit2(r, "has none of the plotted columns");
  EXPECT_TRUE(FolderMissingOrEmpty(cwd() / "plots"));
}

}  // namespace
}  // namespace alphred::app_test

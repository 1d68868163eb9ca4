// `alphred sweep` through the binary with the local executor (issue 16 acceptance 2 and 4):
// bad sweep files, the dry run, hold rates against the runs' own summaries, a crashed run,
// and a 200-run sweep killed half-way and restarted, which runs only the rest.
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <thread>

#include "sweep_test_util.h"

namespace alphred::app_test {
namespace {

class SweepCli : public ScratchTest {};

// Each run's outcome from its own summary.json and exit_status, read here with the tests'
// independent JSON parser.
std::string OutcomeFromFolder(const fs::path& run_dir) {
  if (!fs::is_regular_file(run_dir / "summary.json")) return "crashed";
  const Json s = JsonParser::Parse(ReadFile(run_dir / "summary.json"));
  const std::string code = ReadFile(run_dir / "exit_status");
  if (s.Find("fell")->b) return code == "1\n" ? "fell" : "crashed";
  return code == "0\n" ? "held" : "crashed";
}

TEST_F(SweepCli, BadSweepFilesExitTwoAndWriteNothing) {
  struct Case {
    std::string body, key, problem;
  };
  const std::vector<Case> cases = {
      {"vary:\n  - {key: cargo.mass_kg, values: [0, 1]}\n", "vary[0].key",
       "'cargo.mass_kg' names no scenario key (the scenario loader: cargo: unknown key)"},
      {"vary:\n  - {key: ground.friction, values: [0.5, 0]}\n", "vary[0]", "value 0 of 'ground.friction' makes an invalid scenario"},
      {"vary:\n  - {key: ground.friction, vaules: [0.5]}\n", "vary[0].vaules", "unknown key"},
      {"seeds: [1, 2000]\nvary:\n  - {key: ground.friction, range: [0.1, 1], steps: 60}\n", "vary", "the sweep has more than 100000 runs"},
  };
  for (const Case& c : cases) {
    const fs::path sweep = io() / "bad.yaml";
    std::ofstream(sweep) << "scenario: " << kSweepBase << "\n" << c.body;
    const fs::path out = dir_ / "out";
    const RunResult r = RunAlphred({"sweep", sweep.string(), "--out", out.string()}, cwd(), io());
    EXPECT_EQ(r.exit_status, 2) << Describe(r);
    EXPECT_EQ(LineCount(r.err), 1) << Describe(r);
    const std::string expected = sweep.string() + ": " + c.key + ": " + c.problem;
    EXPECT_NE(r.err.find(expected), std::string::npos) << "expected\n  " << expected << "\n" << Describe(r);
    EXPECT_FALSE(fs::exists(out)) << c.body;
    EXPECT_TRUE(fs::is_empty(cwd())) << c.body;
  }
  const RunResult missing = RunAlphred({"sweep", "no_such_sweep.yaml"}, cwd(), io());
  EXPECT_EQ(missing.exit_status, 2) << Describe(missing);
  EXPECT_NE(missing.err.find("no_such_sweep.yaml: no such file"), std::string::npos) << Describe(missing);
  const RunResult usage = RunAlphred({"sweep", "x.yaml", "--executor", "cloud"}, cwd(), io());
  EXPECT_EQ(usage.exit_status, 2) << Describe(usage);
  EXPECT_TRUE(fs::is_empty(cwd()));
}

TEST_F(SweepCli, DryRunPrintsThePlanAndWritesNothing) {
  const std::string sweep = WriteSweep(io() / "sweep.yaml", 3);
  const fs::path out = dir_ / "out";
  const RunResult r = RunAlphred({"sweep", sweep, "--dry-run", "--out", out.string()}, cwd(), io());
  ASSERT_EQ(r.exit_status, 0) << Describe(r);
  EXPECT_NE(r.out.find("12 runs: 0 complete"), std::string::npos) << Describe(r);
  EXPECT_NE(r.out.find(R"({"run":0,"dir":"runs/00000","seed":1,"values":{"ground.friction":0.5,"disturbances[0].delta_v":[0.0,0.0,0.0]}})"),
            std::string::npos)
      << Describe(r);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(fs::is_empty(cwd()));
}

// 2 frictions x 2 impulses x 3 seeds; the hold-rate counts are recomputed here from the runs'
// own folders, and every row of results.csv says what its folder says.
TEST_F(SweepCli, ResultsAndHoldRatesAgreeWithTheRunFolders) {
  const std::string sweep = WriteSweep(io() / "sweep.yaml", 3);
  const fs::path out = dir_ / "out";
  const RunResult r = RunAlphred({"sweep", sweep, "--out", out.string(), "--jobs", "2"}, cwd(), io());
  ASSERT_EQ(r.exit_status, 0) << Describe(r);
  const TextTable t = ReadTextCsv(out / "results.csv");
  ASSERT_EQ(t.rows.size(), 12u);
  std::map<std::string, std::pair<int, int>> by_impulse;   // label -> (held, runs)
  int held = 0;
  for (const auto& row : t.rows) {
    const std::string dir = row[Column(t, "dir")];
    const std::string outcome = OutcomeFromFolder(out / dir);
    EXPECT_EQ(row[Column(t, "outcome")], outcome) << dir;
    EXPECT_EQ(row[Column(t, "hold")], outcome == "held" ? "true" : "false") << dir;
    const Json s = JsonParser::Parse(ReadFile(out / dir / "summary.json"));
    EXPECT_EQ(row[Column(t, "seed")], std::to_string(static_cast<int>(s.Find("seed")->num))) << dir;
    auto& c = by_impulse[row[Column(t, "disturbances[0].delta_v")]];
    c.first += outcome == "held";
    ++c.second;
    held += outcome == "held";
  }
  // The toppling impulse makes half the runs fall: the table is not all one outcome.
  EXPECT_EQ(held, 6);
  const Json h = JsonParser::Parse(ReadFile(out / "hold_rates.json"));
  EXPECT_EQ(h.Find("runs")->num, 12);
  EXPECT_EQ(h.Find("held")->num, held);
  const Json& impulse = h.Find("parameters")->arr[1];
  EXPECT_EQ(impulse.Find("key")->str, "disturbances[0].delta_v");
  for (const Json& v : impulse.Find("values")->arr) {
    const auto& c = by_impulse[v.Find("label")->str];
    EXPECT_EQ(v.Find("held")->num, c.first) << v.Find("label")->str;
    EXPECT_EQ(v.Find("runs")->num, c.second);
    EXPECT_DOUBLE_EQ(v.Find("hold_rate")->num, static_cast<double>(c.first) / c.second);
  }
  EXPECT_EQ(h.Find("pairs")->arr.size(), 1u);
  // results.jsonl: one object per run, in run order.
  std::istringstream lines(ReadFile(out / "results.jsonl"));
  int n = 0;
  for (std::string line; std::getline(lines, line); ++n) {
    const Json j = JsonParser::Parse(line);
    EXPECT_EQ(j.Find("run")->num, n);
    EXPECT_EQ(j.Find("outcome")->str, t.rows[n][Column(t, "outcome")]);
  }
  EXPECT_EQ(n, 12);
  // The plots: one per parameter, a heat map for the pair; PNG files.
  for (const char* png : {"hold_rate_ground_friction.png", "hold_rate_disturbances_0__delta_v.png",
                          "hold_rate_ground_friction__disturbances_0__delta_v.png"}) {
    const std::string head = ReadFile(out / "plots" / png).substr(0, 8);
    EXPECT_EQ(head, std::string("\x89PNG\r\n\x1a\n", 8)) << png;
  }
  EXPECT_NE(r.out.find("disturbances[0].delta_v"), std::string::npos);
}

// A run that cannot write its summary (a folder is in the way) exits 1 with no summary: it is
// reported as crashed, and the sweep goes on and exits 0.
TEST_F(SweepCli, CrashedRunIsReportedNotFatal) {
  const std::string sweep = WriteSweep(io() / "sweep.yaml", 1);
  const fs::path out = dir_ / "out";
  ASSERT_EQ(RunAlphred({"sweep", sweep, "--out", out.string()}, cwd(), io()).exit_status, 0);
  fs::remove(out / "runs/00002/summary.json");
  fs::create_directories(out / "runs/00002/summary.json/blocked");
  const RunResult r = RunAlphred({"sweep", sweep, "--out", out.string()}, cwd(), io());
  ASSERT_EQ(r.exit_status, 0) << Describe(r);
  EXPECT_NE(r.out.find("ran 1 runs (1 crashed), 3 were complete"), std::string::npos) << Describe(r);
  const TextTable t = ReadTextCsv(out / "results.csv");
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.rows[2][Column(t, "outcome")], "crashed");
  EXPECT_EQ(t.rows[2][Column(t, "exit_status")], "1");
  const Json h = JsonParser::Parse(ReadFile(out / "hold_rates.json"));
  EXPECT_EQ(h.Find("crashed")->num, 1);
}

struct SummaryStamp {
  ino_t inode;
  long long mtime_ns;
};

std::map<std::string, SummaryStamp> CompleteSummaries(const fs::path& runs) {
  std::map<std::string, SummaryStamp> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(runs, ec)) {
    struct stat st;
    if (stat((e.path() / "summary.json").c_str(), &st) == 0 && S_ISREG(st.st_mode))
      out[e.path().filename().string()] = {st.st_ino, st.st_mtim.tv_sec * 1000000000LL + st.st_mtim.tv_nsec};
  }
  return out;
}

// Issue 16 acceptance: 200 runs on 2 cores, killed half-way (SIGKILL to the sweep's process
// group: the sweep and its runs) and restarted, it runs only the rest. Checked by the count it
// reports and, independently, by the summaries: every summary present after the kill is the
// same file (inode and mtime) afterwards, and every other run has one now.
TEST_F(SweepCli, KilledHalfWayResumesOnlyTheRest) {
  const std::string sweep = WriteSweep(io() / "sweep.yaml", 50);
  const fs::path out = dir_ / "out";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    setpgid(0, 0);
    const int devnull = open("/dev/null", O_RDWR);
    dup2(devnull, 0);
    dup2(devnull, 1);
    dup2(devnull, 2);
    execl(kBinary.c_str(), kBinary.c_str(), "sweep", sweep.c_str(), "--out", out.c_str(), "--jobs", "2", nullptr);
    _exit(127);
  }
  setpgid(pid, pid);
  // Bounded: 200 short runs take well under a minute on 2 cores; 5 minutes means a hang.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  std::size_t seen = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    seen = CompleteSummaries(out / "runs").size();
    if (seen >= 60) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(-pid, SIGKILL);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep ended before it was killed (" << seen << " runs seen)";
  // Orphaned runs of the killed group are dead too: nothing changes the folder from here on.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const std::map<std::string, SummaryStamp> before = CompleteSummaries(out / "runs");
  ASSERT_GE(before.size(), 60u);
  ASSERT_LT(before.size(), 200u) << "the sweep finished before it was killed: nothing left to resume";
  EXPECT_FALSE(fs::exists(out / "results.csv"));

  const RunResult r = RunAlphred({"sweep", sweep, "--out", out.string(), "--jobs", "2"}, cwd(), io());
  ASSERT_EQ(r.exit_status, 0) << Describe(r);
  const std::size_t rest = 200 - before.size();
  EXPECT_NE(r.out.find("200 runs, " + std::to_string(before.size()) + " complete, " + std::to_string(rest) + " to run"),
            std::string::npos)
      << Describe(r);
  EXPECT_NE(r.out.find("ran " + std::to_string(rest) + " runs (0 crashed)"), std::string::npos) << Describe(r);
  const std::map<std::string, SummaryStamp> after = CompleteSummaries(out / "runs");
  EXPECT_EQ(after.size(), 200u);
  for (const auto& [dir, stamp] : before) {
    ASSERT_TRUE(after.count(dir)) << dir;
    EXPECT_EQ(after.at(dir).inode, stamp.inode) << dir << " was run again";
    EXPECT_EQ(after.at(dir).mtime_ns, stamp.mtime_ns) << dir << " was run again";
  }
  const TextTable t = ReadTextCsv(out / "results.csv");
  ASSERT_EQ(t.rows.size(), 200u);
  for (const auto& row : t.rows) EXPECT_NE(row[Column(t, "outcome")], "crashed") << row[Column(t, "dir")];
  // Without a terminal the progress is plain lines, the last one at 100 %.
  EXPECT_NE(r.err.find("sweep: " + std::to_string(rest) + " / " + std::to_string(rest) + " runs (100 %)"), std::string::npos)
      << Describe(r);

  // A third time: nothing to run.
  const RunResult again = RunAlphred({"sweep", sweep, "--out", out.string()}, cwd(), io());
  ASSERT_EQ(again.exit_status, 0) << Describe(again);
  EXPECT_NE(again.out.find("ran 0 runs (0 crashed), 200 were complete"), std::string::npos) << Describe(again);
}

// On a terminal the progress is one bar redrawn in place ('\r'), ending at 100 %.
TEST_F(SweepCli, ProgressBarOnATerminal) {
  const std::string sweep = WriteSweep(io() / "sweep.yaml", 1);
  const fs::path out = dir_ / "out";
  int master = -1;
  const pid_t pid = forkpty(&master, nullptr, nullptr, nullptr);
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(kBinary.c_str(), kBinary.c_str(), "sweep", sweep.c_str(), "--out", out.c_str(), "--jobs", "2", nullptr);
    _exit(127);
  }
  std::string text;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(2);
  for (;;) {
    pollfd p{master, POLLIN, 0};
    if (std::chrono::steady_clock::now() > deadline) break;
    if (poll(&p, 1, 100) <= 0) continue;
    char buf[4096];
    const ssize_t n = read(master, buf, sizeof(buf));
    if (n <= 0) break;   // EIO once the child has closed the terminal
    text.append(buf, static_cast<std::size_t>(n));
  }
  close(master);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << text;
  EXPECT_NE(text.find("\r[##############################] 100%  4 / 4 runs"), std::string::npos) << text;
  EXPECT_EQ(text.find("sweep: 4 / 4 runs"), std::string::npos) << "plain lines on a terminal:\n" << text;
}

// Another sweep into the same folder is refused before anything runs.
TEST_F(SweepCli, AnotherSweepsFolderIsRefused) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(RunAlphred({"sweep", WriteSweep(io() / "a.yaml", 1), "--out", out.string()}, cwd(), io()).exit_status, 0);
  const RunResult r = RunAlphred({"sweep", WriteSweep(io() / "b.yaml", 2), "--out", out.string()}, cwd(), io());
  EXPECT_EQ(r.exit_status, 2) << Describe(r);
  EXPECT_NE(r.err.find("holds another sweep"), std::string::npos) << Describe(r);
}

}  // namespace
}  // namespace alphred::app_test

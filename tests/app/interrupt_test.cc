// SIGINT and SIGTERM end a run cleanly (issue 15 item 6): the loop stops, what was simulated is
// written, summary.json says `interrupted`, and the exit status is 128 + the signal. And a
// run's folder holds one run: an earlier run's outputs are gone, the user's own files stay.
#include <signal.h>

#include <chrono>
#include <thread>

#include <nlohmann/json.hpp>

#include "app_test_util.h"

namespace alphred::app_test {
namespace {

using Interrupt = ScratchTest;

// Starts `alphred run SCENARIO --out OUT --quiet`, sends `sig` once the log has begun (the
// simulation is running), and returns the exit status.
int RunAndSignal(const fs::path& scenario, const fs::path& out, const fs::path& io, int sig) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_RDWR);
    const int err = open((io / "stderr").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(null, 0), dup2(null, 1), dup2(err, 2);
    execl(kBinary.c_str(), kBinary.c_str(), "run", scenario.c_str(), "--out", out.c_str(), "--quiet",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // The folder is made before the simulation starts; a second more and it is well under way.
  for (int i = 0; i < 200 && !fs::exists(out); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::seconds(1));
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

TEST_F(Interrupt, ASignalEndsTheRunWithWhatWasSimulated) {
  const fs::path scenario = cwd() / "long.yaml";
  // Ten minutes of standing: about 25 s of wall time, far more than the test waits.
  std::ofstream(scenario) << "robot: " << kSource << "/robots/alphred2\nduration_s: 600\n";
  for (const int sig : {SIGINT, SIGTERM}) {
    const fs::path out = cwd() / ("out_" + std::to_string(sig));
    EXPECT_EQ(RunAndSignal(scenario, out, io(), sig), 128 + sig) << ReadFile(io() / "stderr");
    const nlohmann::json s = nlohmann::json::parse(ReadFile(out / "summary.json"));
    EXPECT_TRUE(s.at("interrupted").get<bool>());
    const double t = s.at("sim_time_s").get<double>();
    EXPECT_GT(t, 0.5);
    EXPECT_LT(t, 600.0);
    // The log holds the run up to there: 200 rows per simulated second (log_rate_hz).
    const Csv log = ReadCsv(out / "log.csv");
    EXPECT_NEAR(static_cast<double>(log.rows.size()), 200.0 * t, 2.0);
  }
}

TEST_F(Interrupt, ARerunLeavesNoOutputOfTheEarlierRun) {
  const fs::path out = cwd() / "out";
  fs::create_directories(out / "plots");
  fs::create_directories(out / "plans");
  for (const char* f : {"summary.json", "video.mp4", "log.csv.tmp", "plots/position.png", "plans/plan_000.json",
                        "notes.txt", "plots/my_figure.svg"})
    std::ofstream(out / f) << "from before";
  const fs::path scenario = cwd() / "short.yaml";
  std::ofstream(scenario) << "robot: " << kSource << "/robots/alphred2\nduration_s: 0.2\n";
  const RunResult r = RunAlphred({"run", scenario.string(), "--out", out.string()}, cwd(), io());
  ASSERT_EQ(r.exit_status, 0) << Describe(r);
  for (const char* gone : {"video.mp4", "log.csv.tmp", "plots/position.png", "plans/plan_000.json"})
    EXPECT_FALSE(fs::exists(out / gone)) << gone << " of the earlier run is still there";
  for (const char* kept : {"notes.txt", "plots/my_figure.svg"}) EXPECT_TRUE(fs::exists(out / kept)) << kept;
  EXPECT_NE(ReadFile(out / "summary.json"), "from before");
}

}  // namespace
}  // namespace alphred::app_test

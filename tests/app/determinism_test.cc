// Determinism (DESIGN.md "Rates", issue 2 item 5): the same scenario and seed give the same
// log.csv, byte for byte, across processes and within one process.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "app_test_util.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred::app_test {
namespace {

const std::string kDisturbed = kData + "/disturbed_blocks.yaml";

class Determinism : public ScratchTest {
 protected:
  // Runs `scenario` through the CLI into dir_/NAME and returns log.csv's bytes.
  std::string RunLog(const std::string& scenario, const std::string& name) {
    const fs::path out = dir_ / name;
    const RunResult r = RunAlphred({"run", scenario, "--out", out.string(), "--quiet"}, cwd(), io());
    EXPECT_EQ(r.exit_status, 0) << Describe(r);
    EXPECT_TRUE(fs::exists(out / "log.csv")) << Describe(r);
    return ReadFile(out / "log.csv");
  }
};

TEST_F(Determinism, StandTwiceGivesTheSameLog) {
  const std::string a = RunLog(kStandScenario, "a"), b = RunLog(kStandScenario, "b");
  ASSERT_GT(a.size(), 10000u);
  EXPECT_TRUE(a == b) << "log.csv differs between two runs of stand.yaml (see " << dir_ << ")";
}

TEST_F(Determinism, DisturbedRunOnBlocksTwiceGivesTheSameLog) {
  const std::string a = RunLog(kDisturbed, "a"), b = RunLog(kDisturbed, "b");
  ASSERT_GT(a.size(), 10000u);
  EXPECT_TRUE(a == b) << "log.csv differs between two runs of disturbed_blocks.yaml (see " << dir_ << ")";

  // Strict fixtures (STYLE.md 14): MuJoCo warned about nothing, with blocks and disturbances.
  Json summary;
  ASSERT_NO_THROW(summary = JsonParser::Parse(ReadFile(dir_ / "a" / "summary.json")));
  const Json* warnings = summary.Find("mujoco_warnings");
  ASSERT_NE(warnings, nullptr);
  EXPECT_TRUE(warnings->is_number() && warnings->num == 0) << "MuJoCo warnings during disturbed_blocks.yaml";

  // The run really was disturbed: the impulse at 0.5 s adds 0.3 m/s in x at once, and the
  // 120 N push in -y from 1.0 s to 1.1 s (about 0.68 m/s on 17.55 kg) moves the base in -y.
  const Csv log = ReadCsv(dir_ / "a" / "log.csv");
  const std::size_t t = log.Col("t_s"), vx = log.Col("vx_W_mps"), vy = log.Col("vy_W_mps");
  double vx_before = NAN, vx_after = NAN, min_vy = 0.0;
  for (const auto& row : log.rows) {
    if (row[t] < 0.5 - 1e-9) vx_before = row[vx];
    if (std::isnan(vx_after) && row[t] > 0.5 + 1e-9) vx_after = row[vx];
    if (row[t] > 1.0 && row[t] < 1.3) min_vy = std::min(min_vy, row[vy]);
  }
  EXPECT_GT(vx_after - vx_before, 0.2) << "impulse not seen in the log";
  EXPECT_LT(min_vy, -0.1) << "push not seen in the log";
}

// A read of memory before its first write makes a run follow whatever the heap held: glibc's
// MALLOC_PERTURB_ fills every allocation with a byte of its choice, so such a run's log differs
// from the plain one. The behaviour layer's modes allocate at set-up; the biped entry covers
// the phases that once did this.
TEST_F(Determinism, LogDoesNotDependOnWhatTheHeapHeld) {
  const std::string scenario = kData + "/biped_entry.yaml";
  const std::string plain = RunLog(scenario, "plain");
  ASSERT_EQ(setenv("MALLOC_PERTURB_", "165", 1), 0);   // read by the child's glibc at start
  const std::string perturbed = RunLog(scenario, "perturbed");
  unsetenv("MALLOC_PERTURB_");
  ASSERT_GT(plain.size(), 10000u);
  EXPECT_TRUE(plain == perturbed) << "log.csv depends on the heap's contents (see " << dir_ << ")";
}

TEST_F(Determinism, InProcessRunsMatchEachOtherAndTheCli) {
  auto run = [&](const std::string& name) {
    Simulation sim(LoadScenario(kDisturbed));
    while (!sim.Done()) sim.Tick();
    const fs::path path = dir_ / (name + ".csv");
    EXPECT_TRUE(sim.log().WriteCsv(path.string()));
    return ReadFile(path);
  };
  const std::string first = run("first"), second = run("second");
  ASSERT_GT(first.size(), 10000u);
  EXPECT_TRUE(first == second) << "two Simulations in one process wrote different logs";
  EXPECT_TRUE(first == RunLog(kDisturbed, "cli")) << "the library and `alphred run` wrote different logs";
}

}  // namespace
}  // namespace alphred::app_test

// `alphred plot` on a finished run (with a plan file), and `alphred bench sim --json`,
// `bench perception --json` and `bench plan --json` (their output's shape only: timing is for
// benchmarks, not tests).
#include <string>

#include "../testing/plan_record_fixture.h"
#include "app_test_util.h"
#include "runtime/plan_record_io.h"
#include "testing/ipopt.h"

namespace alphred::app_test {
namespace {

bool IsPng(const fs::path& p) {
  const std::string bytes = ReadFile(p);
  static const std::string kSignature = "\x89PNG\r\n\x1a\n";
  return bytes.size() > 1000 && bytes.compare(0, kSignature.size(), kSignature) == 0;
}

class Plot : public ScratchTest {};

TEST_F(Plot, PlotsAFinishedRun) {
  ALPHRED_SKIP_WITHOUT_IPOPT();   // its plan record comes from the NLP (testing/plan_record_fixture.h)
  const fs::path run = dir_ / "run";
  const RunResult r = RunAlphred({"run", kStandScenario, "--out", run.string(), "--quiet"}, cwd(), io());
  ASSERT_EQ(r.exit_status, 0) << Describe(r);
  ASSERT_FALSE(fs::exists(run / "plots")) << "plots without --plots";
  ASSERT_FALSE(fs::exists(run / "plans")) << "a plans/ folder from a run without a planner";

  const RunResult p = RunAlphred({"plot", run.string()}, cwd(), io());
  ASSERT_EQ(p.exit_status, 0) << Describe(p);
  for (const char* f : {"position.png", "velocity.png", "orientation.png", "angular_rate.png", "contacts.png"}) {
    EXPECT_TRUE(IsPng(run / "plots" / f)) << f << " missing or not a PNG\n" << Describe(p);
  }

  // A run folder with plans/ gets one footstep picture per plan file.
  fs::create_directories(run / "plans");
  ASSERT_TRUE(WritePlanRecordJson((run / "plans" / "plan_007.json").string(), ToWorld(testing::MakeTestPlanRecord())));
  const RunResult pp = RunAlphred({"plot", run.string()}, cwd(), io());
  ASSERT_EQ(pp.exit_status, 0) << Describe(pp);
  EXPECT_TRUE(IsPng(run / "plots" / "plan_007.png")) << Describe(pp);
  EXPECT_NE(pp.out.find("plan_007.png"), std::string::npos) << Describe(pp);

  // The log file itself with --out elsewhere.
  const fs::path elsewhere = dir_ / "elsewhere";
  const RunResult q = RunAlphred({"plot", (run / "log.csv").string(), "--out", elsewhere.string()}, cwd(), io());
  ASSERT_EQ(q.exit_status, 0) << Describe(q);
  EXPECT_TRUE(IsPng(elsewhere / "position.png")) << Describe(q);
  EXPECT_TRUE(IsPng(elsewhere / "contacts.png")) << Describe(q);
}

TEST_F(Plot, LogThatIsNotALogIsBadInput) {
  const fs::path bad = dir_ / "bad.csv";
  std::ofstream(bad) << "this,is\nnot,a log\n";
  const RunResult r = RunAlphred({"plot", bad.string(), "--out", (dir_ / "plots").string()}, cwd(), io());
  EXPECT_NE(r.exit_status, 0) << Describe(r);
  EXPECT_FALSE(r.err.empty()) << Describe(r);
}

class Bench : public ScratchTest {};

TEST_F(Bench, SimJsonHasCasesWithARealTimeFactor) {
  const RunResult r = RunAlphred({"bench", "sim", "--json"}, cwd(), io());
  ASSERT_EQ(r.exit_status, 0) << Describe(r);
  Json j;
  ASSERT_NO_THROW(j = JsonParser::Parse(r.out)) << r.out;
  ASSERT_TRUE(j.is_object()) << r.out;
  const Json* cases = j.Find("cases");
  ASSERT_NE(cases, nullptr) << r.out;
  ASSERT_TRUE(cases->is_array()) << r.out;
  ASSERT_FALSE(cases->arr.empty()) << r.out;
  const Json& first = cases->arr.front();
  ASSERT_TRUE(first.is_object()) << r.out;
  const Json* rtf = first.Find("sim_seconds_per_wall_second");
  ASSERT_NE(rtf, nullptr) << r.out;
  ASSERT_TRUE(rtf->is_object()) << r.out;
  const Json* median = rtf->Find("median");
  ASSERT_NE(median, nullptr) << r.out;
  ASSERT_TRUE(median->is_number()) << r.out;
  EXPECT_GT(median->num, 0.0);
  EXPECT_TRUE(fs::is_empty(cwd())) << "bench wrote into its working directory";
}

TEST_F(Bench, PerceptionJsonHasCameraMapAndAdjusterCases) {
  const RunResult r = RunAlphred({"bench", "perception", "--json"}, cwd(), io());
  ASSERT_EQ(r.exit_status, 0) << Describe(r);
  Json j;
  ASSERT_NO_THROW(j = JsonParser::Parse(r.out)) << r.out;
  const Json* cases = j.Find("cases");
  ASSERT_NE(cases, nullptr) << r.out;
  ASSERT_TRUE(cases->is_array()) << r.out;
  ASSERT_EQ(cases->arr.size(), 3u) << r.out;
  const char* names[] = {"camera", "map_update", "adjust"};
  const char* figures[] = {"capture_us", "update_us", "adjust_us"};
  for (int i = 0; i < 3; ++i) {
    const Json& c = cases->arr[static_cast<std::size_t>(i)];
    const Json* name = c.Find("case");
    ASSERT_NE(name, nullptr) << r.out;
    EXPECT_EQ(name->str, names[i]);
    const Json* t = c.Find(figures[i]);
    ASSERT_NE(t, nullptr) << r.out;
    for (const char* k : {"median", "p99"}) {
      const Json* v = t->Find(k);
      ASSERT_NE(v, nullptr) << r.out;
      ASSERT_TRUE(v->is_number()) << r.out;
      EXPECT_GT(v->num, 0.0);
    }
  }
  const Json* footholds = cases->arr[2].Find("footholds");
  ASSERT_NE(footholds, nullptr) << r.out;
  EXPECT_EQ(footholds->num, 8.0);
  EXPECT_TRUE(fs::is_empty(cwd())) << "bench wrote into its working directory";
}

TEST_F(Bench, PlanJsonHasPlannerAndVisionCases) {
  ALPHRED_SKIP_WITHOUT_IPOPT();
  const RunResult r = RunAlphred({"bench", "plan", "--json", "--samples", "3"}, cwd(), io());
  ASSERT_EQ(r.exit_status, 0) << Describe(r);
  Json j;
  ASSERT_NO_THROW(j = JsonParser::Parse(r.out)) << r.out;
  const Json* cases = j.Find("cases");
  ASSERT_NE(cases, nullptr) << r.out;
  ASSERT_TRUE(cases->is_array()) << r.out;
  // Recorded from the scenarios: zmp_qp zmp_cinder_block, nlp nlp_obstacle cold and warm;
  // synthetic: zmp_qp trot, zmp_qp pace, nlp cold, nlp warm; then map_update and adjust.
  ASSERT_EQ(cases->arr.size(), 9u) << r.out;
  const char* names[] = {"zmp_qp", "nlp", "nlp", "zmp_qp", "zmp_qp", "nlp", "nlp", "map_update", "adjust"};
  const char* gaits[] = {"zmp_cinder_block", "nlp_obstacle", "nlp_obstacle", "trot", "pace", "trot", "trot"};
  for (std::size_t i = 0; i < 9; ++i) {
    const Json& c = cases->arr[i];
    const Json* name = c.Find("case");
    ASSERT_NE(name, nullptr) << r.out;
    EXPECT_EQ(name->str, names[i]);
    if (i < 7) {
      const Json* gait = c.Find("gait");
      ASSERT_NE(gait, nullptr) << r.out;
      EXPECT_EQ(gait->str, gaits[i]);
    }
    const Json* t = c.Find("total_us");
    ASSERT_NE(t, nullptr) << r.out;
    for (const char* k : {"median", "p99"}) {
      const Json* v = t->Find(k);
      ASSERT_NE(v, nullptr) << r.out;
      ASSERT_TRUE(v->is_number()) << r.out;
      EXPECT_GT(v->num, 0.0);
    }
  }
  for (std::size_t i : {2u, 6u}) {
    const Json* start = cases->arr[i].Find("start");
    ASSERT_NE(start, nullptr) << r.out;
    EXPECT_EQ(start->str, "warm");
  }
  const Json* footholds = cases->arr[8].Find("footholds");
  ASSERT_NE(footholds, nullptr) << r.out;
  EXPECT_EQ(footholds->num, 8.0);
  EXPECT_TRUE(fs::is_empty(cwd())) << "bench wrote into its working directory";
}

}  // namespace
}  // namespace alphred::app_test

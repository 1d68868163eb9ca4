// `alphred report` (issue 4): both controllers on every scenario of the table, none dropped,
// falls reported as results; bad arguments are bad input.
#include <string>

#include "app_test_util.h"

namespace alphred::app_test {
namespace {

class Report : public ScratchTest {};

TEST_F(Report, WritesARowPerScenarioAndController) {
  const fs::path out = dir_ / "results.md";
  const RunResult r = RunAlphred({"report", "--out", out.string()}, cwd(), io());
  ASSERT_EQ(r.exit_status, 0) << Describe(r);
  const std::string md = ReadFile(out);
  for (const char* scenario : {"pd_trot_turn", "pd_trot_fast", "pd_blocks", "pd_slope", "mpc_trot"})
    for (const char* controller : {"pd", "mpc"}) {
      const std::string row = std::string("| ") + scenario + " | " + controller + " | ";
      EXPECT_NE(md.find(row), std::string::npos) << "no row for " << scenario << " / " << controller;
    }
  EXPECT_NE(md.find("D 4.2.2 reports 2.6"), std::string::npos);   // CoT beside D's
  EXPECT_NE(md.find("CoT = sum_t sum_j max(0, tau_j qd_j) dt / (m g d)"), std::string::npos);
  // The modes table (issue 12): a row per mode of the mode scenarios, and their transitions.
  EXPECT_NE(md.find("## Modes (D 2.1)"), std::string::npos);
  for (const char* row : {"| mode_tour | lying | ", "| mode_tour | omni | ", "| mode_tour | dynamic | ",
                          "| mode_tour | omni -> dynamic | yes | ", "| mode_omni_dynamic | dynamic -> omni | yes | "})
    EXPECT_NE(md.find(row), std::string::npos) << "no row " << row;
}

TEST_F(Report, UnknownArgumentIsBadInputAndWritesNothing) {
  const fs::path out = dir_ / "results.md";
  const RunResult r = RunAlphred({"report", "--out", out.string(), "--fast"}, cwd(), io());
  EXPECT_EQ(r.exit_status, 2) << Describe(r);
  EXPECT_NE(r.err.find("unexpected argument '--fast'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace alphred::app_test

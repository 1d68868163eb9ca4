// `alphred report` (issue 4): both controllers on every scenario of the table, none dropped,
// falls reported as results; bad arguments are bad input. Its D Table 5.1 (issue 13) against
// the scenario files of scenarios/table_5_1/ and the pick's own verdicts in their summary.json.
#include <algorithm>
#include <array>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "app_test_util.h"
#include "runtime/scenario.h"
#include "task/table_5_1.h"

namespace alphred::app_test {
namespace {

class Report : public ScratchTest {};

// The cells of the markdown table rows that follow `header` (up to the first line that is not a row).
std::vector<std::vector<std::string>> TableRows(const std::string& md, const std::string& header) {
  std::vector<std::vector<std::string>> rows;
  const std::size_t at = md.find(header);
  if (at == std::string::npos) return rows;
  std::istringstream lines(md.substr(at));
  std::string line;
  std::getline(lines, line);   // the header
  std::getline(lines, line);   // | --- | ...
  while (std::getline(lines, line) && line.rfind("| ", 0) == 0) {
    std::vector<std::string> cells;
    std::size_t from = 2;
    for (std::size_t bar; (bar = line.find(" | ", from)) != std::string::npos; from = bar + 3)
      cells.push_back(line.substr(from, bar - from));
    if (line.size() >= from + 2) cells.push_back(line.substr(from, line.size() - 2 - from));   // before " |"
    rows.push_back(cells);
  }
  return rows;
}

std::vector<double> Numbers(const std::string& text) {
  std::vector<double> v;
  for (const char* p = text.c_str(); *p != '\0';) {
    char* end = nullptr;
    const double x = std::strtod(p, &end);
    if (end != p) {
      v.push_back(x);
      p = end;
    } else {
      ++p;
    }
  }
  return v;
}

// The scenario with duration_s cut to `duration_s` (the rest of the file as it is).
std::string WithDuration(const std::string& yaml, double duration_s) {
  std::istringstream in(yaml);
  std::string out, line;
  while (std::getline(in, line))
    out += (line.rfind("duration_s:", 0) == 0 ? "duration_s: " + std::to_string(duration_s) : line) + "\n";
  return out;
}

// The report's Table 5.1 says what the pick does with each box: its rows' sizes are the boxes of
// src/task/table_5_1.h and of scenarios/table_5_1/boxN.yaml, and each verdict, front window and
// hip yaw are those `alphred run` of that box writes into summary.json at the pick's request
// (the geometry check with the faced foot where the run found it): refused with the same reason,
// or graspable where the pick went on. Each box runs to 1 s past its request: the verdict is
// taken there (behavior/manip_task_desk.cc); whether box 4 is then lifted is pick_box4's test.
// Boxes run in `scratch`, their output captured in `io`.
void ExpectTable51IsWhatThePickDoes(const std::string& md, const fs::path& scratch, const fs::path& io) {
  SCOPED_TRACE("D Table 5.1");
  fs::create_directories(scratch);
  const auto rows = TableRows(md, "| box | size (cm) | verdict | front window (m) | hip yaw needed");
  ASSERT_EQ(rows.size(), task::kTable51.size()) << md;
  // The faced limb's parked foot the report took from pick_box4's pick.
  const std::string foot_text = "whose far edge stood ";
  const std::size_t foot_at = md.find(foot_text);
  ASSERT_NE(foot_at, std::string::npos) << md;
  const double report_foot_m = std::strtod(md.c_str() + foot_at + foot_text.size(), nullptr);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const task::Table51Box& box = task::kTable51[i];
    const std::vector<std::string>& row = rows[i];
    SCOPED_TRACE("box " + std::to_string(box.number));
    ASSERT_EQ(row.size(), 5u);
    EXPECT_EQ(row[0], std::to_string(box.number));
    // Sizes: D's table, and the scenario's box (length the longer of its two ground edges).
    const std::string scenario_path = kSource + "/scenarios/table_5_1/box" + std::to_string(box.number) + ".yaml";
    const Scenario scenario = LoadScenario(scenario_path);
    ASSERT_EQ(scenario.packages.size(), 1u);
    ASSERT_EQ(scenario.tasks.size(), 1u);
    const auto& size = scenario.packages[0].size_m;
    const std::array<double, 3> scenario_cm = {100 * std::max(size[0], size[1]), 100 * std::min(size[0], size[1]),
                                               100 * size[2]};
    const std::array<double, 3> table_cm = {100 * box.length_m, 100 * box.width_m, 100 * box.height_m};
    const std::vector<double> row_cm = Numbers(row[1]);
    ASSERT_EQ(row_cm.size(), 3u) << row[1];
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(row_cm[a], table_cm[a], tol::kTableCm) << row[1];
      EXPECT_NEAR(row_cm[a], scenario_cm[a], tol::kTableCm) << row[1] << " vs " << scenario_path;
    }
    // The pick's verdict: the box run to 1 s past its request.
    const fs::path yaml = scratch / ("box" + std::to_string(box.number) + ".yaml");
    {
      std::ofstream f(yaml);
      f << WithDuration(ReadFile(scenario_path), scenario.tasks[0].t_s + 1.0);
    }
    const fs::path out = scratch / ("box" + std::to_string(box.number));
    // From the checkout, whose robots/ the copy's `robot: alphred2` names (scenario_loader.cc).
    const RunResult r = RunAlphred({"run", yaml.string(), "--out", out.string(), "--quiet"}, kSource, io);
    ASSERT_EQ(r.exit_status, 0) << Describe(r);
    const Json summary = JsonParser::Parse(ReadFile(out / "summary.json"));
    const Json* tasks = summary.Find("tasks");
    ASSERT_TRUE(tasks != nullptr && tasks->is_array() && tasks->arr.size() == 1u);
    const Json& task = tasks->arr[0];
    const Json* status = task.Find("status");
    const Json* reason = task.Find("reason");
    const Json* grasp = task.Find("grasp");
    ASSERT_TRUE(status != nullptr && reason != nullptr && grasp != nullptr && grasp->is_object());
    const Json* front_deg = grasp->Find("hip_yaw_needed_front_deg");
    const Json* window_m = grasp->Find("front_window_m");
    const Json* foot_m = grasp->Find("faced_foot_far_edge_m");
    ASSERT_TRUE(front_deg != nullptr && front_deg->is_number() && window_m != nullptr && window_m->is_array() &&
                window_m->arr.size() == 2u && foot_m != nullptr && foot_m->is_number());
    // The report judged the box with the foot the run's pick found (pick_box4's scene, the same sit).
    EXPECT_NEAR(report_foot_m, foot_m->num, tol::kTableM);
    if (status->str == "refused") {
      EXPECT_EQ(row[2], "refused: " + reason->str);
      EXPECT_EQ(row[3], "-");
    } else {
      EXPECT_EQ(row[2].rfind("graspable", 0), 0u) << row[2] << "; the pick: " << status->str << ", " << reason->str;
      const std::vector<double> window = Numbers(row[3]);
      ASSERT_EQ(window.size(), 2u) << row[3];
      // "0.368-0.658": the second number parses as negative.
      EXPECT_NEAR(window[0], window_m->arr[0].num, tol::kTableM) << row[3];
      EXPECT_NEAR(-window[1], window_m->arr[1].num, tol::kTableM) << row[3];
    }
    const std::vector<double> yaw = Numbers(row[4]);
    ASSERT_GE(yaw.size(), 1u) << row[4];
    EXPECT_NEAR(yaw[0], front_deg->num, tol::kTableDeg) << row[4];
  }
}

// One report for every check of it (it runs 13 simulations, pick_box4's whole pick among them).
TEST_F(Report, WritesEveryTableAndTable51IsWhatThePickDoes) {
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
  ExpectTable51IsWhatThePickDoes(md, dir_ / "table_5_1", io());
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

#include "runtime/plan_record_io.h"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/config_error.h"
#include "../testing/plan_record_fixture.h"
#include "testing/ipopt.h"

namespace alphred {
namespace {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "alphred_plan_io_XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

const PlanRecord& Record() {
  static const PlanRecord r = testing::MakeTestPlanRecord();
  return r;
}

// Closed form: p_W = o_W + R_z(psi) p_P with R_z written out, against the plan's own Sample().
Vec3 ExpectedW(const Vec3& p_P) {
  const double c = std::cos(testing::kRecordYawRad), s = std::sin(testing::kRecordYawRad);
  return testing::kRecordOrigin_W_m + Vec3(c * p_P.x() - s * p_P.y(), s * p_P.x() + c * p_P.y(), p_P.z());
}

TEST(PlanRecordIo, WorldPathsAreThePlansSamplesMovedByTheFrame) {
  ALPHRED_SKIP_WITHOUT_IPOPT();   // its plan record comes from the NLP (testing/plan_record_fixture.h)
  const PlanRecord& r = Record();
  const PlanRecordW w = ToWorld(r);
  const int expected_samples = static_cast<int>(std::floor(r.plan.duration_s / kPlanPathStep_s + 1e-9)) + 1 +
                               (std::fmod(r.plan.duration_s, kPlanPathStep_s) > 1e-9 ? 1 : 0);
  ASSERT_EQ(static_cast<int>(w.com_W.size()), expected_samples);
  ASSERT_EQ(w.cop_W.size(), w.com_W.size());
  EXPECT_DOUBLE_EQ(w.com_W.front().t_s, 0.0);
  EXPECT_DOUBLE_EQ(w.com_W.back().t_s, r.plan.duration_s);
  for (std::size_t i = 0; i < w.com_W.size(); ++i) {
    const double t = w.com_W[i].t_s;
    if (i + 1 < w.com_W.size()) {
      EXPECT_NEAR(t, static_cast<double>(i) * kPlanPathStep_s, 1e-12);
    }
    const plan::PlanSample s = r.plan.Sample(t);
    EXPECT_LT((w.com_W[i].p_W_m - ExpectedW(s.p_PC_m)).norm(), 1e-12) << "t = " << t;
    EXPECT_LT((w.cop_W[i].p_W_m - ExpectedW(s.p_P_cop_m)).norm(), 1e-12) << "t = " << t;
  }
  // The CoM starts at the plan's initial state and the path moves along the plan's heading.
  const Vec3 travel = w.com_W.back().p_W_m - w.com_W.front().p_W_m;
  EXPECT_NEAR(std::atan2(travel.y(), travel.x()), testing::kRecordYawRad, 0.05);
  for (int j = 0; j < kNumLimbs; ++j) {
    ASSERT_EQ(w.feet[j].steps.size(), 2u);
    EXPECT_LT((w.feet[j].p0_W_m - ExpectedW(r.plan.feet[j].p0_P_m)).norm(), 1e-12);
    for (int i = 0; i < 2; ++i) {
      const PlanStepW& s = w.feet[j].steps[i];
      EXPECT_LT((s.optimized_W_m - ExpectedW(r.plan.feet[j].steps[i].p_P_m)).norm(), 1e-12);
      EXPECT_EQ(s.nominal_W_m, r.nominal_W_m[j][i]);
      EXPECT_EQ(s.adjusted_W_m, r.adjusted_W_m[j][i]);
      EXPECT_EQ(s.alpha, r.alpha[j][i]);
      EXPECT_EQ(s.touchdown_s, r.plan.feet[j].steps[i].touchdown_s);
      // The targets the NLP saw are the adjusted footholds: the plan's targets in W are them.
      EXPECT_LT((ExpectedW(r.plan.targets[j].steps[i].p_P_m) - s.adjusted_W_m).norm(), 1e-12);
    }
    // Pinned second steps (alpha = 1) land on the adjusted foothold; free first steps with
    // alpha < 1 are moved by the NLP.
    EXPECT_LT((w.feet[j].steps[1].optimized_W_m - w.feet[j].steps[1].adjusted_W_m).norm(), 1e-9);
  }
  double moved = 0.0;
  for (int j = 0; j < kNumLimbs; ++j) moved = std::max(moved, (w.feet[j].steps[0].optimized_W_m - w.feet[j].steps[0].adjusted_W_m).norm());
  EXPECT_GT(moved, 5e-4) << "the fixture should show optimized footholds apart from the adjusted ones";
  EXPECT_EQ(w.map.size(), r.map.size());
}

TEST(PlanRecordIo, RoundTripGivesBackTheSameRecord) {
  ALPHRED_SKIP_WITHOUT_IPOPT();   // its plan record comes from the NLP (testing/plan_record_fixture.h)
  TempDir dir;
  const PlanRecordW w = ToWorld(Record());
  const std::string path = (dir.path() / PlanFileName(w.index)).string();
  EXPECT_EQ(PlanFileName(7), "plan_007.json");
  EXPECT_EQ(PlanFileName(1234), "plan_1234.json");
  ASSERT_TRUE(WritePlanRecordJson(path, w));
  const PlanRecordW back = ReadPlanRecordJson(path);
  EXPECT_TRUE(back == w);
  EXPECT_EQ(back.status, "solved");
  EXPECT_EQ(back.index, 7);
  ASSERT_EQ(back.com_W.size(), w.com_W.size());
  EXPECT_EQ(back.com_W[5].p_W_m, w.com_W[5].p_W_m);
  ASSERT_EQ(back.map.size(), w.map.size());
  EXPECT_EQ(back.map[123].height_m, w.map[123].height_m);
  // No temporary left beside the file.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST(PlanRecordIo, RunFolderGetsOneFilePerRecordAndNoFolderWithoutRecords) {
  ALPHRED_SKIP_WITHOUT_IPOPT();   // its plan record comes from the NLP (testing/plan_record_fixture.h)
  TempDir dir;
  std::string error;
  EXPECT_TRUE(WritePlanRecords({}, (dir.path() / "plans").string(), &error).empty());
  EXPECT_FALSE(fs::exists(dir.path() / "plans"));
  std::vector<PlanRecord> records(3, Record());
  for (int i = 0; i < 3; ++i) records[i].index = i;
  const std::vector<PlanRecordW> w = WritePlanRecords(records, (dir.path() / "plans").string(), &error);
  EXPECT_TRUE(error.empty()) << error;
  ASSERT_EQ(w.size(), 3u);
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir.path() / "plans")) files += e.is_regular_file();
  EXPECT_EQ(files, 3);
  for (int i = 0; i < 3; ++i) {
    const PlanRecordW back = ReadPlanRecordJson((dir.path() / "plans" / PlanFileName(i)).string());
    EXPECT_EQ(back.index, i);
    EXPECT_TRUE(back == w[i]);
  }
  // A later run into the same folder: its own plans only, and no folder without plans.
  std::ofstream(dir.path() / "plans" / "notes.txt") << "the user's";
  WritePlanRecords({records[0]}, (dir.path() / "plans").string(), &error);
  EXPECT_TRUE(fs::exists(dir.path() / "plans" / PlanFileName(0)));
  EXPECT_FALSE(fs::exists(dir.path() / "plans" / PlanFileName(1)));
  EXPECT_TRUE(fs::exists(dir.path() / "plans" / "notes.txt"));
  fs::remove(dir.path() / "plans" / "notes.txt");
  WritePlanRecords({}, (dir.path() / "plans").string(), &error);
  EXPECT_FALSE(fs::exists(dir.path() / "plans"));
}

TEST(PlanRecordIo, NonFiniteNumbersComeBackAsNan) {
  ALPHRED_SKIP_WITHOUT_IPOPT();   // its plan record comes from the NLP (testing/plan_record_fixture.h)
  TempDir dir;
  PlanRecordW w = ToWorld(Record());
  w.map[0].sigma_m = std::numeric_limits<float>::infinity();
  w.solve_ms = std::nan("");
  const std::string path = (dir.path() / "plan.json").string();
  ASSERT_TRUE(WritePlanRecordJson(path, w));
  const PlanRecordW back = ReadPlanRecordJson(path);
  EXPECT_TRUE(std::isnan(back.map[0].sigma_m));
  EXPECT_TRUE(std::isnan(back.solve_ms));
}

// Each broken file must be refused with the file and the field named.
void ExpectRejected(const std::string& text, const std::string& field, const std::string& problem) {
  TempDir dir;
  const std::string path = (dir.path() / "plan_003.json").string();
  {
    std::ofstream out(path);
    out << text;
  }
  try {
    ReadPlanRecordJson(path);
    ADD_FAILURE() << "accepted a file with a bad " << field;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.key(), field) << e.what();
    EXPECT_NE(e.problem().find(problem), std::string::npos) << e.what();
  }
}

// The written file with one edit made on its parsed value (nlohmann's parser, not ours).
std::string Edited(const std::function<void(nlohmann::ordered_json&)>& edit) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(PlanRecordJson(ToWorld(Record())));
  edit(j);
  return j.dump(1);
}

TEST(PlanRecordIo, ReadingIsStrictAndNamesTheField) {
  ALPHRED_SKIP_WITHOUT_IPOPT();   // its plan record comes from the NLP (testing/plan_record_fixture.h)
  using J = nlohmann::ordered_json;
  ExpectRejected(Edited([](J& j) { j["index"] = 7.5; }), "index", "integer");
  ExpectRejected(Edited([](J& j) { j.erase("index"); }), "index", "missing");
  ExpectRejected(Edited([](J& j) { j["colour"] = 1; }), "colour", "unknown");
  ExpectRejected(Edited([](J& j) { j["used"] = 1; }), "used", "true or false");
  ExpectRejected(Edited([](J& j) { j["status"] = 3; }), "status", "string");
  ExpectRejected(Edited([](J& j) { j["frame"]["yaw_W_rad"] = "x"; }), "frame.yaw_W_rad", "number");
  ExpectRejected(Edited([](J& j) { j["frame"]["extra"] = 0; }), "frame.extra", "unknown");
  ExpectRejected(Edited([](J& j) { j["format"] = "v0"; }), "format", "alphred_plan_record_v1");
  ExpectRejected(Edited([](J& j) { j["frame"]["origin_W_m"].push_back(0); }), "frame.origin_W_m", "3 numbers");
  ExpectRejected(Edited([](J& j) { j["feet"][0]["steps"][1]["alpha"] = 1.5; }), "feet[0].steps[1].alpha", "[0, 1]");
  ExpectRejected(Edited([](J& j) { j["feet"][1]["limb"] = 3; }), "feet[1].limb", "limb order");
  ExpectRejected(Edited([](J& j) { j["feet"].erase(3); }), "feet", "4 feet");
  ExpectRejected(Edited([](J& j) { j["map"]["columns"][0] = "x_m"; }), "map.columns", "x_W_m");
  ExpectRejected(Edited([](J& j) { j["map"]["cells"][0].push_back(1); }), "map.cells[0]", "4 numbers");
  ExpectRejected(Edited([](J& j) { j["map"]["cells"][0][2] = true; }), "map.cells[0][2]", "number");
  ExpectRejected(Edited([](J& j) { j["com_W_m"][0].erase(0); }), "com_W_m[0]", "4 numbers");
  ExpectRejected(Edited([](J& j) { j["cop_W_m"].erase(0); }), "cop_W_m", "different length");
  // A key given twice: nlohmann alone would keep the second silently.
  std::string twice = Edited([](J&) {});
  twice.insert(twice.find("\"index\"") , "\"index\": 8, ");
  ExpectRejected(twice, "index", "appears twice");
  ExpectRejected("{\"format\": ", "", "not valid JSON");
  ExpectRejected("{\"format\": \"alphred_plan_record_v1\"} trailing", "", "not valid JSON");
  ExpectRejected("[1, 2]", "", "object");
}

TEST(PlanRecordIo, MissingFileIsAConfigError) {
  EXPECT_THROW(ReadPlanRecordJson("/nonexistent/plan_000.json"), ConfigError);
}

}  // namespace
}  // namespace alphred

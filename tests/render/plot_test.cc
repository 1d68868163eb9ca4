#include "render/plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "render/child_process.h"
#include "render_test_util.h"

namespace alphred::render {
namespace {

namespace fs = std::filesystem;
using test_util::TempDir;

const std::vector<std::string> kBase = {
    "base_x_m",   "base_y_m",   "base_z_m",   "roll_rad", "pitch_rad", "yaw_rad",
    "vx_W_mps",   "vy_W_mps",   "vz_W_mps",   "wx_B_radps", "wy_B_radps", "wz_B_radps"};
const char* const kJoints[] = {"hip_yaw", "hip_pitch", "knee"};

// Every column of the log contract, in the logger's order.
std::vector<std::string> AllColumns() {
  std::vector<std::string> c = {"t_s"};
  c.insert(c.end(), kBase.begin(), kBase.end());
  for (const std::string& b : kBase) c.push_back("des_" + b);
  for (int i = 1; i <= 4; ++i) {
    for (const char* j : kJoints) {
      const std::string n = "limb" + std::to_string(i) + "_" + j;
      for (const char* p : {"q_des_", "q_", "qd_des_", "qd_", "tau_cmd_", "tau_"}) {
        c.push_back(p + n);
      }
    }
  }
  for (int i = 1; i <= 4; ++i) {
    const std::string l = "limb" + std::to_string(i);
    for (const std::string p : {"contact_des_", "contact_"}) c.push_back(p + l);
    for (const std::string a : {"fx_", "fy_", "fz_"}) c.push_back(a + l + "_n");
  }
  c.push_back("ctrl_cycle_us");
  c.push_back("solver_failures");
  return c;
}

// A trot-like synthetic log: sinusoids, and contacts that alternate every 0.25 s.
void WriteLog(const fs::path& path, const std::vector<std::string>& columns, int rows) {
  std::ofstream out(path);
  for (std::size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
  out << "\n";
  for (int r = 0; r < rows; ++r) {
    const double t = r * 0.01;
    for (std::size_t i = 0; i < columns.size(); ++i) {
      double v = std::sin(t * (1.0 + 0.1 * static_cast<double>(i)));
      if (columns[i] == "t_s") v = t;
      if (columns[i].rfind("contact", 0) == 0) {
        const int limb = columns[i].back() - '0';
        v = (static_cast<int>(t / 0.25) + limb) % 2;
      }
      out << (i ? "," : "") << v;
    }
    out << "\n";
  }
}

std::vector<std::string> Without(std::vector<std::string> columns, const std::string& prefix) {
  std::erase_if(columns, [&](const std::string& c) { return c.rfind(prefix, 0) == 0; });
  return columns;
}

void ExpectPng(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << path;
  char signature[8] = {};
  in.read(signature, 8);
  EXPECT_EQ(std::string(signature, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << path;
  // An empty 1200 x 900 canvas compresses to a few kB; drawn panels with curves are larger.
  EXPECT_GT(fs::file_size(path), 20000u) << path;
}

class PlotLogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!ProgramOnPath("gnuplot")) GTEST_SKIP() << "gnuplot not installed";
  }
  TempDir dir_;
};

TEST_F(PlotLogTest, WritesEveryPlotForAFullLog) {
  const fs::path log = dir_.path() / "log.csv";
  WriteLog(log, AllColumns(), 300);
  // A quote and a space in the folder name must reach gnuplot intact.
  const fs::path out = dir_.path() / "plots of Bob's run";
  const PlotResult result = PlotLog(log.string(), out.string());
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_TRUE(result.skipped.empty());
  const std::vector<std::string> expected = {"position.png",    "velocity.png",
                                             "orientation.png", "angular_rate.png",
                                             "contacts.png",    "joint_torques.png"};
  ASSERT_EQ(result.written.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(result.written[i], (out / expected[i]).string());
    ExpectPng(result.written[i]);
  }
}

TEST_F(PlotLogTest, SkipsAndReportsPlotsWithMissingColumns) {
  const fs::path log = dir_.path() / "log.csv";
  WriteLog(log, Without(Without(AllColumns(), "contact_des_"), "tau_cmd_"), 100);
  const fs::path out = dir_.path() / "plots";
  fs::create_directories(out);
  std::ofstream(out / "contacts.png") << "stale plot from an earlier run";
  const PlotResult result = PlotLog(log.string(), out.string());
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_EQ(result.written.size(), 4u);
  for (const std::string& png : result.written) ExpectPng(png);
  ASSERT_EQ(result.skipped.size(), 2u);
  EXPECT_EQ(result.skipped[0].file, "contacts.png");
  EXPECT_EQ(result.skipped[0].missing_columns,
            (std::vector<std::string>{"contact_des_limb1", "contact_des_limb2",
                                      "contact_des_limb3", "contact_des_limb4"}));
  EXPECT_EQ(result.skipped[1].file, "joint_torques.png");
  EXPECT_EQ(result.skipped[1].missing_columns.size(), 12u);
  EXPECT_EQ(result.skipped[1].missing_columns[0], "tau_cmd_limb1_hip_yaw");
  EXPECT_FALSE(fs::exists(out / "contacts.png"));
  EXPECT_FALSE(fs::exists(out / "joint_torques.png"));
}

TEST(PlotLogErrors, MissingFileIsABadLog) {
  TempDir dir;
  const PlotResult r = PlotLog((dir.path() / "nope.csv").string(), (dir.path() / "o").string());
  EXPECT_EQ(r.status, PlotStatus::kBadLog);
  EXPECT_NE(r.error.find("cannot open"), std::string::npos) << r.error;
  EXPECT_TRUE(r.written.empty());
}

TEST(PlotLogErrors, BinaryFileIsABadLog) {
  TempDir dir;
  const fs::path log = dir.path() / "log.csv";
  std::ofstream(log, std::ios::binary) << std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16);
  const PlotResult r = PlotLog(log.string(), (dir.path() / "o").string());
  EXPECT_EQ(r.status, PlotStatus::kBadLog);
  EXPECT_FALSE(r.error.empty());
  EXPECT_FALSE(fs::exists(dir.path() / "o"));
}

TEST(PlotLogErrors, CsvWithoutTimeColumnIsABadLog) {
  TempDir dir;
  const fs::path log = dir.path() / "log.csv";
  std::ofstream(log) << "a,b\n1,2\n";
  const PlotResult r = PlotLog(log.string(), (dir.path() / "o").string());
  EXPECT_EQ(r.status, PlotStatus::kBadLog);
  EXPECT_NE(r.error.find("t_s"), std::string::npos) << r.error;
}

TEST(PlotLogErrors, NonNumericFieldNamesLineAndColumn) {
  TempDir dir;
  const fs::path log = dir.path() / "log.csv";
  std::ofstream(log) << "t_s,base_x_m\n0,1\n0.1,oops\n";
  const PlotResult r = PlotLog(log.string(), (dir.path() / "o").string());
  EXPECT_EQ(r.status, PlotStatus::kBadLog);
  EXPECT_NE(r.error.find("line 3"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("base_x_m"), std::string::npos) << r.error;
}

TEST(PlotLogErrors, RaggedRowIsABadLog) {
  TempDir dir;
  const fs::path log = dir.path() / "log.csv";
  std::ofstream(log) << "t_s,base_x_m\n0,1\n0.1\n";
  const PlotResult r = PlotLog(log.string(), (dir.path() / "o").string());
  EXPECT_EQ(r.status, PlotStatus::kBadLog);
  EXPECT_NE(r.error.find("line 3 has 1 fields"), std::string::npos) << r.error;
}

TEST(PlotLogErrors, HeaderOnlyIsABadLog) {
  TempDir dir;
  const fs::path log = dir.path() / "log.csv";
  std::ofstream(log) << "t_s,base_x_m\n";
  const PlotResult r = PlotLog(log.string(), (dir.path() / "o").string());
  EXPECT_EQ(r.status, PlotStatus::kBadLog);
  EXPECT_NE(r.error.find("no data rows"), std::string::npos) << r.error;
}

TEST(PlotLogErrors, MissingGnuplotIsReported) {
  TempDir dir;
  const fs::path log = dir.path() / "log.csv";
  WriteLog(log, AllColumns(), 10);
  PlotOptions options;
  options.gnuplot = (dir.path() / "no-gnuplot").string();
  const PlotResult r = PlotLog(log.string(), (dir.path() / "o").string(), options);
  EXPECT_EQ(r.status, PlotStatus::kGnuplotFailed);
  EXPECT_NE(r.error.find("no-gnuplot"), std::string::npos) << r.error;
  EXPECT_TRUE(r.written.empty());
}

}  // namespace
}  // namespace alphred::render

// Issue 15 item 4: the log's memory is bounded whatever the run's length. A streamed log
// (rows through a temporary file) reads back, and writes log.csv, exactly as the log kept whole
// in memory; the reference for the values is the formula that filled them, and for log.csv an
// independent parse of the file. The regression: `duration_s: 3600` at `log_rate_hz: 1000`
// preallocated 4.7 GB before the first step.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "runtime/log_buffer.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred {
namespace {

namespace fs = std::filesystem;

// A value that needs all nine significant digits and varies with row and column.
double Cell(std::size_t r, std::size_t c) { return (static_cast<double>(r) * 7.0 + static_cast<double>(c)) * 1.000000123 - 3.5; }

std::vector<std::string> Names(std::size_t n) {
  std::vector<std::string> v;
  for (std::size_t c = 0; c < n; ++c) v.push_back("c" + std::to_string(c));
  return v;
}

void Fill(LogBuffer& log, std::size_t rows) {
  for (std::size_t r = 0; r < rows; ++r) {
    double* row = log.NewRow();
    ASSERT_NE(row, nullptr) << "row " << r;
    for (std::size_t c = 0; c < log.columns(); ++c) row[c] = Cell(r, c);
  }
}

// Five columns, 3-row blocks: a block holds 120 bytes, so a 1000-row log streams 333 blocks.
LogBufferOptions Streamed() {
  LogBufferOptions o;
  o.resident_limit_bytes = 0;
  o.block_bytes = 3 * 5 * sizeof(double);
  return o;
}

fs::path TempPath(const char* what) {
  return fs::temp_directory_path() / ("alphred_log_buffer_" + std::to_string(::getpid()) + "_" + what);
}

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(LogBuffer, StreamedRowsReadBackInAnyOrder) {
  LogBuffer log(Names(5), 1000, Streamed());
  ASSERT_TRUE(log.streaming());
  Fill(log, 1000);
  EXPECT_EQ(log.NewRow(), nullptr);   // full
  EXPECT_EQ(log.rows(), 1000u);
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::size_t> row(0, 999), col(0, 4);
  for (int k = 0; k < 5000; ++k) {
    const std::size_t r = row(rng), c = col(rng);
    ASSERT_EQ(log.value(r, c), Cell(r, c)) << "row " << r << " column " << c;
  }
  for (std::size_t r = 0; r < 1000; ++r) ASSERT_EQ(log.Row(r)[4], Cell(r, 4)) << "row " << r;
  EXPECT_EQ(log.error(), "");
}

TEST(LogBuffer, StreamedCsvEqualsResidentCsvAndParsesBack) {
  const std::size_t rows = 1001;   // not a whole number of blocks
  LogBuffer resident(Names(5), rows), streamed(Names(5), rows, Streamed());
  ASSERT_FALSE(resident.streaming());
  Fill(resident, rows);
  Fill(streamed, rows);
  const fs::path a = TempPath("resident.csv"), b = TempPath("streamed.csv");
  ASSERT_TRUE(resident.WriteCsv(a.string()));
  ASSERT_TRUE(streamed.WriteCsv(b.string()));
  const std::string text = ReadFile(b);
  EXPECT_EQ(ReadFile(a), text);
  EXPECT_FALSE(fs::exists(b.string() + ".tmp"));
  fs::remove(a);
  fs::remove(b);

  // An independent reader: split on newlines and commas, strtod each field.
  std::istringstream in(text);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "c0,c1,c2,c3,c4");
  std::size_t r = 0;
  for (; std::getline(in, line); ++r) {
    std::istringstream fields(line);
    std::string f;
    for (std::size_t c = 0; std::getline(fields, f, ','); ++c) {
      ASSERT_LT(c, 5u);
      // %.9g keeps nine significant digits.
      EXPECT_NEAR(std::strtod(f.c_str(), nullptr), Cell(r, c), 1e-8 * std::abs(Cell(r, c)) + 1e-12) << r << "," << c;
    }
  }
  EXPECT_EQ(r, rows);
}

TEST(LogBuffer, MissingSpillFolderIsAClearError) {
  LogBufferOptions o = Streamed();
  o.spill_dir = "/nonexistent/alphred";
  try {
    LogBuffer log(Names(5), 1000, o);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/alphred"), std::string::npos) << e.what();
  }
}

// VmHWM (peak resident memory) of this process, from /proc (the test runs alone in it).
double PeakResidentMb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::strtod(line.c_str() + 6, nullptr) / 1024.0;
  return -1.0;
}

TEST(LogBuffer, AnHourAtOneKilohertzStaysUnderAGigabyte) {
  const fs::path p = TempPath("hour.yaml");
  std::ofstream(p, std::ios::binary) << "robot: " << ALPHRED_SOURCE_DIR
                                     << "/robots/alphred2\nduration_s: 3600\nlog_rate_hz: 1000\n";
  Simulation sim(LoadScenario(p.string()));
  fs::remove(p);
  // Past the first streamed block (8 MiB of ~160 columns: about 6500 rows).
  while (sim.time_s() < 8.0) sim.Tick();
  ASSERT_TRUE(sim.log().streaming());
  ASSERT_GT(sim.log().rows(), 7000u);
  EXPECT_EQ(sim.log().value(10, 0), sim.log().Row(10)[0]);
  EXPECT_NEAR(sim.log().value(7000, 0), 7.0, 1e-9);   // t_s of row 7000 at 1 kHz, row 0 at t = 0
  const double mb = PeakResidentMb();
  std::printf("peak resident memory with a 3600 s log at 1 kHz: %.0f MB\n", mb);
  EXPECT_GT(mb, 0.0);
  EXPECT_LT(mb, 1024.0);
}

}  // namespace
}  // namespace alphred

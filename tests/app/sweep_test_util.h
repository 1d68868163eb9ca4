// Shared pieces of the `alphred sweep` end-to-end tests: sweep files over the tests' short base
// scenario, results.csv read as text cells, and its comparison without wall-clock columns.
#pragma once

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app_test_util.h"

namespace alphred::app_test {

inline const std::string kSweepBase = kSource + "/tests/app/data/sweeps/stand_short.yaml";

// A sweep of `seeds` seeds over two frictions and two impulses, one of which (20 m/s down)
// slams the body onto the ground: half the runs hold, half fall (checked against each run's summary.json).
inline std::string WriteSweep(const fs::path& path, int seeds, const std::string& extra = "") {
  std::ofstream(path) << "scenario: " << kSweepBase << "\n"
                      << "seeds: [1, " << seeds << "]\n"
                      << "vary:\n"
                      << "  - {key: ground.friction, values: [0.5, 1.0]}\n"
                      << "  - key: disturbances[0].delta_v\n"
                      << "    values: [[0.0, 0.0, 0.0], [0.0, 0.0, -20.0]]\n"
                      << extra;
  return path.string();
}

struct TextTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

// RFC 4180 cells (quoted cells may hold commas and doubled quotes; no newlines in ours).
inline std::vector<std::string> CsvCells(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cells.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  return cells;
}

inline TextTable ReadTextCsv(const fs::path& path) {
  TextTable t;
  std::ifstream in(path);
  std::string line;
  if (std::getline(in, line)) t.header = CsvCells(line);
  while (std::getline(in, line)) t.rows.push_back(CsvCells(line));
  return t;
}

// Columns measured on the wall clock, which differ between any two executions of a run.
inline bool WallClockColumn(const std::string& name) {
  return name == "wall_time_s" || name == "real_time_factor" || name.find("cycle_us") != std::string::npos ||
         name.find("period_error_us") != std::string::npos;
}

inline TextTable WithoutWallClock(const TextTable& t) {
  TextTable out;
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < t.header.size(); ++i) {
    if (WallClockColumn(t.header[i])) continue;
    keep.push_back(i);
    out.header.push_back(t.header[i]);
  }
  for (const auto& row : t.rows) {
    std::vector<std::string> r;
    for (std::size_t i : keep) r.push_back(i < row.size() ? row[i] : "<missing>");
    out.rows.push_back(r);
  }
  return out;
}

inline std::size_t Column(const TextTable& t, const std::string& name) {
  const auto it = std::find(t.header.begin(), t.header.end(), name);
  if (it == t.header.end()) throw std::runtime_error("results.csv has no column '" + name + "'");
  return static_cast<std::size_t>(it - t.header.begin());
}

}  // namespace alphred::app_test

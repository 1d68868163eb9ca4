// The time-series log: fixed columns, rows recorded into memory preallocated for the whole
// run (no allocation in the loop), written as CSV at the end. Columns are documented in
// docs/log_format.md; log.csv holds simulated quantities only, so the same scenario and seed
// give the same file bit for bit. Wall-clock timings go to timing.csv. Ours rather than a CSV
// library's: a row is recorded in the control loop, which must not allocate or format.
#pragma once

#include <string>
#include <vector>

namespace alphred {

class LogBuffer {
 public:
  LogBuffer(std::vector<std::string> columns, std::size_t max_rows);

  std::size_t columns() const { return names_.size(); }
  // Returns the next row to fill (columns() doubles), or nullptr when full.
  double* NewRow();
  std::size_t rows() const { return rows_; }
  const std::string& name(std::size_t c) const { return names_[c]; }
  // Index of the column called `name`, or -1.
  int Column(const std::string& name) const;
  double value(std::size_t row, std::size_t col) const { return data_[row * names_.size() + col]; }

  // CSV with a header row, written atomically. Returns false on I/O failure.
  bool WriteCsv(const std::string& path) const;

 private:
  std::vector<std::string> names_;
  std::vector<double> data_;
  std::size_t capacity_;
  std::size_t rows_ = 0;
};

// Column names of log.csv, in order (see docs/log_format.md).
std::vector<std::string> StandardLogColumns();

}  // namespace alphred

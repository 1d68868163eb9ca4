// The time-series log: fixed columns, rows recorded into memory allocated at construction (no
// allocation in the loop), written as CSV at the end. Columns are documented in
// docs/log_format.md; log.csv holds simulated quantities only, so the same scenario and seed
// give the same file bit for bit. Wall-clock timings go to timing.csv. Ours rather than a CSV
// library's: a row is recorded in the control loop, which must not allocate or format.
//
// Memory is bounded whatever the run's length (issue 15 item 4): a log that fits in
// `resident_limit_bytes` is kept whole in memory; a longer one is streamed. Its rows go into
// one of two blocks of `block_bytes`; a full block is handed to a writer thread, which appends
// it to an unnamed temporary file (O_TMPFILE in `spill_dir`, so nothing is left behind even by
// a SIGKILL) while the loop fills the other. Rows already on disk are read back through a
// one-block cache, so every reader (value(), Row(), WriteCsv) sees the same log either way.
// Rows are written and read on one thread (the simulation's); the writer thread only ever
// touches a block handed to it.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace alphred {

struct LogBufferOptions {
  std::size_t resident_limit_bytes = std::size_t{128} << 20;   // whole log in memory up to here
  std::size_t block_bytes = std::size_t{8} << 20;              // each of the two streaming blocks
  std::string spill_dir;                                       // "": the system's temporary folder
};

class LogBuffer {
 public:
  // Throws std::runtime_error naming the folder when a streamed log's file cannot be created.
  LogBuffer(std::vector<std::string> columns, std::size_t max_rows, LogBufferOptions options = {});
  ~LogBuffer();
  LogBuffer(const LogBuffer&) = delete;
  LogBuffer& operator=(const LogBuffer&) = delete;

  std::size_t columns() const { return names_.size(); }
  // Returns the next row to fill (columns() doubles), or nullptr when full. No allocation; when
  // streaming, waits for the writer thread only if the disk fell a whole block behind.
  double* NewRow();
  std::size_t rows() const { return rows_; }
  const std::string& name(std::size_t c) const { return names_[c]; }
  // Index of the column called `name`, or -1.
  int Column(const std::string& name) const;
  // Row `row` (< rows()), columns() values. The pointer is valid until the next call of Row(),
  // value() or NewRow(). Reading a streamed row from disk allocates the cache once.
  const double* Row(std::size_t row) const;
  double value(std::size_t row, std::size_t col) const {
    return streaming_ ? Row(row)[col] : data_[row * names_.size() + col];
  }
  bool streaming() const { return streaming_; }
  // The first I/O error of the streamed file ("" if none); rows recorded after it are lost,
  // and WriteCsv fails with it.
  std::string error() const;

  // CSV with a header row, written atomically (PATH.tmp, then rename) and a block at a time.
  // Returns false on I/O failure.
  bool WriteCsv(const std::string& path) const;

 private:
  void WriterLoop();
  void WaitForWriter() const;   // until no block is being written

  std::vector<std::string> names_;
  std::size_t capacity_;
  std::size_t rows_ = 0;
  bool streaming_ = false;
  std::vector<double> data_;    // resident: the whole log

  // Streaming.
  std::size_t block_rows_ = 0;
  std::vector<double> blocks_[2];
  int active_ = 0;              // the block NewRow fills
  std::size_t filled_ = 0;      // rows in the active block
  std::size_t spilled_rows_ = 0;   // rows handed to the writer (on disk once it is idle)
  int fd_ = -1;
  mutable std::vector<double> cache_;   // one block read back from disk
  mutable std::size_t cache_first_row_ = 0, cache_rows_ = 0;

  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  int pending_ = -1;            // block waiting for / being written by the writer, or -1
  bool stop_ = false;
  std::string error_;
  std::thread writer_;
};

// Column names of log.csv, in order (see docs/log_format.md).
std::vector<std::string> StandardLogColumns();

}  // namespace alphred

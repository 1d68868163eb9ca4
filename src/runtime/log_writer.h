// LogWriter: one row of log.csv (docs/log_format.md) per log tick from the stack's messages
// and the HAL's ground truth, into a LogBuffer (whole in memory, or streamed through a
// temporary file for a long run: runtime/log_buffer.h); log.csv is written at the end.
// Simulation only (the truth columns). No allocation per row.
#pragma once

#include <cstddef>

#include "hal/robot_interface.h"
#include "runtime/log_buffer.h"
#include "runtime/stack.h"

namespace alphred {

class LogWriter {
 public:
  explicit LogWriter(std::size_t max_rows) : log_(StandardLogColumns(), max_rows) {}

  // Appends a row (drops it when the buffer is full). `robot` must have ground truth.
  void Row(const Stack& stack, const hal::RobotInterface& robot);
  const LogBuffer& log() const { return log_; }

 private:
  LogBuffer log_;
};

}  // namespace alphred

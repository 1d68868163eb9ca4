#include "runtime/log_buffer.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace alphred {

LogBuffer::LogBuffer(std::vector<std::string> columns, std::size_t max_rows, LogBufferOptions options)
    : names_(std::move(columns)), capacity_(max_rows) {
  const std::size_t row_bytes = std::max<std::size_t>(1, names_.size()) * sizeof(double);
  if (max_rows <= options.resident_limit_bytes / row_bytes) {
    data_.assign(names_.size() * max_rows, 0.0);
    return;
  }
  streaming_ = true;
  block_rows_ = std::max<std::size_t>(1, options.block_bytes / row_bytes);
  const std::string dir = options.spill_dir.empty() ? std::filesystem::temp_directory_path().string() : options.spill_dir;
  // Unnamed, so it vanishes with the process however it ends; mkstemp + unlink where the file
  // system has no O_TMPFILE.
  fd_ = ::open(dir.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
  if (fd_ < 0) {
    std::string name = (std::filesystem::path(dir) / "alphred-log-XXXXXX").string();
    fd_ = ::mkostemp(name.data(), O_CLOEXEC);
    if (fd_ >= 0) ::unlink(name.c_str());
  }
  if (fd_ < 0)
    throw std::runtime_error("cannot create the log's temporary file in " + dir + ": " + std::strerror(errno));
  for (std::vector<double>& b : blocks_) b.assign(names_.size() * block_rows_, 0.0);
  writer_ = std::thread([this] { WriterLoop(); });
}

LogBuffer::~LogBuffer() {
  if (!streaming_) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  writer_.join();
  ::close(fd_);
}

double* LogBuffer::NewRow() {
  if (rows_ >= capacity_) return nullptr;
  const std::size_t n = names_.size();
  if (!streaming_) return data_.data() + n * rows_++;
  if (filled_ == block_rows_) {
    // Hand the full block to the writer; the other one is free once its own write is done.
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [this] { return pending_ < 0; });
    pending_ = active_;
    lock.unlock();
    cv_.notify_all();
    spilled_rows_ += block_rows_;
    active_ ^= 1;
    filled_ = 0;
  }
  ++rows_;
  return blocks_[active_].data() + n * filled_++;
}

void LogBuffer::WriterLoop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    cv_.wait(lock, [this] { return stop_ || pending_ >= 0; });
    if (pending_ < 0) return;   // stopped with nothing left to write
    const bool failed = !error_.empty();
    const std::vector<double>& block = blocks_[pending_];
    lock.unlock();
    std::string what;
    if (!failed) {
      const char* p = reinterpret_cast<const char*>(block.data());
      std::size_t left = block.size() * sizeof(double);
      while (left > 0) {
        const ssize_t w = ::write(fd_, p, left);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) {
          what = std::string("cannot write the log's temporary file: ") + std::strerror(w < 0 ? errno : ENOSPC);
          break;
        }
        p += w;
        left -= static_cast<std::size_t>(w);
      }
    }
    lock.lock();
    if (!what.empty() && error_.empty()) error_ = what;
    pending_ = -1;
    cv_.notify_all();
  }
}

void LogBuffer::WaitForWriter() const {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait(lock, [this] { return pending_ < 0; });
}

std::string LogBuffer::error() const {
  if (!streaming_) return "";
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

const double* LogBuffer::Row(std::size_t row) const {
  const std::size_t n = names_.size();
  if (!streaming_) return data_.data() + n * row;
  if (row >= spilled_rows_) return blocks_[active_].data() + n * (row - spilled_rows_);
  if (row >= cache_first_row_ && row < cache_first_row_ + cache_rows_) return cache_.data() + n * (row - cache_first_row_);
  WaitForWriter();
  cache_.resize(n * block_rows_);
  cache_first_row_ = row / block_rows_ * block_rows_;
  cache_rows_ = block_rows_;
  const std::size_t bytes = cache_.size() * sizeof(double);
  char* p = reinterpret_cast<char*>(cache_.data());
  std::size_t done = 0;
  while (done < bytes) {
    const ssize_t r = ::pread(fd_, p + done, bytes - done, static_cast<off_t>(cache_first_row_ * n * sizeof(double) + done));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    done += static_cast<std::size_t>(r);
  }
  // A block the writer could not write reads as NaN; error() and WriteCsv say why.
  if (done < bytes) std::fill(cache_.begin() + static_cast<long>(done / sizeof(double)), cache_.end(), std::nan(""));
  return cache_.data() + n * (row - cache_first_row_);
}

int LogBuffer::Column(const std::string& name) const {
  for (std::size_t c = 0; c < names_.size(); ++c)
    if (names_[c] == name) return static_cast<int>(c);
  return -1;
}

bool LogBuffer::WriteCsv(const std::string& path) const {
  if (!error().empty()) return false;
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) return false;
  std::string text;
  text.reserve((std::size_t{1} << 20) + 64 * names_.size());
  for (std::size_t c = 0; c < names_.size(); ++c) {
    if (c) text += ',';
    text += names_[c];
  }
  text += '\n';
  bool ok = true;
  char buf[32];
  for (std::size_t r = 0; r < rows_ && ok; ++r) {
    const double* row = Row(r);
    for (std::size_t c = 0; c < names_.size(); ++c) {
      if (c) text += ',';
      std::snprintf(buf, sizeof(buf), "%.9g", row[c]);
      text += buf;
    }
    text += '\n';
    if (text.size() >= (std::size_t{1} << 20)) {
      ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
      text.clear();
    }
  }
  if (ok) ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  ok = std::fflush(f) == 0 && ok;
  ok = std::fclose(f) == 0 && ok;
  ok = ok && error().empty() && std::rename(tmp.c_str(), path.c_str()) == 0;
  if (!ok) std::remove(tmp.c_str());
  return ok;
}

std::vector<std::string> StandardLogColumns() {
  std::vector<std::string> c = {"t_s"};
  const char* base[] = {"base_x_m", "base_y_m", "base_z_m", "roll_rad", "pitch_rad", "yaw_rad",
                        "vx_W_mps", "vy_W_mps", "vz_W_mps", "wx_B_radps", "wy_B_radps", "wz_B_radps"};
  for (const char* b : base) c.push_back(b);
  for (const char* b : base) c.push_back(std::string("des_") + b);
  c.push_back("cmd_vx_mps");
  c.push_back("cmd_vy_mps");
  c.push_back("cmd_yaw_rate_radps");
  const char* joints[] = {"hip_yaw", "hip_pitch", "knee"};
  for (int i = 1; i <= 4; ++i) {
    for (const char* j : joints) {
      const std::string n = "limb" + std::to_string(i) + "_" + j;
      for (const char* p : {"q_des_", "q_", "qd_des_", "qd_", "tau_cmd_", "tau_"}) c.push_back(p + n);
    }
  }
  for (int i = 1; i <= 4; ++i) {
    const std::string l = "limb" + std::to_string(i);
    c.push_back("contact_des_" + l);
    c.push_back("contact_" + l);
    c.push_back("contact_p_" + l);
    c.push_back("fx_" + l + "_n");
    c.push_back("fy_" + l + "_n");
    c.push_back("fz_" + l + "_n");
    c.push_back("foot_x_" + l + "_m");
    c.push_back("foot_y_" + l + "_m");
    c.push_back("foot_z_" + l + "_m");
    c.push_back("limb_state_" + l);
  }
  c.push_back("solver_failures");
  c.push_back("rejected_commands");
  // The state estimator's output (equal to the base columns for estimator: ground_truth).
  const char* est[] = {"est_base_x_m", "est_base_y_m", "est_base_z_m", "est_roll_rad", "est_pitch_rad", "est_yaw_rad",
                       "est_vx_W_mps", "est_vy_W_mps", "est_vz_W_mps"};
  for (const char* e : est) c.push_back(e);
  return c;
}

}  // namespace alphred

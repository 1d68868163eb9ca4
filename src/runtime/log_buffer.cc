#include "runtime/log_buffer.h"

#include <cstdio>

#include "core/atomic_file.h"

namespace alphred {

LogBuffer::LogBuffer(std::vector<std::string> columns, std::size_t max_rows)
    : names_(std::move(columns)), data_(names_.size() * max_rows, 0.0), capacity_(max_rows) {}

double* LogBuffer::NewRow() {
  if (rows_ >= capacity_) return nullptr;
  return data_.data() + names_.size() * rows_++;
}

int LogBuffer::Column(const std::string& name) const {
  for (std::size_t c = 0; c < names_.size(); ++c)
    if (names_[c] == name) return static_cast<int>(c);
  return -1;
}

bool LogBuffer::WriteCsv(const std::string& path) const {
  std::string text;
  text.reserve(rows_ * names_.size() * 12 + 4096);
  for (std::size_t c = 0; c < names_.size(); ++c) {
    if (c) text += ',';
    text += names_[c];
  }
  text += '\n';
  char buf[32];
  for (std::size_t r = 0; r < rows_; ++r) {
    const double* row = data_.data() + r * names_.size();
    for (std::size_t c = 0; c < names_.size(); ++c) {
      if (c) text += ',';
      std::snprintf(buf, sizeof(buf), "%.9g", row[c]);
      text += buf;
    }
    text += '\n';
  }
  return WriteFileAtomic(path, text);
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

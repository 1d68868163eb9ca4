// PNG plots of an `alphred run` time-series log, drawn by gnuplot (as D Fig. 4.9-4.12: desired
// dashed red, actual solid black, one panel per axis).
//
// The log is a CSV with one header row; the columns used are
//   t_s
//   base_x_m base_y_m base_z_m roll_rad pitch_rad yaw_rad vx_W_mps vy_W_mps vz_W_mps
//   wx_B_radps wy_B_radps wz_B_radps, and each again with the prefix des_
//   per joint j in limb{1..4}_{hip_yaw,hip_pitch,knee}: tau_cmd_<j>, tau_<j>
//   per limb i in 1..4: contact_des_limb<i>, contact_limb<i> (0/1)
// Other columns are ignored. Files written into out_dir:
//   position.png      x, y, z                      (base_*_m vs des_base_*_m)
//   velocity.png      vx, vy, vz in W              (v*_W_mps)
//   orientation.png   roll, pitch, yaw             (*_rad)
//   angular_rate.png  wx, wy, wz in B              (w*_B_radps)
//   contacts.png      per limb: desired vs measured contact as bars over time
//   joint_torques.png per limb and joint: commanded vs applied torque
// A plot whose columns are missing is skipped and reported, not an error.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace alphred::render {

enum class PlotStatus {
  kOk,
  kBadLog,         // the log cannot be read or is not a numeric CSV with a t_s column
  kBadOutput,      // out_dir cannot be created or a path cannot be given to gnuplot
  kGnuplotFailed,  // gnuplot is missing, failed, or did not write a file
};

std::string_view to_string(PlotStatus status);

struct SkippedPlot {
  std::string file;                          // e.g. "contacts.png"
  std::vector<std::string> missing_columns;  // the log's missing columns that it needs
};

struct PlotResult {
  PlotStatus status = PlotStatus::kOk;
  std::string error;                 // one line, set when status != kOk
  std::vector<std::string> written;  // paths of the PNGs written, in the order above
  std::vector<SkippedPlot> skipped;  // plots left out for missing columns
  bool ok() const { return status == PlotStatus::kOk; }
};

struct PlotOptions {
  std::string gnuplot = "gnuplot";  // program name (looked up on PATH) or path
  int width_px = 1200;
  int height_px = 900;
};

// Reads log_csv, creates out_dir if needed and writes the PNGs. A skipped plot's file is
// removed from out_dir if an earlier run left one, so the folder matches the result.
PlotResult PlotLog(const std::string& log_csv, const std::string& out_dir,
                   const PlotOptions& options = {});

}  // namespace alphred::render

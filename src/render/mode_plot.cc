#include "render/mode_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "render/gnuplot_util.h"

namespace alphred::render {
namespace {

namespace fs = std::filesystem;

// The rows of the upper panel, bottom to top; transitions above them.
const char* const kStates[] = {"lying", "omni", "dynamic", "caster", "tripod", "biped", "pronk"};
constexpr int kNumStates = 7;

int Row(const std::string& mode) {
  for (int i = 0; i < kNumStates; ++i)
    if (mode == kStates[i]) return i;
  return -1;
}

}  // namespace

PlotResult PlotModeTimeline(const std::vector<ModeSpan>& modes, const std::vector<TransitionSpan>& transitions,
                            const std::string& png_path, const PlotOptions& options) {
  PlotResult result;
  if (modes.empty()) return result;
  const auto fail = [&result](PlotStatus status, std::string error) {
    result.status = status;
    result.error = std::move(error);
    return result;
  };
  std::string quoted;
  if (!GnuplotQuote(png_path, &quoted)) return fail(PlotStatus::kBadOutput, "output path '" + png_path + "' contains a line break");
  std::error_code ec;
  const fs::path parent = fs::path(png_path).parent_path();
  if (!parent.empty()) fs::create_directories(parent, ec);
  if (!parent.empty() && !fs::is_directory(parent)) return fail(PlotStatus::kBadOutput, "cannot create output folder '" + parent.string() + "'");

  double t_end = 0.0;
  for (const ModeSpan& m : modes) t_end = std::max(t_end, m.t_exit_s);
  std::ostringstream gp;
  char buf[160];
  // Boxes: x centre, y centre, half width, half height.
  gp << "$modes << EOD\n";
  for (const ModeSpan& m : modes) {
    const int row = Row(m.mode);
    if (row < 0) continue;
    std::snprintf(buf, sizeof(buf), "%.6f %d %.6f 0.35\n", 0.5 * (m.t_enter_s + m.t_exit_s), row, 0.5 * (m.t_exit_s - m.t_enter_s));
    gp << buf;
  }
  gp << "EOD\n$ok << EOD\n";
  for (const TransitionSpan& t : transitions) {
    if (!t.ok) continue;
    std::snprintf(buf, sizeof(buf), "%.6f %d %.6f 0.3\n", 0.5 * (t.t_start_s + t.t_end_s), kNumStates, std::max(0.5 * (t.t_end_s - t.t_start_s), 0.02));
    gp << buf;
  }
  gp << "EOD\n$failed << EOD\n";
  for (const TransitionSpan& t : transitions) {
    if (t.ok) continue;
    std::snprintf(buf, sizeof(buf), "%.6f %d %.6f 0.3\n", 0.5 * (t.t_start_s + t.t_end_s), kNumStates, std::max(0.5 * (t.t_end_s - t.t_start_s), 0.02));
    gp << buf;
  }
  gp << "EOD\n$margin << EOD\n";
  bool any_margin = false;
  double m_lo = 0.0, m_hi = 0.05;   // the zero line always shows
  for (const TransitionSpan& t : transitions) {
    if (!std::isfinite(t.min_support_margin_m)) continue;
    m_lo = std::min(m_lo, t.min_support_margin_m);
    m_hi = std::max(m_hi, t.min_support_margin_m);
    std::snprintf(buf, sizeof(buf), "%.6f %.6f %d\n", t.t_end_s, t.min_support_margin_m, t.ok ? 1 : 0);
    gp << buf;
    any_margin = true;
  }
  if (!any_margin) gp << "0 0 2\n";   // an empty block would stop the plot; colour 2 is never drawn
  gp << "EOD\n";
  gp << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
     << "  set terminal pngcairo size " << options.width_px << "," << options.height_px << " font ',10' noenhanced\n"
     << "} else {\n"
     << "  set terminal png size " << options.width_px << "," << options.height_px << " noenhanced\n"
     << "}\n"
     << "set output " << quoted << "\n"
     << "set multiplot layout 2,1 title 'mode timeline'\n"
     << "set grid\nset xrange [0:" << t_end << "]\nset yrange [-0.6:" << kNumStates + 0.6 << "]\n"
     << "set ytics (";
  for (int i = 0; i < kNumStates; ++i) gp << "'" << kStates[i] << "' " << i << ", ";
  gp << "'transitions' " << kNumStates << ")\nset xlabel 't (s)'\nset key off\nset style fill solid 0.8\n"
     << "plot $modes using 1:2:3:4 with boxxyerror lc rgb '#3060c0', "
     << "$ok using 1:2:3:4 with boxxyerror lc rgb '#20a020', "
     << "$failed using 1:2:3:4 with boxxyerror lc rgb '#d02020'\n"
     << "set yrange [" << m_lo - 0.01 << ":" << m_hi + 0.01 << "]\nset ytics auto\nset ylabel 'min support margin (m)'\nset key top right\n"
     << "plot $margin using 1:($3 == 1 ? $2 : 1/0) with points pt 7 ps 1.5 lc rgb '#20a020' title 'completed', "
     << "$margin using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 1.5 lc rgb '#d02020' title 'failed', "
     << "0 with lines lc rgb '#000000' title 'CoM on the support boundary'\n"
     << "unset multiplot\n";
  std::string error;
  const PlotStatus run = RunGnuplot(options.gnuplot, gp.str(), {png_path}, &error);
  if (run != PlotStatus::kOk) return fail(run, error);
  result.written.push_back(png_path);
  return result;
}

}  // namespace alphred::render

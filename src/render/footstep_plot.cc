#include "render/footstep_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>

#include "core/config_error.h"
#include "render/gnuplot_util.h"

namespace alphred::render {
namespace {

namespace fs = std::filesystem;

std::string Hex(const std::array<int, 3>& rgb) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
  return buf;
}

// CoP colour at plan-time fraction f in [0, 1]: orange (255, 140, 0) to purple (170, 0, 200).
// Its blue and green never both vanish, so it stays far from the red crosses, and red stays
// high, far from the blue and green markers.
int CopRgb(double f) {
  f = std::clamp(f, 0.0, 1.0);
  const int r = static_cast<int>(std::lround(255 - 85 * f));
  const int g = static_cast<int>(std::lround(140 - 140 * f));
  const int b = static_cast<int>(std::lround(200 * f));
  return (r << 16) | (g << 8) | b;
}

struct Bounds {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  void Add(double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  bool empty() const { return !(x0 <= x1); }
};

// The map's cell edge: the smallest spacing between distinct cell centres (the map is a grid).
double CellSize(const std::vector<PlanMapCell>& map) {
  std::vector<float> xs;
  for (const PlanMapCell& c : map) xs.push_back(c.x_W_m);
  std::sort(xs.begin(), xs.end());
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < xs.size(); ++i) {
    const double d = static_cast<double>(xs[i]) - xs[i - 1];
    if (d > 1e-4) best = std::min(best, d);
  }
  return std::isfinite(best) ? best : 0.02;
}

void Block(std::ostringstream& gp, const char* name, const std::vector<std::array<double, 3>>& rows, bool third) {
  gp << "$" << name << " << EOD\n";
  char buf[96];
  for (const auto& r : rows) {
    if (third) {
      std::snprintf(buf, sizeof(buf), "%.6f %.6f %.9g\n", r[0], r[1], r[2]);
    } else {
      std::snprintf(buf, sizeof(buf), "%.6f %.6f\n", r[0], r[1]);
    }
    gp << buf;
  }
  gp << "EOD\n";
}

void PlanScript(std::ostringstream& gp, const PlanRecordW& p, const std::string& quoted_output) {
  Bounds b;
  std::vector<std::array<double, 3>> map, com, cop, start, nominal, adjusted, optimized;
  double h0 = std::numeric_limits<double>::infinity(), h1 = -h0;
  for (const PlanMapCell& c : p.map) {
    if (!std::isfinite(c.height_m)) continue;
    map.push_back({c.x_W_m, c.y_W_m, c.height_m});
    h0 = std::min(h0, static_cast<double>(c.height_m));
    h1 = std::max(h1, static_cast<double>(c.height_m));
    b.Add(c.x_W_m, c.y_W_m);
  }
  const double T = p.duration_s > 0 ? p.duration_s : 1.0;
  for (const PlanPathPoint& q : p.com_W) {
    com.push_back({q.p_W_m.x(), q.p_W_m.y(), 0.0});
    b.Add(q.p_W_m.x(), q.p_W_m.y());
  }
  for (const PlanPathPoint& q : p.cop_W) {
    cop.push_back({q.p_W_m.x(), q.p_W_m.y(), static_cast<double>(CopRgb(q.t_s / T))});
    b.Add(q.p_W_m.x(), q.p_W_m.y());
  }
  for (const PlanFootW& f : p.feet) {
    if (f.steps.empty()) continue;
    start.push_back({f.p0_W_m.x(), f.p0_W_m.y(), 0.0});
    b.Add(f.p0_W_m.x(), f.p0_W_m.y());
    for (const PlanStepW& s : f.steps) {
      nominal.push_back({s.nominal_W_m.x(), s.nominal_W_m.y(), 0.0});
      adjusted.push_back({s.adjusted_W_m.x(), s.adjusted_W_m.y(), 0.0});
      optimized.push_back({s.optimized_W_m.x(), s.optimized_W_m.y(), 0.0});
      for (const Vec3* v : {&s.nominal_W_m, &s.adjusted_W_m, &s.optimized_W_m}) b.Add(v->x(), v->y());
    }
  }
  if (b.empty()) b.Add(p.origin_W_m.x(), p.origin_W_m.y());
  const double margin = 0.1;
  if (!(h0 <= h1)) h0 = h1 = 0.0;
  if (h1 - h0 < 0.01) h1 = h0 + 0.01;

  char title[256];
  std::snprintf(title, sizeof(title), "plan %d: %s, %s; starts at %.2f s, solve %.1f ms, %d iterations", p.index,
                p.status.c_str(), p.used ? "used" : "not used", p.t_start_s, p.solve_ms, p.iterations);
  std::string quoted_title;
  if (!GnuplotQuote(title, &quoted_title)) quoted_title = "''";
  gp << "set output " << quoted_output << "\n"
     << "set title " << quoted_title << "\n";
  gp << "set xrange [" << b.x0 - margin << ":" << b.x1 + margin << "]\n"
     << "set yrange [" << b.y0 - margin << ":" << b.y1 + margin << "]\n"
     << "set cbrange [" << h0 << ":" << h1 << "]\n";
  Block(gp, "map", map, true);
  Block(gp, "com", com, false);
  Block(gp, "cop", cop, true);
  Block(gp, "start", start, false);
  Block(gp, "nominal", nominal, false);
  Block(gp, "adjusted", adjusted, false);
  Block(gp, "optimized", optimized, false);
  std::vector<std::string> clauses;
  // A little over half a cell, so neighbouring cells overlap instead of showing anti-aliased seams.
  const double half = 0.52 * CellSize(p.map);
  if (!map.empty()) {
    clauses.push_back("$map using 1:2:(" + std::to_string(half) + "):(" + std::to_string(half) +
                      "):3 with boxxyerror fs solid 1.0 noborder lc palette notitle");
  }
  if (!com.empty()) clauses.push_back("$com using 1:2 with lines lw 2 lc rgb '#000090' title 'CoM path'");
  if (!cop.empty()) {
    clauses.push_back("$cop using 1:2:3 with points pt 7 ps 0.7 lc rgb variable title 'CoP path (orange: start, purple: end)'");
  }
  if (!start.empty()) clauses.push_back("$start using 1:2 with points pt 6 ps 2 lw 1.5 lc rgb 'black' title 'start footholds'");
  if (!nominal.empty()) {
    clauses.push_back("$nominal using 1:2 with points pt 5 ps 2.2 lc rgb '" + Hex(kNominalRgb) + "' title 'nominal'");
    clauses.push_back("$adjusted using 1:2 with points pt 13 ps 2.6 lc rgb '" + Hex(kAdjustedRgb) +
                      "' title 'vision-adjusted'");
    clauses.push_back("$optimized using 1:2 with points pt 2 ps 2.4 lw 3 lc rgb '" + Hex(kOptimizedRgb) +
                      "' title 'optimized'");
  }
  if (clauses.empty()) clauses.push_back("NaN notitle");
  gp << "plot ";
  for (std::size_t i = 0; i < clauses.size(); ++i) gp << (i ? ", \\\n     " : "") << clauses[i];
  gp << "\nset output\n";
}

}  // namespace

PlotResult PlotFootsteps(const std::vector<PlanRecordW>& plans, const std::vector<std::string>& png_paths,
                         const FootstepPlotOptions& options) {
  PlotResult result;
  const auto fail = [&result](PlotStatus status, std::string error) {
    result.status = status;
    result.error = std::move(error);
    result.written.clear();
    return result;
  };
  if (plans.size() != png_paths.size()) return fail(PlotStatus::kBadOutput, "one output path per plan needed");
  if (plans.empty()) return result;
  std::ostringstream gp;
  gp << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
     << "  set terminal pngcairo size " << options.width_px << "," << options.height_px << " font ',10' noenhanced\n"
     << "} else {\n"
     << "  set terminal png size " << options.width_px << "," << options.height_px << " noenhanced\n"
     << "}\n"
     << "set size ratio -1\nset grid front lc rgb '#808080'\n"
     << "set xlabel 'x_W (m)'\nset ylabel 'y_W (m)'\nset cblabel 'terrain height (m)'\n"
     << "set palette defined (0 '" << Hex(kMapLowRgb) << "', 0.5 '#8c7a60', 1 '" << Hex(kMapHighRgb) << "')\n"
     << "set key outside bottom center horizontal maxrows 2 box opaque\nset bmargin 7\n";
  std::error_code ec;
  for (std::size_t i = 0; i < plans.size(); ++i) {
    const fs::path parent = fs::path(png_paths[i]).parent_path();
    if (!parent.empty()) fs::create_directories(parent, ec);
    if (!parent.empty() && !fs::is_directory(parent)) {
      return fail(PlotStatus::kBadOutput, "cannot create output folder '" + parent.string() + "'");
    }
    std::string quoted;
    if (!GnuplotQuote(png_paths[i], &quoted)) {
      return fail(PlotStatus::kBadOutput, "output path '" + png_paths[i] + "' contains a line break");
    }
    PlanScript(gp, plans[i], quoted);
  }
  std::string error;
  const PlotStatus run = RunGnuplot(options.gnuplot, gp.str(), png_paths, &error);
  if (run != PlotStatus::kOk) return fail(run, error);
  result.written = png_paths;
  return result;
}

PlotResult PlotPlanFolder(const std::string& plans_dir, const std::string& out_dir, const FootstepPlotOptions& options) {
  PlotResult result;
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(plans_dir, ec)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name.rfind("plan_", 0) == 0 && e.path().extension() == ".json") files.push_back(e.path());
  }
  if (ec) {
    result.status = PlotStatus::kBadLog;
    result.error = "cannot read folder '" + plans_dir + "': " + ec.message();
    return result;
  }
  std::sort(files.begin(), files.end());
  RemovePlanFiles(out_dir, ".png");   // pictures of plans no longer in plans_dir
  std::vector<PlanRecordW> plans;
  std::vector<std::string> outputs;
  for (const fs::path& f : files) {
    try {
      plans.push_back(ReadPlanRecordJson(f.string()));
    } catch (const ConfigError& e) {
      result.status = PlotStatus::kBadLog;
      result.error = e.what();
      return result;
    }
    outputs.push_back((fs::path(out_dir) / f.filename().replace_extension(".png")).string());
  }
  return PlotFootsteps(plans, outputs, options);
}

}  // namespace alphred::render

#include "app/plot_command.h"

#include <cstdio>
#include <filesystem>
#include <string>

#include "render/footstep_plot.h"
#include "render/plot.h"

namespace alphred::app {
namespace {

namespace fs = std::filesystem;

const char* kHelp =
    "usage: alphred plot DIR|LOG.csv [--out DIR]\n"
    "\n"
    "Turns a run's log.csv (a file, or the folder `alphred run` wrote) into PNG plots:\n"
    "position, velocity, orientation and angular rate, desired (dashed red) vs actual (black),\n"
    "foot contact timelines and joint torques; when the folder has plans/ (planner zmp_qp |\n"
    "nlp), one footstep plan picture per plan (plan_NNN.png: nominal, vision-adjusted and\n"
    "optimized footholds over the elevation map with the CoM and CoP paths, D Fig. 3.8).\n"
    "Output: --out, default <run folder>/plots.\n"
    "Needs gnuplot (scripts/setup.sh installs gnuplot-nox).\n";

}  // namespace

int PlotCommand(int argc, char** argv) {
  std::string input, out;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "--out") {
      if (++i >= argc) {
        std::fputs("alphred plot: --out needs a folder\n", stderr);
        return 2;
      }
      out = argv[i];
    } else if (input.empty() && (a.empty() || a[0] != '-')) {
      input = a;
    } else {
      std::fprintf(stderr, "alphred plot: unexpected argument '%s' (see --help)\n", a.c_str());
      return 2;
    }
  }
  if (input.empty()) {
    std::fputs("alphred plot: no log given (see --help)\n", stderr);
    return 2;
  }
  fs::path log = input;
  if (fs::is_directory(log)) log /= "log.csv";
  if (!fs::exists(log)) {
    std::fprintf(stderr, "alphred plot: %s: no such file\n", log.string().c_str());
    return 2;
  }
  if (out.empty()) out = (log.parent_path() / "plots").string();
  const render::PlotResult r = render::PlotLog(log.string(), out);
  if (!r.ok()) {
    std::fprintf(stderr, "alphred plot: %s\n", r.error.c_str());
    return r.status == render::PlotStatus::kGnuplotFailed ? 1 : 2;
  }
  for (const auto& f : r.written) std::printf("wrote %s\n", f.c_str());
  const fs::path plans = log.parent_path() / "plans";
  if (fs::is_directory(plans)) {
    const render::PlotResult pr = render::PlotPlanFolder(plans.string(), out);
    if (!pr.ok()) {
      std::fprintf(stderr, "alphred plot: %s\n", pr.error.c_str());
      return pr.status == render::PlotStatus::kGnuplotFailed ? 1 : 2;
    }
    for (const auto& f : pr.written) std::printf("wrote %s\n", f.c_str());
  }
  for (const auto& s : r.skipped) {
    std::string cols;
    for (const auto& c : s.missing_columns) cols += (cols.empty() ? "" : ", ") + c;
    std::printf("skipped %s (log has no %s)\n", s.file.c_str(), cols.c_str());
  }
  return 0;
}

}  // namespace alphred::app

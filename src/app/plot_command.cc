#include "app/plot_command.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "render/footstep_plot.h"
#include "render/plot.h"

namespace alphred::app {
namespace {

namespace fs = std::filesystem;

const char* kHelp =
    "Turns a run's log.csv (a file, or the folder `alphred run` wrote) into PNG plots:\n"
    "position, velocity, orientation and angular rate, desired (dashed red) vs actual (black),\n"
    "foot contact timelines and joint torques; when the folder has plans/ (planner zmp_qp |\n"
    "nlp), one footstep plan picture per plan (plan_NNN.png: nominal, vision-adjusted and\n"
    "optimized footholds over the elevation map with the CoM and CoP paths, D Fig. 3.8).\n"
    "Output: --out, default <run folder>/plots.\n"
    "Needs gnuplot (scripts/setup.sh installs gnuplot-nox).\n";

int Plot(const std::string& input, std::string out) {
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

}  // namespace

CommandRunner SetUpPlotCommand(Arguments& sub) {
  struct Options {
    std::string log, out;
  };
  auto o = std::make_shared<Options>();
  sub.Option("log", o->log, "a run's folder or its log.csv").Required().TypeName("DIR|LOG.csv");
  sub.Option("--out", o->out, "the folder for the PNGs (default <run folder>/plots)").TypeName("DIR");
  sub.Footer(kHelp);
  return [o] { return Plot(o->log, o->out); };
}

}  // namespace alphred::app

// Footstep plan pictures, as D Fig. 3.8-3.10, drawn by gnuplot: one PNG per plan, top view of
// the world frame W (axes in metres, equal aspect) with
//   the elevation map's cells as a height colour image underneath (colour bar: height, m),
//   the feet's start footholds        black open circles,
//   nominal footholds                 blue squares     (kNominalRgb),
//   vision-adjusted footholds         green diamonds   (kAdjustedRgb),
//   optimized footholds               red crosses      (kOptimizedRgb),
//   the CoM path                      a dark blue line,
//   the CoP path                      dots coloured by plan time (orange at 0 to purple at T).
// The marker colours are fixed here so a test can find them in the image; the map's palette
// (grey-brown to sand) and the CoP colours never come near them.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "render/plot.h"
#include "record/plan_file.h"

namespace alphred::render {

inline constexpr std::array<int, 3> kNominalRgb = {0, 64, 255};
inline constexpr std::array<int, 3> kAdjustedRgb = {0, 176, 0};
inline constexpr std::array<int, 3> kOptimizedRgb = {224, 0, 0};
// The map's palette ends: the lowest and the highest cell (a grey-brown to sand ramp).
inline constexpr std::array<int, 3> kMapLowRgb = {0x3a, 0x35, 0x30};
inline constexpr std::array<int, 3> kMapHighRgb = {0xee, 0xe4, 0xc8};

struct FootstepPlotOptions {
  std::string gnuplot = "gnuplot";  // program name (looked up on PATH) or path
  int width_px = 1000;
  int height_px = 900;
};

// Draws every plan of `plans` into the PNG of the same index in `png_paths` (one gnuplot
// process for all). Parts a plan does not have (no map, no steps) are left out.
PlotResult PlotFootsteps(const std::vector<PlanRecordW>& plans, const std::vector<std::string>& png_paths,
                         const FootstepPlotOptions& options = {});

// Reads every plans_dir/plan_*.json (ReadPlanRecordJson; a bad file gives kBadLog naming the
// file and the field) and draws out_dir/plan_*.png of the same name, removing other
// out_dir/plan_*.png first. No plan files: kOk with nothing written.
PlotResult PlotPlanFolder(const std::string& plans_dir, const std::string& out_dir,
                          const FootstepPlotOptions& options = {});

}  // namespace alphred::render

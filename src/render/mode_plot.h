// The mode timeline of a run with mode changes (issue 12 item 7), drawn by gnuplot into one
// PNG: top, the machine's state over time as one row per state (lying, omni, dynamic, caster,
// tripod, biped, pronk), with each transition as a bar above the states (green completed, red
// failed or refused); bottom, each transition's minimum CoM support margin at its end (m),
// with the zero line: a quasi-static transition stays above it.
#pragma once

#include <string>
#include <vector>

#include "render/plot.h"

namespace alphred::render {

struct ModeSpan {
  std::string mode;   // one of the machine's state names
  double t_enter_s = 0.0, t_exit_s = 0.0;
};

struct TransitionSpan {
  std::string from, to;
  double t_start_s = 0.0, t_end_s = 0.0;
  bool ok = false;
  double min_support_margin_m = 0.0;   // NaN: none reported (left out of the lower panel)
};

// Writes png_path (its folder created if needed). Nothing to draw (no spans): kOk, no file.
PlotResult PlotModeTimeline(const std::vector<ModeSpan>& modes, const std::vector<TransitionSpan>& transitions,
                            const std::string& png_path, const PlotOptions& options = {});

}  // namespace alphred::render

// `alphred report`'s modes table (issue 12 item 8): per mode of a run with mode changes, the
// time spent performing it (its transitions excluded), speed, cost of transport, velocity
// tracking, and the smallest CoM support margin of the transitions into and out of it; and
// the transitions themselves. From the run's log (200 Hz) and the mode machine's records.
#pragma once

#include <string>
#include <vector>

#include "runtime/simulation.h"

namespace alphred::app {

struct ModeRow {
  std::string scenario, mode;
  double time_s = 0.0;             // performing the mode, transitions excluded
  double distance_m = 0.0;         // horizontal path of the base meanwhile
  double positive_work_j = 0.0;    // sum over joints of max(tau qd, 0) dt, from the log
  double speed_sq_err_sum = 0.0;   // (v - v_cmd)^2 dt, world horizontal
  double min_support_margin_m = 0.0;   // NaN: no quasi-static transition reported one
  double mass_kg = 0.0;
  double speed_mps() const { return time_s > 0 ? distance_m / time_s : 0.0; }
  double cost_of_transport() const;   // W / (m g d), NaN below 5 cm travelled
  double velocity_rmse_mps() const;
};

struct TransitionRow {
  std::string scenario, from, to, reason;
  bool ok = false;
  double duration_s = 0.0, min_support_margin_m = 0.0;
};

// The rows of one finished simulation (empty when it made no mode change).
void ModeRows(const Simulation& sim, std::vector<ModeRow>* modes, std::vector<TransitionRow>* transitions);
std::string ModesTables(const std::vector<ModeRow>& modes, const std::vector<TransitionRow>& transitions);

}  // namespace alphred::app

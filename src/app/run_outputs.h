// The files every run writes beside its summary.json, one function for `alphred run` and
// `alphred serve` (DESIGN.md: serve writes what run writes): log.csv, timing.csv,
// plans/plan_NNN.json (planner zmp_qp | nlp) and run.mcap. Offline: allocates, does I/O.
#pragma once

#include <string>
#include <vector>

#include "runtime/plan_record_io.h"
#include "runtime/simulation.h"

namespace alphred::app {

// Writes them into `dir` (which exists); an earlier run's plan files there are removed first.
// Each failure is printed on stderr as "alphred COMMAND: what"; returns false after any.
// `plans` (may be nullptr) receives the plans in the world frame, for plots.
bool WriteRunOutputs(const Simulation& sim, const std::string& dir, const char* command,
                     std::vector<PlanRecordW>* plans = nullptr);

}  // namespace alphred::app

// The files every run writes beside its summary.json, one function for `alphred run` and
// `alphred serve` (DESIGN.md: serve writes what run writes): log.csv, timing.csv,
// plans/plan_NNN.json (planner zmp_qp | nlp) and run.mcap. Offline: allocates, does I/O.
#pragma once

#include <string>
#include <vector>

#include "runtime/plan_record_io.h"
#include "runtime/simulation.h"

namespace alphred::app {

// The output folder of `alphred run` and `alphred serve`, made ready before the run (issue 15
// item 8: a folder that cannot take a file is found now, not after the run): `*out_dir`, or
// out/<scenario_name> when empty (written back), created, and a probe file written and
// removed in it. Each failure is printed on stderr as "alphred COMMAND: --out: what"; returns
// false after it (the caller exits 2).
bool PrepareOutputFolder(const std::string& scenario_name, std::string* out_dir, const char* command);

// Writes them into `dir` (which exists); an earlier run's plan files there are removed first.
// Each failure is printed on stderr as "alphred COMMAND: what"; returns false after any.
// `plans` (may be nullptr) receives the plans in the world frame, for plots.
bool WriteRunOutputs(const Simulation& sim, const std::string& dir, const char* command,
                     std::vector<PlanRecordW>* plans = nullptr);

}  // namespace alphred::app

#include "app/run_outputs.h"

#include <cstdio>
#include <filesystem>

#include "app/run_mcap.h"

namespace alphred::app {

bool WriteRunOutputs(const Simulation& sim, const std::string& dir, const char* command,
                     std::vector<PlanRecordW>* plans_out) {
  namespace fs = std::filesystem;
  const fs::path d(dir);
  bool ok = true;
  if (!sim.log().WriteCsv((d / "log.csv").string())) {
    std::fprintf(stderr, "alphred %s: cannot write %s\n", command, (d / "log.csv").c_str());
    ok = false;
  }
  if (!sim.WriteTimingCsv((d / "timing.csv").string())) {
    std::fprintf(stderr, "alphred %s: cannot write %s\n", command, (d / "timing.csv").c_str());
    ok = false;
  }
  // The planner's records, one file each (none without a planner).
  std::string plans_error;
  RemovePlanFiles((d / "plans").string(), ".json");
  const std::vector<PlanRecordW> plans = WritePlanRecords(sim.plan_records(), (d / "plans").string(), &plans_error);
  if (!plans_error.empty()) {
    std::fprintf(stderr, "alphred %s: %s\n", command, plans_error.c_str());
    ok = false;
  }
  // run.mcap (docs/log_format.md): the same run for Foxglove, built from what the run kept.
  if (std::string mcap_error; !WriteRunMcap(sim, plans, (d / "run.mcap").string(), &mcap_error)) {
    std::fprintf(stderr, "alphred %s: %s\n", command, mcap_error.c_str());
    ok = false;
  }
  if (plans_out) *plans_out = plans;
  return ok;
}

}  // namespace alphred::app

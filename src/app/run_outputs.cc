#include "app/run_outputs.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "app/run_mcap.h"

namespace alphred::app {

bool PrepareOutputFolder(const std::string& scenario_name, std::string* out_dir, const char* command) {
  namespace fs = std::filesystem;
  if (out_dir->empty()) *out_dir = "out/" + scenario_name;
  std::error_code ec;
  fs::create_directories(*out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "alphred %s: --out: cannot create folder '%s': %s\n", command, out_dir->c_str(),
                 ec.message().c_str());
    return false;
  }
  const fs::path probe = fs::path(*out_dir) / ".alphred_write_probe";
  std::FILE* f = std::fopen(probe.c_str(), "w");
  if (!f) {
    std::fprintf(stderr, "alphred %s: --out: cannot write into '%s': %s\n", command, out_dir->c_str(),
                 std::strerror(errno));
    return false;
  }
  std::fclose(f);
  fs::remove(probe, ec);
  return true;
}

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

#include "app/sweep_command.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "app/sweep_executor.h"
#include "app/sweep_process.h"
#include "app/sweep_results.h"
#include "app/sweep_scenario.h"
#include "app/sweep_spec.h"
#include "core/config_error.h"

namespace alphred::app {
namespace {

namespace fs = std::filesystem;

const char* kFooter =
    "Writes into DIR (default: the sweep file's out:, else out/sweeps/<sweep file name>):\n"
    "  manifest.jsonl   one line per run: run, dir, seed, values\n"
    "  runs/NNNNN/      each run's generated scenario.yaml and `alphred run` output\n"
    "  results.jsonl    per run: values, seed, exit status, outcome and the summary's scalars\n"
    "  results.csv      the same as one table\n"
    "  hold_rates.json  hold rates per parameter value and per pair of values (hold: no fall, exit 0)\n"
    "  plots/*.png      hold rate vs each parameter; a heat map for each pair\n"
    "Resumable: a run whose folder holds a complete summary.json is not run again.\n"
    "Exit status: 0 the sweep ran (falls and crashes are results), 1 it could not finish,\n"
    "2 bad input (nothing is written).\n";

int Bad(const std::string& what) {
  std::fprintf(stderr, "alphred sweep: %s\n", what.c_str());
  return 2;
}

std::string Join(const SweepParameter& p, std::size_t max) {
  std::string s;
  for (std::size_t i = 0; i < p.values.size() && i < max; ++i) s += (i ? ", " : "") + p.values[i].label;
  if (p.values.size() > max) s += ", ... (" + std::to_string(p.values.size() - max) + " more)";
  return s;
}

// Empty, or holding only what a sweep killed before its manifest was written leaves.
bool FreshFolder(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return false;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name == ".sweep.lock") continue;
    if (name == "runs" && fs::is_directory(e.path(), ec) && fs::is_empty(e.path(), ec)) continue;
    return false;
  }
  return !ec;
}

void PrintPlan(const SweepSpec& spec, const std::vector<SweepRun>& runs, int complete, const std::string& out,
               const std::string& executor, int jobs) {
  std::printf("sweep %s: base scenario %s\n", spec.file.c_str(), spec.scenario_path.c_str());
  std::printf("  seeds %lld .. %lld (%lld)\n", static_cast<long long>(spec.seed_lo), static_cast<long long>(spec.seed_hi),
              static_cast<long long>(spec.seed_hi - spec.seed_lo + 1));
  static const char* kSource[] = {"values", "range", "random"};
  for (const SweepParameter& p : spec.parameters)
    std::printf("  %-32s %-6s %5zu: %s\n", p.key.text.c_str(), kSource[static_cast<int>(p.source)], p.values.size(),
                Join(p, 8).c_str());
  for (const KeyPath& k : spec.seed_keys) std::printf("  %-32s the run's seed\n", k.text.c_str());
  std::printf("  %zu runs: %d complete in %s, %zu to run\n", runs.size(), complete, out.c_str(), runs.size() - complete);
  if (executor == "local") std::printf("  executor local, %d parallel runs\n", jobs);
  else std::printf("  executor slurm, one sbatch --array job%s\n", jobs > 0 ? (", at most " + std::to_string(jobs) + " tasks at a time").c_str() : "");
  const std::size_t show = 5;
  std::printf("  first runs (manifest.jsonl):\n");
  for (std::size_t i = 0; i < runs.size() && i < show; ++i) std::printf("    %s\n", ManifestLine(spec, runs[i]).c_str());
  if (runs.size() > show) std::printf("    ... %zu more\n", runs.size() - show);
}

struct SweepOptions {
  std::string file, executor = "local", out_option;
  int jobs = 0;
  bool dry_run = false;
};

int RunSweep(SweepOptions o) {
  const std::string& file = o.file;
  const std::string& executor = o.executor;
  const std::string& out_option = o.out_option;
  int& jobs = o.jobs;
  const bool dry_run = o.dry_run;
  if (jobs == 0 && executor == "local") jobs = std::max(1u, std::thread::hardware_concurrency());

  // Everything that can reject the input happens before anything is written.
  SweepSpec spec;
  std::vector<SweepRun> runs;
  std::unique_ptr<SweepScenarios> scenarios;
  try {
    spec = LoadSweepSpec(file);
    scenarios = std::make_unique<SweepScenarios>(&spec);
    if (RunCount(spec) < 0)
      throw ConfigError(spec.file, "seeds", "the sweep has more than " + std::to_string(kMaxSweepRuns) + " runs");
    runs = ExpandSweep(spec);
    scenarios->Validate(runs);
  } catch (const ConfigError& e) {
    return Bad(e.what());
  }
  const std::string out_dir =
      fs::absolute(!out_option.empty() ? out_option
                   : !spec.out_dir.empty() ? spec.out_dir
                   : "out/sweeps/" + fs::path(file).stem().string())
          .lexically_normal()
          .string();

  std::string manifest;
  for (const SweepRun& r : runs) manifest += ManifestLine(spec, r) + "\n";
  std::vector<const SweepRun*> pending;
  int complete = 0;
  {
    std::error_code ec;
    const fs::path manifest_path = fs::path(out_dir) / "manifest.jsonl";
    if (fs::exists(manifest_path, ec)) {
      if (ReadText(manifest_path.string()) != manifest)
        return Bad("--out: " + out_dir + " holds another sweep (its manifest.jsonl differs from this one's); use another folder or remove it");
    } else if (fs::exists(out_dir, ec) && !FreshFolder(out_dir)) {
      return Bad("--out: " + out_dir + " exists and is not a sweep's folder (no manifest.jsonl); use another folder");
    }
    try {
      for (const SweepRun& r : runs) {
        const fs::path dir = fs::path(out_dir) / r.dir;
        if (SummaryComplete(dir.string())) {
          // A complete run counts only if it ran the scenario this sweep would give it now.
          if (ReadText((dir / kRunScenario).string()) != scenarios->Text(r))
            return Bad(dir.string() + "/" + kRunScenario + " differs from what the sweep generates now (the base scenario changed?); use another folder or remove it");
          ++complete;
        } else {
          pending.push_back(&r);
        }
      }
    } catch (const ConfigError& e) {
      return Bad(e.what());
    }
  }

  if (dry_run) {
    std::printf("dry run: nothing is written\n");
    PrintPlan(spec, runs, complete, out_dir, executor, jobs);
    return 0;
  }

  std::error_code ec;
  fs::create_directories(fs::path(out_dir) / "runs", ec);
  if (ec) return Bad("--out: cannot create folder '" + out_dir + "': " + ec.message());
  // Two sweeps in one folder would run the same runs twice and interleave their results.
  const int lock = open((fs::path(out_dir) / ".sweep.lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock < 0 || flock(lock, LOCK_EX | LOCK_NB) != 0) return Bad("--out: another sweep is running in " + out_dir);
  if (!WriteFileAtomic((fs::path(out_dir) / "manifest.jsonl").string(), manifest) ||
      !WriteFileAtomic((fs::path(out_dir) / "sweep.yaml").string(), ReadText(file))) {
    std::fprintf(stderr, "alphred sweep: cannot write into %s\n", out_dir.c_str());
    return 1;
  }
  for (const SweepRun* r : pending) {
    const fs::path dir = fs::path(out_dir) / r->dir;
    fs::create_directories(dir, ec);
    // What an interrupted attempt left; the run starts afresh.
    fs::remove(dir / kRunExitStatus, ec);
    if (!WriteFileAtomic((dir / kRunScenario).string(), scenarios->Text(*r))) {
      std::fprintf(stderr, "alphred sweep: cannot write %s\n", (dir / kRunScenario).c_str());
      return 1;
    }
  }

  std::printf("alphred sweep: %zu runs, %d complete, %zu to run (%s)\n", runs.size(), complete, pending.size(),
              executor.c_str());
  std::fflush(stdout);
  ExecutorOptions options;
  options.out_dir = out_dir;
  options.alphred = SelfExecutable();
  options.jobs = jobs;
  options.progress_bar = isatty(fileno(stderr));
  const ExecutionReport report =
      executor == "local" ? RunLocal(pending, options) : RunSlurm(pending, spec.slurm, options);

  const std::vector<RunResult> results = CollectResults(out_dir, runs);
  const HoldRates rates = ComputeHoldRates(spec, results);
  std::string error;
  bool ok = WriteResults(out_dir, spec, results, rates, &error);
  if (!ok) std::fprintf(stderr, "alphred sweep: %s\n", error.c_str());
  std::vector<std::string> plots;
  if (ok && !WriteHoldRatePlots(out_dir, spec, rates, &plots, &error)) {
    std::fprintf(stderr, "alphred sweep: plots: %s\n", error.c_str());
    ok = false;
  }
  std::fputs(HoldRateTable(spec, rates).c_str(), stdout);
  std::printf("ran %d runs (%d crashed), %d were complete; results in %s/\n", report.executed, report.crashed, complete,
              out_dir.c_str());
  if (!report.finished) {
    std::fprintf(stderr, "alphred sweep: %s\n", report.error.c_str());
    return 1;
  }
  return ok ? 0 : 1;
}

}  // namespace

CommandRunner SetUpSweepCommand(Arguments& app) {
  auto o = std::make_shared<SweepOptions>();
  app.Option("SWEEP.yaml", o->file, "the sweep file").Required();
  app.Option("--executor", o->executor, "local (child processes) or slurm (one sbatch --array job)")
      .Check(ValueCheck::OneOf({"local", "slurm"}));
  app.Option("--jobs,-j", o->jobs,
             "local: parallel runs (default: the CPU count); slurm: array tasks at a time (default: no limit)")
      .Check(ValueCheck::Range(1, 4096));
  app.Flag("--dry-run", o->dry_run, "print the plan, write nothing");
  app.Option("--out", o->out_option, "output folder");
  app.Footer(kFooter);
  return [o] { return RunSweep(*o); };
}

}  // namespace alphred::app

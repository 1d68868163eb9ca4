// Results of a sweep, collected from its run folders (sweep_executor.h): one row per run, hold
// rates per parameter value and per pair of values, and their files.
//
// A run holds when it has a complete summary.json with fell = false and exited 0. It fell with
// a complete summary and fell = true (exit 1). It crashed when it was started (exit_status
// written) but exited other than 0 or 1 or left no complete summary. It was not run when its
// folder has neither (a Slurm job cancelled before it came to it).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/sweep_spec.h"

namespace alphred::app {

enum class RunOutcome { kHeld, kFell, kCrashed, kNotRun };
const char* ToString(RunOutcome o);   // "held", "fell", "crashed", "not_run"

struct RunResult {
  const SweepRun* run = nullptr;
  RunOutcome outcome = RunOutcome::kNotRun;
  int exit_status = -1;                 // -1: none recorded
  nlohmann::ordered_json summary;       // the summary's scalars, nested keys joined by '.'
};

std::vector<RunResult> CollectResults(const std::string& out_dir, const std::vector<SweepRun>& runs);

struct HoldCount {
  int runs = 0, held = 0, fell = 0, crashed = 0, not_run = 0;   // runs excludes not_run
  void Add(RunOutcome o);
  double rate() const { return runs > 0 ? static_cast<double>(held) / runs : 0.0; }
};

// Wilson score interval of a binomial proportion at 95 %: with n runs and k holds, p = k / n,
// z = 1.96: (p + z^2/2n ± z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n).
void Wilson95(int held, int runs, double* lo, double* hi);

struct HoldRates {
  HoldCount total;
  std::vector<std::vector<HoldCount>> per_value;   // [parameter][value]
  struct Pair {
    int a = 0, b = 0;                               // parameter indices, a < b
    std::vector<std::vector<HoldCount>> cells;      // [value of a][value of b]
  };
  std::vector<Pair> pairs;
};
HoldRates ComputeHoldRates(const SweepSpec& spec, const std::vector<RunResult>& results);

// results.jsonl, results.csv and hold_rates.json in out_dir; false with *error on failure.
bool WriteResults(const std::string& out_dir, const SweepSpec& spec, const std::vector<RunResult>& results,
                  const HoldRates& rates, std::string* error);
// The hold-rate tables printed at the end of a sweep.
std::string HoldRateTable(const SweepSpec& spec, const HoldRates& rates);

// plots/hold_rate_<k>.png per parameter and plots/hold_rate_<a>_<b>.png (heat map) per pair,
// drawn by gnuplot; false with *error on failure. *written lists the files.
bool WriteHoldRatePlots(const std::string& out_dir, const SweepSpec& spec, const HoldRates& rates,
                        std::vector<std::string>* written, std::string* error);

}  // namespace alphred::app

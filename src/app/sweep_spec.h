// The sweep file of `alphred sweep` (DESIGN.md "alphred sweep", docs/sweeps.md) and its
// expansion into runs.
//
//   scenario: scenarios/stand.yaml      # base scenario
//   seeds: [1, 20]                      # inclusive range; default: the base scenario's seed
//   vary:                               # the product of the lists, first entry outermost
//     - {key: ground.friction, values: [0.3, 0.4]}                  # any YAML values
//     - {key: payload.mass_kg, range: [0.0, 3.0], steps: 4}         # evenly spaced, ends included
//     - {key: sensors.contact_delay_s, random: [0.0, 0.02], draws: 10, seed: 7}   # uniform
//   seed_keys: [terrain[0].seed]        # further keys that get the run's seed
//   out: out/sweeps/name                # default out/sweeps/<file stem>
//   slurm: {partition: p, time_limit: "00:10:00", options: [--mem=1G], runs_per_task: 1,
//           poll_s: 2, timeout_s: 86400}
//
// Runs are numbered in expansion order: parameter combinations in the order above (the last
// parameter fastest), then seeds ascending within each combination.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace alphred::app {

// Limits checked before anything is expanded: a typo (steps: 1000000) is refused at once
// rather than after minutes of expansion and validation.
constexpr std::int64_t kMaxSweepRuns = 100000;
constexpr int kMaxParameterValues = 10000;   // values, steps or draws of one parameter
constexpr int kMaxParameters = 16;
constexpr std::int64_t kMaxSeed = 2147483647;   // the scenario loader's seed is a non-negative int

// A scenario key path: names joined by '.', list items as [i], e.g. "disturbances[0].t".
struct KeySegment {
  std::string name;   // empty for a list index
  int index = -1;     // >= 0 for a list index
};
struct KeyPath {
  std::string text;
  std::vector<KeySegment> segments;
};
// Parses `text`; false (and *problem set) if it is not a key path.
bool ParseKeyPath(const std::string& text, KeyPath* path, std::string* problem);

// One value of a parameter: the YAML that goes into the scenario and its label for tables
// (the scalar as written, or a list in flow style, e.g. "[0, 0.7, 0]").
struct SweepValue {
  YAML::Node node;
  std::string label;
  bool numeric = false;   // a number: plots put it on a numeric axis
  double number = 0.0;
  bool generated = false; // made by a range or a draw: a float in JSON, even when whole
};

enum class ValueSource { kValues, kRange, kRandom };

struct SweepParameter {
  KeyPath key;
  ValueSource source = ValueSource::kValues;
  std::vector<SweepValue> values;   // expanded, in run order
  std::string origin;               // "vary[i]", for messages
};

struct SlurmOptions {
  std::string partition;                // empty: the cluster's default
  std::string time_limit;               // per array task, sbatch --time; empty: the default
  std::vector<std::string> options;     // further sbatch options, one per item
  // Runs one array task does in turn: short runs amortize the scheduler's per-task start-up
  // (about 0.3 s here), as clusters ask of tiny jobs. Raised when the runs would need more
  // tasks than the cluster's MaxArraySize allows.
  int runs_per_task = 1;
  double poll_s = 2.0;                  // squeue polling period
  double timeout_s = 86400.0;           // give up waiting (and scancel) after this long
};

struct SweepSpec {
  std::string file;             // the sweep file, for messages
  std::string scenario_path;    // the base scenario, resolved (see LoadSweepSpec)
  std::int64_t seed_lo = 1, seed_hi = 1;
  bool seeds_given = false;     // false: the base scenario's seed (set by the caller)
  std::vector<SweepParameter> parameters;
  std::vector<KeyPath> seed_keys;
  std::string out_dir;          // as written; empty: out/sweeps/<stem>
  SlurmOptions slurm;
};

// Reads the sweep file strictly (unknown keys, wrong types, empty lists, duplicate keys or
// values, limits); throws ConfigError naming the file and key. A relative `scenario` is looked
// up from the sweep file's folder upwards, so a sweep in sweeps/ can name scenarios/x.yaml of
// its checkout. Does not look inside the base scenario (see sweep_scenario.h).
SweepSpec LoadSweepSpec(const std::string& path);

// Number of runs (product of the value counts times the seed count), or -1 above kMaxSweepRuns.
std::int64_t RunCount(const SweepSpec& spec);

// One run of the sweep.
struct SweepRun {
  int index = 0;                    // 0-based, in expansion order
  std::string dir;                  // "runs/00017", relative to the sweep's out folder
  std::int64_t seed = 0;
  std::vector<int> value_index;     // per parameter, into SweepParameter::values
  int combination = 0;              // index of the parameter combination (runs of all seeds share it)
};

// Expands the spec into its runs (RunCount(spec) of them, which must be >= 0).
std::vector<SweepRun> ExpandSweep(const SweepSpec& spec);

// The run's line of manifest.jsonl: {"run", "dir", "seed", "values": {key: value}}.
std::string ManifestLine(const SweepSpec& spec, const SweepRun& run);

// `draws` uniform draws in [lo, hi] of a random parameter with stream `seed`, in draw order:
// draw i takes the i-th output x of std::mt19937_64(seed) (the standard fixes its sequence,
// so every machine draws the same values), u = (x >> 11) * 2^-53 in [0, 1), and is
// lo + (hi - lo) * u rounded by RoundForFiles.
std::vector<double> RandomDraws(std::uint64_t seed, double lo, double hi, int draws);
// Rounds to 12 significant digits: range steps print as 0.3, not 0.30000000000000004.
double RoundForFiles(double v);
// Shortest text that reads back to v (std::to_chars).
std::string NumberText(double v);

}  // namespace alphred::app

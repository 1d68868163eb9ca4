// Executors of `alphred sweep`: they run the pending runs of a sweep, each a normal
// `alphred run DIR/scenario.yaml --out DIR --quiet` started in the sweep's out folder, and
// leave in every run folder what the results are collected from (sweep_results.h):
//   scenario.yaml  the generated scenario (written by the command before any executor starts)
//   summary.json   written by `alphred run`, last and atomically: its presence means complete
//   exit_status    the run's exit status as a shell reports it (128 + signal when killed)
//   run.log        the run's stdout and stderr
#pragma once

#include "core/atomic_file.h"   // WriteFileAtomic: every file a sweep writes

#include <string>
#include <vector>

#include "app/sweep_spec.h"

namespace alphred::app {

inline constexpr const char* kRunScenario = "scenario.yaml";
inline constexpr const char* kRunSummary = "summary.json";
inline constexpr const char* kRunExitStatus = "exit_status";
inline constexpr const char* kRunLog = "run.log";

struct ExecutorOptions {
  std::string out_dir;         // absolute
  std::string alphred;         // absolute path of the binary the runs use
  int jobs = 1;                // local: parallel runs; slurm: array throttle (0: none)
  bool progress_bar = false;   // stderr is a terminal: a redrawn bar, else plain lines
};

struct ExecutionReport {
  int executed = 0;            // runs started and finished (any exit status)
  int crashed = 0;             // of those: exit other than 0/1, or no complete summary
  bool finished = true;        // false: the executor gave up (slurm timeout, sbatch failed)
  std::string error;           // why, when !finished
};

// Runs `pending` with `jobs` parallel child processes.
ExecutionReport RunLocal(const std::vector<const SweepRun*>& pending, const ExecutorOptions& options);

// Writes out/slurm/sweep.sbatch and out/slurm/tasks.txt, submits one `sbatch --array` job over
// the pending runs (several runs per array task when there are more than the cluster's
// MaxArraySize), polls squeue until the job has left the queue (or slurm.timeout_s, then
// scancel), and reports task states from sacct where the cluster keeps accounting.
ExecutionReport RunSlurm(const std::vector<const SweepRun*>& pending, const SlurmOptions& slurm,
                         const ExecutorOptions& options);

// ---- Run folders (sweep_run_folder.cc) -------------------------------------------------------
// summary.json parses as a JSON object with a boolean `fell`.
bool SummaryComplete(const std::string& run_dir);
// The exit_status file's number, or -1 when absent or unreadable.
int ReadExitStatus(const std::string& run_dir);
std::string ReadText(const std::string& path, bool* ok = nullptr);

// ---- Progress on stderr (sweep_progress.cc) --------------------------------------------------
class SweepProgress {
 public:
  // `total` runs to execute now (the complete ones are not counted).
  SweepProgress(int total, bool bar);
  void Update(int done, int crashed);
  void Finish(int done, int crashed);

 private:
  void Draw(int done, int crashed, bool final);
  int total_;
  bool bar_;
  double start_s_;
  double last_line_s_ = -1e9;
  int last_line_done_ = -1;
};

}  // namespace alphred::app

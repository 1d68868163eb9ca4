// The local executor: `jobs` runs at a time as child processes of the sweep.
#include <sys/wait.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <map>

#include "app/sweep_executor.h"
#include "app/sweep_process.h"

namespace alphred::app {

namespace fs = std::filesystem;

ExecutionReport RunLocal(const std::vector<const SweepRun*>& pending, const ExecutorOptions& options) {
  ExecutionReport report;
  SweepProgress progress(static_cast<int>(pending.size()), options.progress_bar);
  std::map<pid_t, const SweepRun*> running;
  std::size_t next = 0;
  progress.Update(0, 0);
  while (next < pending.size() || !running.empty()) {
    while (next < pending.size() && static_cast<int>(running.size()) < options.jobs) {
      const SweepRun& run = *pending[next++];
      const fs::path dir = fs::path(options.out_dir) / run.dir;
      std::string error;
      const pid_t pid = StartRun({options.alphred, "run", run.dir + "/" + kRunScenario, "--out", run.dir, "--quiet"},
                                 options.out_dir, (dir / kRunLog).string(), &error);
      if (pid < 0) {
        // The machine is out of processes: count it as a crash of this run and go on.
        WriteFileAtomic((dir / kRunExitStatus).string(), "127\n");
        ++report.executed;
        ++report.crashed;
        std::fprintf(stderr, "\nalphred sweep: %s: cannot start: %s\n", run.dir.c_str(), error.c_str());
        continue;
      }
      running[pid] = &run;
    }
    if (running.empty()) continue;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      report.finished = false;
      report.error = "waitpid failed";
      return report;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::string dir = (fs::path(options.out_dir) / it->second->dir).string();
    const int code = ShellStatus(status);
    WriteFileAtomic((fs::path(dir) / kRunExitStatus).string(), std::to_string(code) + "\n");
    ++report.executed;
    if ((code != 0 && code != 1) || !SummaryComplete(dir)) ++report.crashed;
    running.erase(it);
    progress.Update(report.executed, report.crashed);
  }
  progress.Finish(report.executed, report.crashed);
  return report;
}

}  // namespace alphred::app

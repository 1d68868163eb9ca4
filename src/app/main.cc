// alphred: the command-line front end. Each subcommand lives in its own file.
#include <cstdio>
#include <cstring>
#include <string>

#include "app/bench_command.h"
#include "app/plot_command.h"
#include "app/report_command.h"
#include "app/run_command.h"
#include "app/sweep_command.h"
#include "app/view_command.h"

namespace {

const char* kUsage =
    "usage: alphred <command> [options]\n"
    "\n"
    "commands:\n"
    "  run SCENARIO.yaml [--out DIR] [--video] [--plots]   simulate a scenario, write summary.json and log.csv\n"
    "  plot DIR|LOG.csv [--out DIR]                         PNG plots of a run's log\n"
    "  view SCENARIO.yaml                                   run a scenario in the MuJoCo viewer (needs a display)\n"
    "  bench PART [--json]                                  benchmark a part (sim, mpc)\n"
    "  report [--out FILE]                                  PD vs MPC results table (docs/results.md)\n"
    "  sweep SWEEP.yaml [--executor local|slurm] [--dry-run] many runs over parameters and seeds (docs/sweeps.md)\n"
    "\n"
    "`alphred <command> --help` for a command's options. Exit status: 0 success, 1 run\n"
    "failure, 2 bad input.\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "help")) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  if (command == "run") return alphred::app::RunCommand(argc - 1, argv + 1);
  if (command == "plot") return alphred::app::PlotCommand(argc - 1, argv + 1);
  if (command == "view") return alphred::app::ViewCommand(argc - 1, argv + 1);
  if (command == "report") return alphred::app::ReportCommand(argc - 1, argv + 1);
  if (command == "bench") return alphred::app::BenchCommand(argc - 1, argv + 1);
  if (command == "sweep") return alphred::app::SweepCommand(argc - 1, argv + 1);
  std::fprintf(stderr, "alphred: unknown command '%s'\n\n%s", command.c_str(), kUsage);
  return 2;
}

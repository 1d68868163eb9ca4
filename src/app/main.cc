// alphred: the command-line front end. Each command lives in its own file and declares its
// arguments there; app/cli.h says how to add one.
#include "bench/bench_command.h"
#include "app/cli.h"
#include "app/plot_command.h"
#include "app/report_command.h"
#include "app/run_command.h"
#include "app/serve_command.h"
#include "app/sweep_command.h"
#include "app/teleop_command.h"
#include "app/view_command.h"

int main(int argc, char** argv) {
  using namespace alphred::app;
  const std::vector<Command> kCommands = {
      {"run", "simulate a scenario, write summary.json and log.csv", SetUpRunCommand},
      {"plot", "PNG plots of a run's log", SetUpPlotCommand},
      {"view", "run a scenario in the MuJoCo viewer (needs a display)", SetUpViewCommand},
      {"bench", "benchmark a part (sim, mpc, plan, perception)", SetUpBenchCommand},
      {"report", "PD vs MPC results table (docs/results.md)", SetUpReportCommand},
      {"serve", "run a scenario against the wall clock, driven over TCP (docs/runtime.md)", SetUpServeCommand},
      {"teleop", "drive a served robot from the keyboard or a gamepad (docs/teleop.md)", SetUpTeleopCommand},
      {"sweep", "many runs over parameters and seeds, local or on Slurm (docs/sweeps.md)", SetUpSweepCommand},
  };
  Program program("alphred: simulation and control of the quadruped ALPHRED-2", "alphred");
  SetUpProgram(program, kCommands);
  return ParseAndRun(program, argc, argv);
}

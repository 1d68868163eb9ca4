#include "app/run_command.h"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/run_outputs.h"
#include "app/teleop_trips.h"
#include "app/summary_json.h"
#include "core/atomic_file.h"
#include "core/config_error.h"
#include "core/json.h"
#include "render/footstep_plot.h"
#include "render/mode_plot.h"
#include "render/offscreen_renderer.h"
#include "render/plot.h"
#include "render/video_writer.h"
#include "runtime/plan_record_io.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"
#include "runtime/step_watchdog.h"
#include "teleop/teleop_timeline_source.h"

namespace alphred::app {
namespace {

namespace fs = std::filesystem;

const char* kHelp =
    "Simulates the scenario and writes into DIR (default out/<scenario name>):\n"
    "  summary.json   scores of the run (DESIGN.md), written last and atomically\n"
    "  log.csv        time series (docs/log_format.md), deterministic for a scenario and seed\n"
    "  run.mcap       the run for Foxglove: states, commands, contacts, frames, terrain, plans\n"
    "  timing.csv     wall-clock time of every controller cycle\n"
    "  video.mp4      with --video: the run rendered offscreen on the CPU, 30 fps\n"
    "  plots/*.png    with --plots: desired vs actual position, velocity, attitude, contacts\n"
    "                 and, for a run that changes modes, modes.png (the mode timeline)\n"
    "  plans/plan_NNN.json  with planner zmp_qp | nlp: every plan in the world frame\n"
    "                 (docs/log_format.md); with --plots also plots/plan_NNN.png\n"
    "\n"
    "Exit status: 0 the run completed and the robot did not fall; 1 it fell or the simulation\n"
    "failed; 2 bad input (the message names the file, the key and the problem; nothing is\n"
    "written).\n";

struct Options {
  std::string scenario;
  std::string out_dir;
  bool video = false;
  bool plots = false;
  bool quiet = false;
  double step_timeout_s = 60.0;   // a tick that takes longer ends the run (StepWatchdog)
};

// The watchdog's way out (issue 15 item 3): the loop is stuck inside a step and owns the
// simulation, so nothing of it can be read safely. Say so on stderr and in a summary.json of
// its own, atomically, and end the process; exit status 1, as for a failed simulation.
[[noreturn]] void EndStalledRun(const std::string& dir, const std::string& scenario, double stalled_s, double sim_time_s) {
  char reason[160];
  std::snprintf(reason, sizeof(reason), "no simulation step finished for %.1f s (stalled after t = %.3f s)", stalled_s, sim_time_s);
  std::fprintf(stderr, "\nalphred run: %s; stopping\n", reason);
  const nlohmann::ordered_json j = {{"scenario", scenario},      {"sim_time_s", sim_time_s},
                                    {"simulation_failed", true}, {"simulation_failure", reason},
                                    {"stalled", true}};
  WriteFileAtomic((fs::path(dir) / "summary.json").string(), j.dump(2) + "\n");
  std::fflush(nullptr);
  _exit(1);
}

void Progress(double t, double duration, double wall_s) {
  const int width = 30;
  const double f = duration > 0 ? std::min(1.0, t / duration) : 1.0;
  const int filled = static_cast<int>(f * width);
  char bar[width + 1];
  for (int i = 0; i < width; ++i) bar[i] = i < filled ? '#' : '.';
  bar[width] = '\0';
  std::fprintf(stderr, "\r[%s] %3.0f%%  t = %6.2f / %.2f s  (%.1fx real time)", bar, 100 * f, t,
               duration, wall_s > 0 ? t / wall_s : 0.0);
  std::fflush(stderr);
}

// SIGINT / SIGTERM end the run cleanly (issue 15 item 6): the loop stops, what was simulated
// is written, and summary.json says `interrupted`. Exit status 128 + the signal.
volatile std::sig_atomic_t g_stop_signal = 0;
void OnStopSignal(int sig) { g_stop_signal = sig; }

// The outputs of a run: an earlier run's are removed before this one writes, so the folder
// holds one run (a rerun without --video keeps no old video, a run killed while writing
// leaves no .tmp behind for long). Only in a folder that holds an earlier run's summary.json
// or log.csv, and only the files a run writes: `--out ~` never loses the user's own plots/.
void RemoveEarlierOutputs(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir / "summary.json", ec) && !fs::exists(dir / "log.csv", ec)) return;
  for (const char* f : {"summary.json", "log.csv", "timing.csv", "run.mcap", "video.mp4", "video.mp4.ffmpeg.log",
                        "summary.json.tmp", "log.csv.tmp", "timing.csv.tmp", "run.mcap.tmp"})
    fs::remove(dir / f, ec);
  RemovePlanFiles((dir / "plans").string(), ".json");
  RemovePlanFiles((dir / "plots").string(), ".png");
  for (const char* png : {"position.png", "velocity.png", "orientation.png", "angular_rate.png", "contacts.png",   // render/plot.cc
                          "joint_torques.png"})
    fs::remove(dir / "plots" / png, ec);
}

int Run(Options o) {
  // Everything that can reject the input happens before the output folder is touched.
  std::unique_ptr<Simulation> sim;
  std::unique_ptr<teleop::TeleopTimelineSource> operator_source;   // an operator in lockstep, for teleop faults
  try {
    const Scenario scenario = LoadScenario(o.scenario);
    const FaultSchedule faults(scenario.faults, 0.0);
    if (faults.Has(FaultStream::kTeleop) || faults.Has(FaultProcess::kTeleop)) {
      operator_source = std::make_unique<teleop::TeleopTimelineSource>(scenario);
      sim = std::make_unique<Simulation>(scenario, *operator_source);
    } else {
      sim = std::make_unique<Simulation>(scenario);
    }
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "alphred run: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "alphred run: %s: cannot set up the simulation: %s\n", o.scenario.c_str(), e.what());
    return 1;
  }
  const Scenario& s = sim->scenario();
  if (!PrepareOutputFolder(s.name, &o.out_dir, "run")) return 2;
  RemoveEarlierOutputs(o.out_dir);
  struct sigaction stop = {};
  stop.sa_handler = OnStopSignal;
  sigemptyset(&stop.sa_mask);
  sigaction(SIGINT, &stop, nullptr);
  sigaction(SIGTERM, &stop, nullptr);

  std::unique_ptr<render::OffscreenRenderer> renderer;
  std::unique_ptr<render::VideoWriter> video;
  constexpr double kVideoFps = 30.0;
  if (o.video) {
    try {
      renderer = std::make_unique<render::OffscreenRenderer>(sim->robot().model(), 640, 480);
      video = std::make_unique<render::VideoWriter>((fs::path(o.out_dir) / "video.mp4").string(), 640, 480, kVideoFps);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "alphred run: --video: %s\n", e.what());
      return 1;
    }
  }

  const bool progress = !o.quiet && isatty(fileno(stderr));
  const auto wall_start = std::chrono::steady_clock::now();
  auto wall_s = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(); };
  double next_progress = 0.0, next_frame = 0.0;
  // Watches the simulation loop only: writing the outputs afterwards may take its time.
  auto watchdog = std::make_unique<StepWatchdog>(o.step_timeout_s, [dir = o.out_dir, name = s.name](double stalled_s, double t_s) {
    EndStalledRun(dir, name, stalled_s, t_s);
  });
  try {
    while (!sim->Done() && !g_stop_signal) {
      if (video && sim->time_s() >= next_frame - 1e-9) {
        const render::VideoStatus vs = video->AddFrame(renderer->Render(sim->robot().data()));
        if (vs != render::VideoStatus::kOk) {
          std::fprintf(stderr, "\nalphred run: video: %s (see %s)\n", std::string(render::to_string(vs)).c_str(), video->log_path().c_str());
          return 1;
        }
        next_frame += 1.0 / kVideoFps;
      }
      sim->Tick();
      watchdog->Beat(sim->time_s());
      if (progress && sim->time_s() >= next_progress) {
        Progress(sim->time_s(), s.duration_s, wall_s());
        next_progress += s.duration_s / 100.0;
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\nalphred run: simulation failed at t = %.3f s: %s\n", sim->time_s(), e.what());
    return 1;
  }
  watchdog.reset();
  const double wall = wall_s();
  if (progress) {
    Progress(sim->time_s(), s.duration_s, wall);
    std::fputc('\n', stderr);
  }

  const fs::path dir(o.out_dir);
  std::vector<PlanRecordW> plans;
  bool ok = WriteRunOutputs(*sim, o.out_dir, "run", &plans);
  if (video) {
    const render::VideoStatus vs = video->Finish();
    if (vs != render::VideoStatus::kOk) {
      std::fprintf(stderr, "alphred run: video: %s (see %s)\n", std::string(render::to_string(vs)).c_str(), video->log_path().c_str());
      ok = false;
    }
  }
  if (o.plots) {
    const render::PlotResult pr = render::PlotLog((dir / "log.csv").string(), (dir / "plots").string());
    if (!pr.ok()) {
      std::fprintf(stderr, "alphred run: plots: %s\n", pr.error.c_str());
      ok = false;
    }
    RemovePlanFiles((dir / "plots").string(), ".png");   // an earlier run's
    std::vector<std::string> plan_pngs;
    for (const PlanRecordW& p : plans) plan_pngs.push_back((dir / "plots" / PlanFileName(p.index)).replace_extension(".png").string());
    const render::PlotResult fr = render::PlotFootsteps(plans, plan_pngs);
    if (!fr.ok()) {
      std::fprintf(stderr, "alphred run: plan plots: %s\n", fr.error.c_str());
      ok = false;
    }
    // The mode timeline, for a run that changed modes (issue 12).
    std::vector<ModeInterval> timeline;
    std::vector<TransitionRecord> records;
    sim->stack().ReportModes(sim->time_s(), &timeline, &records);
    std::error_code ec;
    fs::remove(dir / "plots" / "modes.png", ec);   // an earlier run's
    if (!records.empty()) {
      std::vector<render::ModeSpan> spans;
      for (const ModeInterval& i : timeline) spans.push_back({ToString(i.mode), i.t_enter_s, i.t_exit_s});
      std::vector<render::TransitionSpan> bars;
      for (const TransitionRecord& r : records)
        bars.push_back({ToString(r.from), ToString(r.to), r.t_start_s, r.t_end_s, r.ok, r.min_support_margin_m});
      const render::PlotResult mr = render::PlotModeTimeline(spans, bars, (dir / "plots" / "modes.png").string());
      if (!mr.ok()) {
        std::fprintf(stderr, "alphred run: mode plot: %s\n", mr.error.c_str());
        ok = false;
      }
    }
  }
  std::string summary = SummaryJson(*sim, wall, g_stop_signal != 0);
  if (operator_source) {   // the teleop rules' trips beside the HAL's
    Json j = ParseJson(summary, (dir / "summary.json").string());
    Json trips = j.contains("safety_trips") ? j["safety_trips"] : Json::array();
    AppendTeleopTrips(operator_source->safety(), &trips);
    j["safety_trips"] = trips;
    summary = j.dump(2) + "\n";
  }
  ok = ok && WriteFileAtomic((dir / "summary.json").string(), summary);
  if (!ok) {
    std::fprintf(stderr, "alphred run: cannot write the results into '%s'\n", o.out_dir.c_str());
    return 1;
  }

  const RunMetrics m = sim->metrics();
  double median = 0, p99 = 0, max = 0;
  sim->controller_timings().Stats(&median, &p99, &max);
  std::printf("%s: %.2f s simulated in %.2f s (%.1fx real time)\n", s.name.c_str(), m.sim_time_s, wall,
              wall > 0 ? m.sim_time_s / wall : 0.0);
  if (sim->simulation_failure())
    std::printf("  SIMULATION FAILED at %.3f s: %s\n", m.sim_time_s, sim->simulation_failure());
  if (m.fell) std::printf("  FELL at %.2f s: %s\n", m.fall_time_s, m.fall_reason);
  else std::printf("  no fall; final base height %.3f m, max |roll| %.3f rad, max |pitch| %.3f rad\n",
                   m.final_base_height_m, m.max_abs_roll_rad, m.max_abs_pitch_rad);
  std::printf("  distance %.2f m, mean speed %.3f m/s, velocity RMSE %.3f m/s, yaw-rate RMSE %.3f rad/s\n",
              m.distance_m, m.mean_speed_mps, m.velocity_tracking_rmse_mps, m.yaw_rate_tracking_rmse_radps);
  std::printf("  controller %s: cycle median %.1f us, p99 %.1f us, max %.1f us; %d solver failures\n",
              sim->controller_name(), median, p99, max, sim->controller_stats().solver_failures);
  if (std::string(sim->estimator().name()) != "ground_truth") {
    const EstimationMetrics e = sim->estimation_metrics();
    char drift[48] = "no travel";
    if (std::isfinite(e.position_drift_per_m)) std::snprintf(drift, sizeof(drift), "%.1f %% of distance", 100 * e.position_drift_per_m);
    std::printf("  estimator %s: velocity error RMSE %.3f m/s, roll/pitch RMSE %.4f rad, drift %s, yaw drift %.3f rad, "
                "NEES %.1f (9 dof)\n",
                sim->estimator().name(), e.velocity_rmse_mps, e.roll_pitch_rmse_rad, drift, e.yaw_drift_rad, e.nees_mean);
  }
  std::printf("  results in %s/\n", o.out_dir.c_str());
  if (g_stop_signal) {
    std::printf("  INTERRUPTED at %.3f s by signal %d: the results hold the run up to there\n", m.sim_time_s,
                static_cast<int>(g_stop_signal));
    return 128 + g_stop_signal;
  }
  return m.fell || sim->simulation_failure() ? 1 : 0;
}

}  // namespace

CommandRunner SetUpRunCommand(Arguments& sub) {
  auto o = std::make_shared<Options>();
  sub.Option("scenario", o->scenario, "the scenario file").Required().TypeName("FILE.yaml");
  sub.Option("--out", o->out_dir, "the folder to write into (default out/<scenario name>)").TypeName("DIR");
  sub.Flag("--video", o->video, "also render video.mp4");
  sub.Flag("--plots", o->plots, "also draw plots/*.png");
  sub.Flag("--quiet", o->quiet, "no progress bar");
  sub.Option("--step-timeout", o->step_timeout_s,
             "end the run (exit 1, summary.json says stalled) if one simulation step takes longer (default 60)")
      .TypeName("S")
      .Check(ValueCheck::Range(0.01, 86400.0));
  sub.Footer(kHelp);
  return [o] { return Run(*o); };
}

}  // namespace alphred::app

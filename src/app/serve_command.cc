#include "app/serve_command.h"

#include <sched.h>
#include <sys/mman.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/run_outputs.h"
#include "app/serve_loops.h"
#include "app/teleop_trips.h"
#include "app/view_state.h"
#include "ipc/shm_topic.h"
#include "app/summary_json.h"
#include "core/atomic_file.h"
#include "core/config_error.h"
#include "core/json.h"
#include "runtime/process_controller.h"
#include "runtime/process_estimator.h"
#include "runtime/process_link.h"
#include "runtime/process_mpc.h"
#include "runtime/simulation.h"
#include "teleop/monotonic_clock.h"
#include "teleop/teleop_command_source.h"
#include "app/serve_teleop_process.h"
#include "teleop/teleop_server.h"

namespace alphred::app {
namespace {

namespace fs = std::filesystem;
using teleop::MonotonicSeconds;

const char* kHelp =
    "Runs the scenario's stack paced by the wall clock (--realtime) and, with --teleop, driven\n"
    "by an operator over TCP (docs/teleop.md; `alphred teleop HOST:PORT`) instead of the\n"
    "scenario's commands. Writes into DIR (default out/<scenario name>) what `alphred run`\n"
    "writes (summary.json, log.csv, timing.csv, run.mcap, plans/), and in summary.json also:\n"
    "  loops         per loop (hal, estimator, controller, mpc, teleop): rate_hz, runs,\n"
    "                deadline_misses, period_error_us {p50, p99, max} (docs/runtime.md)\n"
    "  safety_trips  [{t_s, kind, detail}]: the teleop safety rules that acted\n"
    "  teleop        the server's counters (frames, rejections by kind, clients)\n"
    "  runtime       processes, realtime, the machine's load average at start and end\n"
    "The loops run in one process; with runtime: {processes: true} the estimator, the MPC, the\n"
    "controller and the trajectory planner in their own; the teleop server always in its own.\n"
    "--teleop needs --realtime: teleop frames are timed on the wall clock.\n"
    "--free-running (with --realtime and processes): the estimator's, the controller's and the\n"
    "MPC's processes each keep their own rate on their own clock and read the latest input;\n"
    "nothing waits for them, the safety layer's timeouts protect the robot; loops then gives\n"
    "each child's own schedule (clock: own).\n"
    "\n"
    "Exit status: 0 the run ended (duration, or the operator's robot did not fall); 1 it fell\n"
    "or failed; 2 bad input; 128 + the signal when stopped by SIGINT / SIGTERM (outputs\n"
    "written, summary.json says interrupted).\n";

struct Options {
  std::string scenario;
  std::string out_dir;
  bool realtime = false;
  std::string teleop;   // [ADDR:]PORT
  double duration_s = 0.0;
  bool processes = false;   // as runtime: {processes: true}
  bool free_running = false;   // the children pace themselves (process_link::FreeRunning)
  int rt_priority = 0;   // SCHED_FIFO priority, 0: the default scheduler
  int cpu = -1;          // pin to this CPU, -1: no pinning
  std::string view;      // publish the simulation's state for `alphred view --attach NAME`
};

// Real-time scheduling, CPU pinning and locked memory "where the OS allows" (issue 14 item 2):
// each is tried, and what happened is reported in summary.json `runtime`.
Json ApplyRealtime(const Options& o) {
  Json r;
  if (o.realtime) r["mlockall"] = mlockall(MCL_CURRENT | MCL_FUTURE) == 0 ? "ok" : std::strerror(errno);
  if (o.rt_priority > 0) {
    sched_param p = {};
    p.sched_priority = o.rt_priority;
    r["sched_fifo"] = sched_setscheduler(0, SCHED_FIFO, &p) == 0 ? Json(o.rt_priority) : Json(std::strerror(errno));
  }
  if (o.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(o.cpu, &set);
    r["cpu"] = sched_setaffinity(0, sizeof(set), &set) == 0 ? Json(o.cpu) : Json(std::strerror(errno));
  }
  return r;
}

volatile std::sig_atomic_t g_stop_signal = 0;
void OnStopSignal(int sig) { g_stop_signal = sig; }

// "PORT" (127.0.0.1) or "ADDR:PORT".
bool ParseListen(const std::string& s, teleop::TeleopServerConfig* c) {
  const std::size_t colon = s.rfind(':');
  const std::string port = colon == std::string::npos ? s : s.substr(colon + 1);
  if (colon != std::string::npos) c->address = s.substr(0, colon);
  int p = -1;
  const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), p);
  if (ec != std::errc() || end != port.data() + port.size() || p < 1 || p > 65535) return false;
  c->port = p;
  return !c->address.empty();
}

Json LoadAverage() {
  std::ifstream in("/proc/loadavg");
  double a = 0, b = 0, c = 0;
  if (!(in >> a >> b >> c)) return nullptr;
  return Json::array({a, b, c});
}

Json LoopJson(const LoopTimingStats& s) {
  return {{"rate_hz", s.rate_hz},
          {"nominal_rate_hz", s.nominal_rate_hz},
          {"runs", s.runs},
          {"deadline_misses", s.deadline_misses},
          {"period_error_us", {{"p50", s.p50_us}, {"p99", s.p99_us}, {"max", s.max_us}}}};
}

void SleepUntil(double t_s) {
  timespec ts;
  ts.tv_sec = static_cast<time_t>(t_s);
  ts.tv_nsec = static_cast<long>((t_s - static_cast<double>(ts.tv_sec)) * 1e9);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR && !g_stop_signal) {
  }
}

// The robot's state for the operator (TeleopReply; the server adds its own fields).
teleop::TeleopReply StateReply(const Simulation& sim, const teleop::TeleopCommandSource& source, bool fell) {
  const BodyState& b = sim.stack().estimate();
  const teleop::TeleopSafety& s = source.safety();
  teleop::TeleopReply r;
  r.t_s = static_cast<float>(sim.time_s());
  r.x_m = static_cast<float>(b.p_WB_m.x());
  r.y_m = static_cast<float>(b.p_WB_m.y());
  r.z_m = static_cast<float>(b.p_WB_m.z());
  const Mat3 R = b.q_WB.toRotationMatrix();
  r.yaw_rad = static_cast<float>(std::atan2(R(1, 0), R(0, 0)));
  const Vec3 v_B = R.transpose() * b.v_WB_mps;
  r.vx_mps = static_cast<float>(v_B.x());
  r.vy_mps = static_cast<float>(v_B.y());
  r.yaw_rate_radps = static_cast<float>(b.w_B_radps.z());
  r.state = s.state();
  r.gait = s.last_gait();
  r.mode = s.last_mode();
  r.flags = static_cast<std::uint8_t>((s.estop_latched() ? teleop::kReplyEstopLatched : 0) | (fell ? teleop::kReplyFell : 0));
  r.commanded_vx_mps = static_cast<float>(s.command().velocity.vx_mps);
  return r;
}

int Serve(Options o) {
  std::unique_ptr<Simulation> sim;
  std::unique_ptr<TeleopServerProcess> server;   // the teleop server in its own process
  std::unique_ptr<teleop::TeleopCommandSource> source;
  teleop::TeleopServerConfig tcfg;
  const SafetyLayerConfig safety;   // serve always drives the robot through the HAL-side safety layer
  if (!o.teleop.empty()) {
    if (!ParseListen(o.teleop, &tcfg)) {
      std::fprintf(stderr, "alphred serve: --teleop: '%s' is not PORT or ADDR:PORT (port 1..65535)\n", o.teleop.c_str());
      return 2;
    }
    if (!o.realtime) {
      std::fprintf(stderr, "alphred serve: --teleop needs --realtime (teleop frames are timed on the wall clock)\n");
      return 2;
    }
  }
  // Before the MPC process is forked and the server's thread starts: both inherit the policy.
  const Json load_start = LoadAverage();
  const Json realtime = ApplyRealtime(o);
  try {
    Scenario scenario = LoadScenario(o.scenario);
    if (o.duration_s > 0.0) scenario.duration_s = o.duration_s;
    if (o.processes) scenario.runtime.processes = true;
    if (o.free_running) {   // before the proxies are made: the children inherit it
      if (!o.realtime || !scenario.runtime.processes) {
        std::fprintf(stderr,
                     "alphred serve: --free-running needs --realtime and --processes (or runtime: {processes: true})\n");
        return 2;
      }
      process_link::FreeRunning free;
      free.enabled = true;   // the rates: the scenario's (Simulation)
      process_link::SetFreeRunning(free);
    }
    if (!o.teleop.empty()) {
      try {
        server = std::make_unique<TeleopServerProcess>(tcfg);
      } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "alphred serve: --teleop: %s\n", e.what());
        return 2;
      }
      // The operator's gait requests run at the scenario's gait times (the frame names no times).
      source = std::make_unique<teleop::TeleopCommandSource>(
          *server, tcfg.limits, teleop::TeleopGaitTiming{scenario.gait.stance_s, scenario.gait.swing_s});
      sim = std::make_unique<Simulation>(scenario, *source, &safety);
      source->InjectFaults(&sim->stack().faults());
    } else {
      sim = std::make_unique<Simulation>(scenario, &safety);
    }
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "alphred serve: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "alphred serve: %s: cannot set up the simulation: %s\n", o.scenario.c_str(), e.what());
    return 1;
  }
  const Scenario& s = sim->scenario();
  if (!PrepareOutputFolder(s.name, &o.out_dir, "serve")) return 2;
  struct sigaction stop = {};
  stop.sa_handler = OnStopSignal;
  sigemptyset(&stop.sa_mask);
  sigaction(SIGINT, &stop, nullptr);
  sigaction(SIGTERM, &stop, nullptr);

  if (server) {
    server->Start();
    std::printf("%s: teleop on %s:%d, %.1f s\n", s.name.c_str(), tcfg.address.c_str(), server->port(), s.duration_s);
    std::fflush(stdout);
  }
  // For a viewer attached by name (app/view_state.h): written every tick, read by whoever attaches.
  std::unique_ptr<ipc::ShmWriter<ViewState>> view;
  ViewState view_state;
  if (!o.view.empty()) {
    const mjModel* m = sim->robot_const().model();
    if (m->nq > kMaxViewQpos) {
      std::fprintf(stderr, "alphred serve: --view: the model has %d positions, a viewer takes at most %d\n", m->nq, kMaxViewQpos);
      return 2;
    }
    try {
      view = std::make_unique<ipc::ShmWriter<ViewState>>(ipc::TopicName(o.view, "view_state"), kViewStateLayout, "ViewState");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "alphred serve: --view: %s\n", e.what());
      return 2;
    }
    view_state.nq = static_cast<std::uint32_t>(m->nq);
    std::printf("%s: state published for `alphred view %s --attach %s`\n", s.name.c_str(), o.scenario.c_str(), o.view.c_str());
    std::fflush(stdout);
  }
  ServeLoops loops(*sim);
  // `stall process: teleop`: each SIGSTOP of the server's process (summary.json `stalled_processes`).
  struct Stall {
    pid_t pid;
    double t_s, resumed_s;   // resumed_s -1: stopped to the end
  };
  std::vector<Stall> teleop_stalls;
  teleop_stalls.reserve(kMaxFaults);
  const double dt = sim->robot_const().tick_s();
  double t0 = MonotonicSeconds();   // the wall time of simulated time sim_t0
  const double sim_t0 = sim->time_s();
  const double wall_start = t0;
  try {
    while (!sim->Done() && !g_stop_signal) {
      const double t_before = sim->time_s();
      const double release = t0 + (t_before - sim_t0);
      if (o.realtime) SleepUntil(release);
      const double start = MonotonicSeconds();
      sim->Tick();
      loops.AfterTick(*sim, start, o.realtime ? release : start, t_before);
      // Behind by more than a tick: carry on from now rather than run a burst to catch up
      // (the miss is counted; the simulation falls behind the wall clock).
      if (o.realtime && start > release + dt) t0 += start - release;
      if (view) {
        const mjData* d = sim->robot_const().data();
        std::copy(d->qpos, d->qpos + view_state.nq, view_state.qpos.begin());
        view_state.t_s = sim->time_s();
        view->Write(view_state, view_state.t_s);
      }
      if (server) {
        // `kill process: teleop`: the server's process gets a real SIGKILL (the source reads
        // no operator from the same tick on, as in lockstep); `stall`: SIGSTOP, then SIGCONT.
        const FaultSchedule& faults = sim->stack().faults();
        if (server->alive() && faults.Killed(FaultProcess::kTeleop, sim->time_s())) {
          server->Kill(sim->time_s());
        } else if (server->alive() && faults.Stopped(FaultProcess::kTeleop, sim->time_s()) != server->paused()) {
          server->Pause(!server->paused());
          if (server->paused()) teleop_stalls.push_back({server->child(), sim->time_s(), -1.0});
          else teleop_stalls.back().resumed_s = sim->time_s();
        }
        sim->safety_layer()->EngageEstop(source->safety().estop_latched());   // e-stop: the motors damp
        server->PublishState(StateReply(*sim, *source, sim->metrics().fell), start);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "alphred serve: simulation failed at t = %.3f s: %s\n", sim->time_s(), e.what());
    return 1;
  }
  const double wall = MonotonicSeconds() - wall_start;
  if (server) server->Stop();

  const fs::path dir(o.out_dir);
  bool ok = WriteRunOutputs(*sim, o.out_dir, "serve");
  Json j = ParseJson(SummaryJson(*sim, wall, g_stop_signal != 0), (dir / "summary.json").string());
  j["runtime"] = {{"processes", sim->process_estimator() != nullptr},
                  {"controller_process", sim->process_controller() != nullptr},
                  {"planner_process", sim->process_planner() != nullptr},
                  {"realtime", o.realtime}, {"free_running", o.free_running}, {"load_average_start", load_start},
                  {"load_average_end", LoadAverage()}, {"scheduling", realtime}};
  Json& L = j["loops"];
  L["hal"] = LoopJson(loops.hal.Stats());
  L["estimator"] = LoopJson(loops.estimator.Stats());
  L["controller"] = LoopJson(loops.controller.Stats());
  if (sim->controller_stats().solve_timings) L["mpc"] = LoopJson(loops.mpc.Stats());
  if (o.free_running) {   // each child's own schedule (process_link::ServePaced), not the HAL tick's
    LoopTimingStats own;
    auto child = [&](const char* name, bool has) {
      if (!has) return;
      L[name] = LoopJson(own);
      L[name]["clock"] = "own";
    };
    child("estimator", sim->process_estimator() && sim->process_estimator()->loop_stats(&own));
    child("controller", sim->process_controller() && sim->process_controller()->loop_stats(&own));
    child("mpc", sim->process_mpc() && sim->process_mpc()->loop_stats(&own));
  }
  // The HAL's trips (SummaryJson) and the teleop rules' own.
  Json trips = j.contains("safety_trips") ? j["safety_trips"] : Json::array();
  if (source) {
    L["teleop"] = LoopJson(server->timing());
    const teleop::TeleopSafety& safety = source->safety();
    AppendTeleopTrips(safety, &trips);
    const teleop::TeleopCounters c = server->counters();
    j["teleop"] = {{"address", tcfg.address}, {"port", server->port()}, {"connections", c.connections},
                   {"refused_clients", c.refused_clients}, {"disconnects", c.disconnects}, {"silent_drops", c.silent_drops},
                   {"frames_ok", c.frames_ok}, {"malformed", c.malformed}, {"non_finite", c.non_finite},
                   {"stale_sequence", c.stale_sequence}, {"out_of_range", c.out_of_range}, {"flood_frames", c.flood_frames},
                   {"replies_sent", c.replies_sent}, {"replies_dropped", c.replies_dropped},
                   {"requests", safety.requests()}, {"trips", safety.trips()},
                   {"final_state", teleop::ToString(safety.state())}, {"estop_latched", safety.estop_latched()},
                   {"last_gait_request", safety.last_gait() ? ToString(static_cast<GaitType>(safety.last_gait() - 1)) : "none"},
                   {"last_planner_request", static_cast<int>(safety.last_planner())}};
  }
  if (server && server->killed_pid() > 0) {
    Json& killed = j["killed_processes"];
    if (!killed.is_array()) killed = Json::array();
    killed.push_back({{"process", "teleop"}, {"pid", server->killed_pid()}, {"signal", "SIGKILL"},
                      {"t_s", server->killed_s()}});
  }
  if (!teleop_stalls.empty()) {
    Json& stalled = j["stalled_processes"];
    stalled = Json::array();
    for (const Stall& st : teleop_stalls)
      stalled.push_back({{"process", "teleop"}, {"pid", st.pid}, {"signal", "SIGSTOP"}, {"t_s", st.t_s},
                         {"resumed_s", st.resumed_s < 0.0 ? Json(nullptr) : Json(st.resumed_s)}});
  }
  j["safety_trips"] = trips;
  ok = ok && WriteFileAtomic((dir / "summary.json").string(), j.dump(2) + "\n");
  if (!ok) {
    std::fprintf(stderr, "alphred serve: cannot write the results into '%s'\n", o.out_dir.c_str());
    return 1;
  }
  const RunMetrics m = sim->metrics();
  const LoopTimingStats hs = loops.hal.Stats();
  std::printf("%s: %.2f s simulated in %.2f s wall (%s)\n", s.name.c_str(), m.sim_time_s, wall,
              o.realtime ? "real time" : "as fast as possible");
  std::printf("  hal loop %.1f Hz, %llu deadline misses, period error p50 %.0f us, p99 %.0f us, max %.0f us\n", hs.rate_hz,
              static_cast<unsigned long long>(hs.deadline_misses), hs.p50_us, hs.p99_us, hs.max_us);
  if (m.fell) std::printf("  FELL at %.2f s: %s\n", m.fall_time_s, m.fall_reason);
  std::printf("  results in %s/\n", o.out_dir.c_str());
  if (g_stop_signal) return 128 + g_stop_signal;
  return m.fell || sim->simulation_failure() ? 1 : 0;
}

}  // namespace

CommandRunner SetUpServeCommand(Arguments& sub) {
  auto o = std::make_shared<Options>();
  sub.Option("scenario", o->scenario, "the scenario file").Required().TypeName("FILE.yaml");
  sub.Flag("--realtime", o->realtime, "pace the simulation to the wall clock");
  sub.Option("--teleop", o->teleop, "accept an operator on this TCP port (127.0.0.1) or ADDR:PORT").TypeName("[ADDR:]PORT");
  sub.Option("--out", o->out_dir, "the folder to write into (default out/<scenario name>)").TypeName("DIR");
  sub.Option("--duration", o->duration_s, "run this long instead of the scenario's duration_s")
      .TypeName("S")
      .Check(ValueCheck::PositiveNumber());
  sub.Flag("--processes", o->processes, "the estimator, the MPC, the controller and the planner in their own processes (as runtime: {processes: true})");
  sub.Flag("--free-running", o->free_running,
           "with --realtime --processes: each child process at its own rate on its own clock, reading the latest input");
  sub.Option("--rt-priority", o->rt_priority, "SCHED_FIFO priority 1..99 for the loops (root or CAP_SYS_NICE)")
      .TypeName("N")
      .Check(ValueCheck::Range(1, 99));
  sub.Option("--cpu", o->cpu, "pin the loops to this CPU").TypeName("N").Check(ValueCheck::NonNegativeNumber());
  sub.Option("--view", o->view, "publish the state for `alphred view SCENARIO --attach NAME`").TypeName("NAME");
  sub.Footer(kHelp);
  return [o] { return Serve(*o); };
}

}  // namespace alphred::app

#include "app/report_command.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/config_error.h"
#include "core/atomic_file.h"
#include "app/report_manip.h"
#include "app/report_modes.h"
#include "core/order_stats.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred::app {
namespace {

const char* kHelp =
    "Runs the report's scenarios (pd_trot_turn, pd_trot_fast, pd_blocks, pd_slope, mpc_trot)\n"
    "from DIR (default: the repository's scenarios/) once with `controller: pd` and once with\n"
    "`controller: mpc`, everything else as the file says, and writes a Markdown table to FILE\n"
    "(default docs/results.md), atomically; then the mode scenarios (mode_omni_dynamic,\n"
    "mode_tour, when DIR has them) as they are, for the modes table. Exit status: 0 written\n"
    "(falls are results, not errors); 2 bad input.\n";

// The scenarios of the table, in order (issue 4's four, and the MPC's own trot).
const char* const kScenarios[] = {"pd_trot_turn", "pd_trot_fast", "pd_blocks", "pd_slope", "mpc_trot"};
// The scenarios of the modes table (issue 12), each run as its file says.
const char* const kModeScenarios[] = {"mode_omni_dynamic", "mode_tour"};
constexpr double kLastWindowS = 3.0;   // "speed reached": mean over the last 3 s
constexpr double kPaperCot = 2.6;      // D 4.2.2: trot at 1.0 m/s, 0.5 rad/s, 0.2 s phases
constexpr double kPaperHipPitchFraction = 0.70;   // D 6.1

struct Row {
  std::string scenario, controller, estimator;
  RunMetrics m;
  double speed_last_mps = 0.0;
  double commanded_last_mps = 0.0;
  double wall_s = 0.0;
  double hip_pitch_p50 = 0.0;   // fractions of the module's peak torque
  double hip_pitch_p95 = 0.0;
  double robot_mass_kg = 0.0;   // the robot model's total mass (the m of the cost of transport)
  double peak_torque_nm = 0.0;  // its modules' peak torque
};

// The hip-pitch module torque from the logged joint torques: the knee belt (D 2) makes the
// joint torques tau_j = T^T tau_m with theta_knee_motor = q_hip_pitch + q_knee, so the hip
// pitch module gives tau_hp - tau_knee: |tau_m| over every module and log row after the
// first second, as a fraction of the peak.
std::vector<double> HipPitchFractions(const LogBuffer& log, double peak_nm) {
  static const char* const kHp[] = {"tau_limb1_hip_pitch", "tau_limb2_hip_pitch", "tau_limb3_hip_pitch", "tau_limb4_hip_pitch"};
  static const char* const kKn[] = {"tau_limb1_knee", "tau_limb2_knee", "tau_limb3_knee", "tau_limb4_knee"};
  const int t = log.Column("t_s");
  std::vector<double> v;
  for (std::size_t r = 0; r < log.rows(); ++r) {
    if (log.value(r, t) < 1.0) continue;
    for (int i = 0; i < kNumLimbs; ++i)
      v.push_back(std::abs(log.value(r, log.Column(kHp[i])) - log.value(r, log.Column(kKn[i]))) / peak_nm);
  }
  return v;
}

// Horizontal distance covered over the last window of the log, per second, and the commanded
// speed at the end.
void LastWindow(const LogBuffer& log, double* speed_mps, double* commanded_mps) {
  const int t = log.Column("t_s"), x = log.Column("base_x_m"), y = log.Column("base_y_m");
  const int cx = log.Column("cmd_vx_mps"), cy = log.Column("cmd_vy_mps");
  const std::size_t last = log.rows() - 1;
  std::size_t first = last;
  while (first > 0 && log.value(first - 1, t) >= log.value(last, t) - kLastWindowS) --first;
  const double dt = log.value(last, t) - log.value(first, t);
  *speed_mps = dt > 0 ? std::hypot(log.value(last, x) - log.value(first, x), log.value(last, y) - log.value(first, y)) / dt : 0.0;
  *commanded_mps = std::hypot(log.value(last, cx), log.value(last, cy));
}

Row RunOne(const std::string& dir, const std::string& name, ControllerKind controller) {
  Scenario s = LoadScenario(dir + "/" + name + ".yaml");
  s.controller = controller;
  Row r;
  r.scenario = name;
  r.controller = ToString(controller);
  r.estimator = ToString(s.estimator);
  const auto t0 = std::chrono::steady_clock::now();
  Simulation sim(s);
  while (!sim.Done()) sim.Tick();
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.m = sim.metrics();
  LastWindow(sim.log(), &r.speed_last_mps, &r.commanded_last_mps);
  r.robot_mass_kg = sim.params().total_mass_kg;
  r.peak_torque_nm = sim.params().actuator.peak_torque_nm;
  const std::vector<double> hip = HipPitchFractions(sim.log(), r.peak_torque_nm);
  r.hip_pitch_p50 = hip.empty() ? NAN : Percentile(hip, 0.50);   // nearest rank
  r.hip_pitch_p95 = hip.empty() ? NAN : Percentile(hip, 0.95);
  return r;
}

std::string Fmt(const char* f, double v) {
  if (!std::isfinite(v)) return "n/a";
  char b[64];
  std::snprintf(b, sizeof(b), f, v);
  return b;
}

std::string Table(const std::vector<Row>& rows) {
  std::string t =
      "| scenario | controller | estimator | fell | speed, last 3 s (m/s) | commanded (m/s) | "
      "velocity RMSE (m/s) | yaw-rate RMSE (rad/s) | max roll (rad) | max pitch (rad) | "
      "cost of transport | hip-pitch torque, median / p95 / max |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    const std::string fell = r.m.fell ? "**fell** at " + Fmt("%.2f", r.m.fall_time_s) + " s" : "no";
    t += "| " + r.scenario + " | " + r.controller + " | " + r.estimator + " | " + fell + " | " +
         Fmt("%.2f", r.speed_last_mps) + " | " + Fmt("%.2f", r.commanded_last_mps) + " | " +
         Fmt("%.3f", r.m.velocity_tracking_rmse_mps) + " | " + Fmt("%.3f", r.m.yaw_rate_tracking_rmse_radps) + " | " +
         Fmt("%.3f", r.m.max_abs_roll_rad) + " | " + Fmt("%.3f", r.m.max_abs_pitch_rad) + " | " +
         Fmt("%.2f", r.m.cost_of_transport) + " | " + Fmt("%.0f %%", 100.0 * r.hip_pitch_p50) + " / " + Fmt("%.0f %%", 100.0 * r.hip_pitch_p95) + " / " +
         Fmt("%.0f %%", 100.0 * r.m.peak_torque_fraction[1]) + " |\n";
  }
  return t;
}

// The distinct values of `field` over the rows, formatted and joined by " or ".
std::string Distinct(const std::vector<Row>& rows, double Row::*field, const char* format) {
  std::vector<std::string> seen;
  for (const Row& r : rows) {
    const std::string v = Fmt(format, r.*field);
    if (std::find(seen.begin(), seen.end(), v) == seen.end()) seen.push_back(v);
  }
  std::string out;
  for (const std::string& v : seen) out += (out.empty() ? "" : " or ") + v;
  return out;
}

std::string ModesSection(const std::vector<ModeRow>& modes, const std::vector<TransitionRow>& transitions) {
  if (modes.empty()) return "";
  return "\n## Modes (D 2.1)\n\n"
         "The mode scenarios, each run as its file says (docs/modes.md). Per mode: the time spent\n"
         "performing it, its transitions excluded; distance and mean speed of the base; cost of\n"
         "transport from log.csv (200 Hz): the positive joint power sum_j max(0, tau_j qd_j),\n"
         "integrated, over m g d (n/a below 5 cm travelled); velocity RMSE against the command in\n"
         "the heading frame; and the smallest CoM support margin (summary.json's\n"
         "transitions[].min_support_margin_m, from the estimate) of the transitions into and out\n"
         "of it. Then every transition.\n\n" +
         ModesTables(modes, transitions);
}

std::string Document(const std::vector<Row>& rows, const std::string& modes) {
  std::string d =
      "# Results: position PD (D 4.2) and convex MPC (D 4.3) on the same scenarios\n\n"
      "Written by `build/alphred report` (src/app/report_command.cc); rerun it to refresh this\n"
      "file. Each scenario file under scenarios/ is run twice, with `controller: pd` and with\n"
      "`controller: mpc` (default MPC settings: horizon 10, dt 0.03 s, direct form, swing-leg\n"
      "dynamics, 250 Hz), everything else as the file says. The simulation is deterministic: the\n"
      "numbers do not depend on the machine. A fall is a result, not an omission.\n\n";
  d += Table(rows);
  d += "\nColumns (all from `summary.json`'s definitions, DESIGN.md):\n"
       "- *speed, last 3 s*: horizontal distance covered by the base over the last 3 s of the run,\n"
       "  divided by the time; *commanded*: the commanded speed at the end.\n"
       "- *velocity RMSE*, *yaw-rate RMSE*: against the command, after the first second, every\n"
       "  simulation tick, ground truth.\n"
       "- *cost of transport*: positive mechanical power of all joints, integrated, over m g d\n"
       "  (m = " + Distinct(rows, &Row::robot_mass_kg, "%.2f") +
       " kg, d the distance travelled): CoT = sum_t sum_j max(0, tau_j qd_j) dt / (m g d).\n"
       "- *hip-pitch torque*: the hip-pitch module's torque as a fraction of its " +
       Distinct(rows, &Row::peak_torque_nm, "%.0f") + " N m peak. The\n"
       "  knee is belt driven from the hip (D 2), so the module gives tau_hip_pitch - tau_knee of\n"
       "  the joint torques. Median and p95: over the four modules and every log row (200 Hz)\n"
       "  after the first second (from log.csv); max: the single largest\n"
       "  sample of the run at the simulation rate (summary.json's peak_torque_fraction; touchdown\n"
       "  impacts saturate it).\n\n";
  std::string cot;
  for (const Row& r : rows)
    if (r.scenario == "pd_trot_turn") cot += (cot.empty() ? "" : ", ") + r.controller + " " + Fmt("%.2f", r.m.cost_of_transport);
  d += "Cost of transport: D 4.2.2 reports " + Fmt("%.1f", kPaperCot) +
       " for ALPHRED-2's 1.0 m/s, 0.5 rad/s trot on 0.2 s phases, with the\n"
       "formula of D's reference [10] on the real robot; here the same trot (pd_trot_turn) gives " + cot + ".\n"
       "Ours counts only positive mechanical joint power: no motor, driver or transmission losses,\n"
       "no negative work paid for, so it is a lower bound on what a robot measures.\n\n"
       "Hip-pitch torque: D 6.1 reports the hip pitch using " + Fmt("%.0f %%", 100 * kPaperHipPitchFraction) +
       " of the actuator's peak torque in the trot; compare the p95\n"
       "column (the module's torque at the peaks of the stride).\n";
  d += modes;
  return d;
}

int Report(const std::string& out, const std::string& dir) {
  // The output's folder must take a file before ten simulations run (issue 15 item 8).
  {
    const std::string folder = out.find('/') == std::string::npos ? "." : out.substr(0, out.rfind('/') + 1);
    if (access(folder.c_str(), W_OK) != 0) {
      std::fprintf(stderr, "alphred report: --out: cannot write into '%s': %s\n", folder.c_str(), std::strerror(errno));
      return 2;
    }
  }
  std::vector<Row> rows;
  try {
    for (const char* name : kScenarios)
      for (ControllerKind c : {ControllerKind::kPd, ControllerKind::kMpc}) {
        rows.push_back(RunOne(dir, name, c));
        const Row& r = rows.back();
        std::printf("%-14s %-4s %s, %.2f m/s over the last 3 s (%.1f s wall)\n", r.scenario.c_str(), r.controller.c_str(),
                    r.m.fell ? "fell" : "no fall", r.speed_last_mps, r.wall_s);
        std::fflush(stdout);
      }
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  std::vector<ModeRow> modes;
  std::vector<TransitionRow> transitions;
  try {
    for (const char* name : kModeScenarios) {
      const std::string path = dir + "/" + name + ".yaml";
      if (access(path.c_str(), R_OK) != 0) continue;
      Simulation sim(LoadScenario(path));
      while (!sim.Done()) sim.Tick();
      ModeRows(sim, &modes, &transitions);
      std::printf("%-18s %s\n", name, sim.metrics().fell ? "fell" : "no fall");
      std::fflush(stdout);
    }
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  // The manipulation table (issue 13): D Table 5.1 through the geometry check, and the pick.
  std::string manipulation;
  try {
    const std::string path = dir + "/pick_box4.yaml";
    if (access(path.c_str(), R_OK) == 0) {
      Simulation sim(LoadScenario(path));
      while (!sim.Done()) sim.Tick();
      manipulation = ManipulationSection(sim.params(), &sim);
      std::printf("%-18s %s\n", "pick_box4", sim.metrics().fell ? "fell" : "no fall");
      std::fflush(stdout);
    }
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  if (!WriteFileAtomic(out, Document(rows, ModesSection(modes, transitions) + manipulation))) {
    std::fprintf(stderr, "alphred report: cannot write %s\n", out.c_str());
    return 2;
  }
  std::printf("wrote %s\n", out.c_str());
  return 0;
}

}  // namespace

CommandRunner SetUpReportCommand(Arguments& sub) {
  struct Options {
    std::string out = "docs/results.md";
    std::string scenarios = std::string(ALPHRED_SOURCE_DIR) + "/scenarios";
  };
  auto o = std::make_shared<Options>();
  sub.Option("--out", o->out, "the Markdown file to write").TypeName("FILE").ShowDefault();
  sub.Option("--scenarios", o->scenarios, "the folder of the scenario files").TypeName("DIR").ShowDefault();
  sub.Footer(kHelp);
  return [o] { return Report(o->out, o->scenarios); };
}

}  // namespace alphred::app

#include "app/report_modes.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "behavior/mode_machine.h"

namespace alphred::app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMinDistanceM = 0.05;   // below this a cost of transport means nothing

std::string Fmt(const char* f, double v) {
  if (!std::isfinite(v)) return "n/a";
  char b[64];
  std::snprintf(b, sizeof(b), f, v);
  return b;
}

double MinNan(double a, double b) {
  if (std::isnan(a)) return b;
  if (std::isnan(b)) return a;
  return std::min(a, b);
}

}  // namespace

double ModeRow::cost_of_transport() const {
  return distance_m >= kMinDistanceM ? positive_work_j / (mass_kg * kGravity * distance_m) : kNaN;
}

double ModeRow::velocity_rmse_mps() const { return time_s > 0 ? std::sqrt(speed_sq_err_sum / time_s) : kNaN; }

void ModeRows(const Simulation& sim, std::vector<ModeRow>* modes, std::vector<TransitionRow>* transitions) {
  std::vector<ModeInterval> timeline;
  std::vector<TransitionRecord> records;
  sim.stack().ReportModes(sim.time_s(), &timeline, &records);   // wherever the control cycle ran
  if (records.empty()) return;
  const std::string scenario = sim.scenario().name;
  for (const TransitionRecord& r : records) {
    TransitionRow t;
    t.scenario = scenario;
    t.from = ToString(r.from);
    t.to = ToString(r.to);
    t.ok = r.ok;
    t.reason = r.reason;
    t.duration_s = r.t_end_s - r.t_start_s;
    t.min_support_margin_m = r.min_support_margin_m;
    transitions->push_back(t);
  }
  const LogBuffer& log = sim.log();
  const int c_t = log.Column("t_s"), c_x = log.Column("base_x_m"), c_y = log.Column("base_y_m");
  const int c_vx = log.Column("vx_W_mps"), c_vy = log.Column("vy_W_mps"), c_yaw = log.Column("yaw_rad");
  const int c_cx = log.Column("cmd_vx_mps"), c_cy = log.Column("cmd_vy_mps");
  static const char* const kJoints[] = {"hip_yaw", "hip_pitch", "knee"};
  std::vector<std::pair<int, int>> power;   // (tau, qd) columns
  for (int i = 1; i <= kNumLimbs; ++i)
    for (const char* j : kJoints) {
      const std::string s = "limb" + std::to_string(i) + "_" + j;
      power.emplace_back(log.Column("tau_" + s), log.Column("qd_" + s));
    }
  const auto in_transition = [&](double t) {
    for (const TransitionRecord& r : records)
      if (t >= r.t_start_s && t < r.t_end_s) return true;
    return false;
  };
  const std::size_t first_mode = modes->size();
  const auto row_of = [&](MachineState m) -> ModeRow& {
    for (std::size_t k = first_mode; k < modes->size(); ++k)
      if ((*modes)[k].mode == ToString(m)) return (*modes)[k];
    ModeRow r;
    r.scenario = scenario;
    r.mode = ToString(m);
    r.mass_kg = sim.params().total_mass_kg;
    r.min_support_margin_m = kNaN;
    modes->push_back(r);
    return modes->back();
  };
  for (const ModeInterval& iv : timeline) row_of(iv.mode);
  for (const TransitionRecord& r : records) {
    row_of(r.from).min_support_margin_m = MinNan(row_of(r.from).min_support_margin_m, r.min_support_margin_m);
    row_of(r.to).min_support_margin_m = MinNan(row_of(r.to).min_support_margin_m, r.min_support_margin_m);
  }
  for (std::size_t k = 1; k < log.rows(); ++k) {
    const double t0 = log.value(k - 1, c_t), t1 = log.value(k, c_t), dt = t1 - t0;
    if (in_transition(t0)) continue;
    const ModeInterval* iv = nullptr;
    for (const ModeInterval& i : timeline)
      if (t0 >= i.t_enter_s && t0 < i.t_exit_s) iv = &i;
    if (iv == nullptr) continue;
    ModeRow& r = row_of(iv->mode);
    r.time_s += dt;
    r.distance_m += std::hypot(log.value(k, c_x) - log.value(k - 1, c_x), log.value(k, c_y) - log.value(k - 1, c_y));
    for (const auto& [tau, qd] : power) r.positive_work_j += std::max(0.0, log.value(k, tau) * log.value(k, qd)) * dt;
    // The command is in the body's heading frame.
    const double yaw = log.value(k, c_yaw), cx = log.value(k, c_cx), cy = log.value(k, c_cy);
    const double ex = log.value(k, c_vx) - (std::cos(yaw) * cx - std::sin(yaw) * cy);
    const double ey = log.value(k, c_vy) - (std::sin(yaw) * cx + std::cos(yaw) * cy);
    r.speed_sq_err_sum += (ex * ex + ey * ey) * dt;
  }
}

std::string ModesTables(const std::vector<ModeRow>& modes, const std::vector<TransitionRow>& transitions) {
  std::string t =
      "| scenario | mode | time performing it (s) | distance (m) | mean speed (m/s) | cost of transport | "
      "velocity RMSE (m/s) | min support margin of its transitions (m) |\n"
      "|---|---|---|---|---|---|---|---|\n";
  for (const ModeRow& r : modes)
    t += "| " + r.scenario + " | " + r.mode + " | " + Fmt("%.1f", r.time_s) + " | " + Fmt("%.2f", r.distance_m) + " | " +
         Fmt("%.2f", r.speed_mps()) + " | " + Fmt("%.2f", r.cost_of_transport()) + " | " +
         Fmt("%.3f", r.velocity_rmse_mps()) + " | " + Fmt("%.3f", r.min_support_margin_m) + " |\n";
  t += "\n| scenario | transition | ok | duration (s) | min support margin (m) | reason |\n|---|---|---|---|---|---|\n";
  for (const TransitionRow& r : transitions)
    t += "| " + r.scenario + " | " + r.from + " -> " + r.to + " | " + (r.ok ? "yes" : "**no**") + " | " +
         Fmt("%.2f", r.duration_s) + " | " + Fmt("%.3f", r.min_support_margin_m) + " | " + r.reason + " |\n";
  return t;
}

}  // namespace alphred::app

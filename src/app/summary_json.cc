#include "app/summary_json.h"

#include <algorithm>
#include <vector>

#include "core/json_writer.h"
#include "core/order_stats.h"
#include "sim/mujoco_errors.h"

namespace alphred::app {
namespace {

// {"median": .., "p99": .., "max": ..} of a loop's timings, microseconds.
void WriteTimings(JsonWriter& j, const char* key, const TimingBuffer& t) {
  double median = 0, p99 = 0, max = 0;
  t.Stats(&median, &p99, &max);
  j.Key(key).BeginObject().Key("median").Number(median).Key("p99").Number(p99).Key("max").Number(max).EndObject();
}

}  // namespace

std::string SummaryJson(const Simulation& sim, double wall_time_s) {
  const RunMetrics m = sim.metrics();
  const Scenario& s = sim.scenario();
  const double calls = static_cast<double>(sim.controller_timings().count);
  JsonWriter j;
  j.BeginObject();
  j.Key("scenario").String(s.name);
  j.Key("scenario_file").String(s.file);
  j.Key("robot").String(sim.params().name);
  j.Key("seed").Int(s.seed);
  j.Key("sim_time_s").Number(m.sim_time_s);
  j.Key("wall_time_s").Number(wall_time_s);
  j.Key("real_time_factor").Number(wall_time_s > 0 ? m.sim_time_s / wall_time_s : 0.0);
  // A blow-up ends the run; its scores describe the part before it (DESIGN.md summary.json).
  j.Key("simulation_failed").Bool(sim.simulation_failure() != nullptr);
  j.Key("simulation_failure").String(sim.simulation_failure() ? sim.simulation_failure() : "");
  j.Key("fell").Bool(m.fell);
  if (m.fell) j.Key("fall_time_s").Number(m.fall_time_s);
  else j.Key("fall_time_s").Null();
  j.Key("fall_reason").String(m.fall_reason);
  j.Key("distance_m").Number(m.distance_m);
  j.Key("displacement_m").Number(m.displacement_m);
  j.Key("mean_speed_mps").Number(m.mean_speed_mps);
  j.Key("velocity_tracking_rmse_mps").Number(m.velocity_tracking_rmse_mps);
  j.Key("yaw_rate_tracking_rmse_radps").Number(m.yaw_rate_tracking_rmse_radps);
  j.Key("yaw_error_rmse_rad").Number(m.yaw_error_rmse_rad);
  j.Key("max_abs_roll_rad").Number(m.max_abs_roll_rad);
  j.Key("max_abs_pitch_rad").Number(m.max_abs_pitch_rad);
  j.Key("min_base_height_m").Number(m.min_base_height_m);
  j.Key("final_base_height_m").Number(m.final_base_height_m);
  j.Key("cost_of_transport").Number(m.cost_of_transport);
  j.Key("cost_of_transport_formula").String("sum_joints integral max(tau*qd, 0) dt / (m g distance)");
  j.Key("peak_torque_fraction").BeginObject();
  j.Key("hip_yaw").Number(m.peak_torque_fraction[0]);
  j.Key("hip_pitch").Number(m.peak_torque_fraction[1]);
  j.Key("knee").Number(m.peak_torque_fraction[2]);
  j.EndObject();
  j.Key("controller").BeginObject();
  j.Key("name").String(sim.controller().name());
  j.Key("configured_rate_hz").Number(sim.controller_rate_hz());
  j.Key("achieved_rate_hz").Number(m.sim_time_s > 0 ? calls / m.sim_time_s : 0.0);
  WriteTimings(j, "cycle_us", sim.controller_timings());
  const ControllerStats stats = sim.controller().stats();
  j.Key("solver_failures").Int(stats.solver_failures);
  if (const TimingBuffer* solve = stats.solve_timings) {
    j.Key("solves").Int(static_cast<long long>(solve->count));
    WriteTimings(j, "solve_us", *solve);
  }
  j.Key("safe_stand").Bool(stats.safe_stand);
  j.EndObject();
  j.Key("planner").String(ToString(s.planner));
  if (const PlanningLoop* p = sim.planning()) {   // planner: zmp_qp | nlp (docs/planning.md)
    j.Key("plans").Int(p->stats().plans);
    j.Key("plans_failed").Int(p->stats().plans_failed);
    j.Key("plans_late").Int(p->stats().plans_late);
    j.Key("safe_stops").Int(p->stats().safe_stops);
    const OrderStats ms = OrderStatsOf(p->solve_ms());
    j.Key("plan_solve_ms").BeginObject().Key("median").Number(ms.median).Key("max").Number(ms.max).EndObject();
  }
  j.Key("estimator").String(ToString(s.estimator));
  const EstimationMetrics e = sim.estimation_metrics();
  j.Key("estimation").BeginObject();
  j.Key("estimator").String(sim.estimator().name());
  j.Key("position_drift_per_m").Number(e.position_drift_per_m);
  j.Key("final_position_error_m").Number(e.final_position_error_m);
  j.Key("velocity_rmse_mps").Number(e.velocity_rmse_mps);
  j.Key("roll_pitch_rmse_rad").Number(e.roll_pitch_rmse_rad);
  j.Key("yaw_drift_rad").Number(e.yaw_drift_rad);
  j.Key("nees_mean").Number(e.nees_mean);
  j.Key("nees_dof").Int(9);
  WriteTimings(j, "cycle_us", sim.estimator_timings());
  j.EndObject();
  j.Key("contact_estimator").String(ToString(s.contact_estimator));
  {
    // The foot switches' own record: swings they saw and false closures they produced.
    int swings = 0, pulses = 0;
    for (int i = 0; i < kNumLimbs; ++i) {
      swings += sim.robot_const().contact_switch(i).swings();
      pulses += sim.robot_const().contact_switch(i).false_pulses();
    }
    j.Key("contact_switch").BeginObject().Key("swings").Int(swings).Key("false_pulses").Int(pulses).EndObject();
  }
  j.Key("rejected_commands").Int(const_cast<Simulation&>(sim).robot().rejected_commands());
  j.Key("mujoco_warnings").Int(sim::MujocoWarningCount());
  j.EndObject();
  return j.str() + "\n";
}

}  // namespace alphred::app

#include "app/summary_json.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include "behavior/biped_mode.h"
#include "behavior/caster_mode.h"
#include "core/json.h"
#include "core/order_stats.h"
#include "sim/mujoco_errors.h"

namespace alphred::app {
namespace {

// 9 significant digits, what summary.json has always printed (and log.csv prints): as a
// double, so nlohmann writes those digits and not the last bits of the simulation's sums.
double Sig9(double v) {
  if (!std::isfinite(v)) return v;   // written as null
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.9g", v);
  return std::strtod(buf, nullptr);
}

// {"median": .., "p99": .., "max": ..} of a loop's timings, microseconds.
Json Timings(const TimingBuffer& t) {
  double median = 0, p99 = 0, max = 0;
  t.Stats(&median, &p99, &max);
  return {{"median", Sig9(median)}, {"p99", Sig9(p99)}, {"max", Sig9(max)}};
}

}  // namespace

std::string SummaryJson(const Simulation& sim, double wall_time_s, bool interrupted) {
  const RunMetrics m = sim.metrics();
  const Scenario& s = sim.scenario();
  const double calls = static_cast<double>(sim.controller_timings().count);
  Json j;
  j["scenario"] = s.name;
  j["scenario_file"] = s.file;
  j["robot"] = sim.params().name;
  j["seed"] = s.seed;
  j["sim_time_s"] = Sig9(m.sim_time_s);
  j["wall_time_s"] = Sig9(wall_time_s);
  j["real_time_factor"] = Sig9(wall_time_s > 0 ? m.sim_time_s / wall_time_s : 0.0);
  // A blow-up ends the run; its scores describe the part before it (DESIGN.md summary.json).
  j["interrupted"] = interrupted;
  j["simulation_failed"] = sim.simulation_failure() != nullptr;
  j["simulation_failure"] = sim.simulation_failure() ? sim.simulation_failure() : "";
  j["fell"] = m.fell;
  j["fall_time_s"] = m.fell ? Json(Sig9(m.fall_time_s)) : Json(nullptr);
  j["fall_reason"] = m.fall_reason;
  j["distance_m"] = Sig9(m.distance_m);
  j["displacement_m"] = Sig9(m.displacement_m);
  j["mean_speed_mps"] = Sig9(m.mean_speed_mps);
  j["velocity_tracking_rmse_mps"] = Sig9(m.velocity_tracking_rmse_mps);
  j["yaw_rate_tracking_rmse_radps"] = Sig9(m.yaw_rate_tracking_rmse_radps);
  j["yaw_error_rmse_rad"] = Sig9(m.yaw_error_rmse_rad);
  j["max_abs_roll_rad"] = Sig9(m.max_abs_roll_rad);
  j["max_abs_pitch_rad"] = Sig9(m.max_abs_pitch_rad);
  j["min_base_height_m"] = Sig9(m.min_base_height_m);
  j["final_base_height_m"] = Sig9(m.final_base_height_m);
  j["cost_of_transport"] = Sig9(m.cost_of_transport);
  j["cost_of_transport_formula"] = "sum_joints integral max(tau*qd, 0) dt / (m g distance)";
  j["peak_torque_fraction"] = {{"hip_yaw", Sig9(m.peak_torque_fraction[0])},
                               {"hip_pitch", Sig9(m.peak_torque_fraction[1])},
                               {"knee", Sig9(m.peak_torque_fraction[2])}};
  Json& c = j["controller"];
  c["name"] = sim.controller_name();
  c["configured_rate_hz"] = Sig9(sim.controller_rate_hz());
  c["achieved_rate_hz"] = Sig9(m.sim_time_s > 0 ? calls / m.sim_time_s : 0.0);
  c["cycle_us"] = Timings(sim.controller_timings());
  const ControllerStats stats = sim.controller_stats();
  c["solver_failures"] = stats.solver_failures;
  if (const TimingBuffer* solve = stats.solve_timings) {
    c["solves"] = solve->count;
    c["solve_us"] = Timings(*solve);
  }
  c["safe_stand"] = stats.safe_stand;
  j["planner"] = ToString(s.planner);
  if (const PlanningLoop* p = sim.planning()) {   // planner: zmp_qp | nlp (docs/planning.md)
    j["plans"] = p->stats().plans;
    j["plans_failed"] = p->stats().plans_failed;
    j["plans_late"] = p->stats().plans_late;
    j["safe_stops"] = p->stats().safe_stops;
    const OrderStats ms = OrderStatsOf(p->solve_ms());
    j["plan_solve_ms"] = {{"median", Sig9(ms.median)}, {"max", Sig9(ms.max)}};
  }
  j["estimator"] = ToString(s.estimator);
  const EstimationMetrics e = sim.estimation_metrics();
  Json& est = j["estimation"];
  est["estimator"] = sim.estimator().name();
  est["position_drift_per_m"] = Sig9(e.position_drift_per_m);
  est["final_position_error_m"] = Sig9(e.final_position_error_m);
  est["velocity_rmse_mps"] = Sig9(e.velocity_rmse_mps);
  est["roll_pitch_rmse_rad"] = Sig9(e.roll_pitch_rmse_rad);
  est["yaw_drift_rad"] = Sig9(e.yaw_drift_rad);
  est["nees_mean"] = Sig9(e.nees_mean);
  est["nees_dof"] = 9;
  est["cycle_us"] = Timings(sim.estimator_timings());
  j["contact_estimator"] = ToString(s.contact_estimator);
  {
    // The foot switches' own record: swings they saw and false closures they produced.
    int swings = 0, pulses = 0;
    for (int i = 0; i < kNumLimbs; ++i) {
      swings += sim.robot_const().contact_switch(i).swings();
      pulses += sim.robot_const().contact_switch(i).false_pulses();
    }
    j["contact_switch"] = {{"swings", swings}, {"false_pulses", pulses}};
  }
  {
    // The mode machine's record (DESIGN.md "With modes, tasks and the runtime").
    std::vector<ModeInterval> timeline;
    std::vector<TransitionRecord> transitions;
    sim.stack().ReportModes(m.sim_time_s, &timeline, &transitions);
    Json modes = Json::array();
    for (const ModeInterval& i : timeline)
      modes.push_back({{"mode", ToString(i.mode)}, {"t_enter_s", Sig9(i.t_enter_s)}, {"t_exit_s", Sig9(i.t_exit_s)}});
    j["modes"] = modes;
    Json list = Json::array();
    for (const TransitionRecord& r : transitions)
      list.push_back({{"from", ToString(r.from)},
                      {"to", ToString(r.to)},
                      {"t_start_s", Sig9(r.t_start_s)},
                      {"t_end_s", Sig9(r.t_end_s)},
                      {"ok", r.ok},
                      {"reason", r.reason},
                      {"min_support_margin_m", Sig9(r.min_support_margin_m)}});
    j["transitions"] = list;
    j["mode_records_dropped"] = sim.stack().mode_records_dropped();
  }
  if (!s.tasks.empty()) {
    // The scenario's tasks (DESIGN.md): how each ended, by the mode that took it, and what
    // the ground truth measured (eval/task_scorer.h). A task no mode took was never run.
    Json list = Json::array();
    for (const ScenarioTask& task : s.tasks) {
      const int index = task.request.index;
      const TaskRecord* rec = nullptr;
      for (int mi = 0; mi < kNumLocomotionModes && !rec; ++mi) {
        const ModeBehavior* mode = sim.stack().machine().mode_behavior(static_cast<LocomotionMode>(mi));
        for (int k = 0; mode && k < mode->task_count() && !rec; ++k)
          if (mode->task(k).index == index) rec = &mode->task(k);
      }
      // carry_to outside the caster mode: the stack's carry (behavior/manip_carry.h).
      const ManipCarry* carry = sim.stack().carry();
      int carry_k = -1;
      for (int k = 0; carry && !rec && k < carry->count(); ++k)
        if (carry->record(k).index == index) {
          rec = &carry->record(k);
          carry_k = k;
        }
      const TaskTruth& t = sim.task_scores().truth(index);
      Json truth = {{"max_stance_slip_m", t.seen ? Json(Sig9(t.max_stance_slip_m)) : Json()}};
      if (task.request.kind == TaskKind::kPress) {
        truth["force_n"] = task.request.force_n;
        truth["press_force_mean_n"] = Sig9(t.press_force_mean_n);
        truth["press_force_rmse_frac"] = Sig9(t.press_force_rmse_frac);
        truth["press_samples"] = t.press_samples;
      } else if (task.request.kind == TaskKind::kStrike) {
        truth["speed_mps_asked"] = task.request.speed_mps;
        truth["strike_speed_mps"] = Sig9(t.strike_speed_mps);
        truth["peak_contact_force_n"] = Sig9(t.strike_peak_force_n);
      }
      const bool ran = rec != nullptr && rec->status != TaskStatus::kQueued;
      // A manipulation task: its package (the scenario's truth beside what the robot found)
      // and, for a pick, the geometry check the robot ran before contact.
      Json package = nullptr;
      Json estimate = Json::object();
      Json grasp = nullptr;
      if (task.request.package >= 0 && task.request.package < static_cast<int>(s.packages.size())) {
        const sim::PackageConfig& p = s.packages[task.request.package];
        package = p.name;
        truth["size_m"] = {p.size_m[0], p.size_m[1], p.size_m[2]};
        truth["mass_kg"] = p.mass_kg;
        truth["face_yield_n"] = p.face_yield_n;
      }
      if (const auto* caster = dynamic_cast<const CasterMode*>(sim.stack().machine().mode_behavior(LocomotionMode::kCaster))) {
        const ManipTaskDesk& desk = caster->manipulation_tasks();
        for (int k = 0; k < desk.count(); ++k) {
          if (desk.record(k).index == index && desk.record(k).kind == TaskKind::kDrop) {
            // The drop-off: where the robot set the box down (estimate) and, below, where it came
            // to rest on the truth beside the target.
            const Vec3& c = desk.set_down_W_m(k);
            if (c.allFinite()) estimate["set_down_m"] = {Sig9(c.x()), Sig9(c.y()), Sig9(c.z())};
            const Vec3& a = desk.aim_W_m(k);
            if (a.allFinite()) {
              estimate["aim_m"] = {Sig9(a.x()), Sig9(a.y()), Sig9(a.z())};
              // Against the target (the last carry_to's point), horizontal: the miss on the estimate.
              const Vec3& target = task.request.point_W_m;
              estimate["aim_miss_m"] = Sig9(std::hypot(a.x() - target.x(), a.y() - target.y()));
              estimate["reaim_m"] = Sig9(desk.reaim_m(k));
            }
            const double margin = desk.drop_tip_margin_m(k);
            if (std::isfinite(margin)) estimate["tip_margin_m"] = Sig9(margin);
          }
          if (desk.record(k).index != index || desk.record(k).kind != TaskKind::kPick) continue;
          const task::GraspChoice& g = desk.grasp(k);
          grasp = {{"verdict", task::ToString(g.check.verdict)},
                   {"turned_90_deg", g.turned},
                   {"front", task::ToString(g.check.front_reason)},
                   {"back", task::ToString(g.check.back_reason)},
                   {"hip_yaw_needed_front_deg", Sig9(g.check.front_yaw_needed_rad * 180.0 / std::numbers::pi)},
                   {"hip_yaw_needed_back_deg", Sig9(g.check.back_yaw_needed_rad * 180.0 / std::numbers::pi)},
                   {"front_window_m", {Sig9(g.check.front_d_min_m), Sig9(g.check.front_d_max_m)}},
                   {"box_along_heading_m", Sig9(desk.placement(k).x())},
                   {"box_across_heading_m", Sig9(desk.placement(k).y())},
                   {"box_yaw_off_deg", Sig9(desk.placement(k).z() * 180.0 / std::numbers::pi)},
                   {"faced_foot_far_edge_m", Sig9(desk.faced_foot_far_u_m(k))}};
          if (desk.scanned(k)) {
            // The scan's sizes in the package's own axes (length, width, height: truth's
            // order); turned, K's Y (across the clamped faces) is the package's length.
            const task::BoxScan& b = desk.scan(k);
            const int ax = g.turned ? 1 : 0, ay = g.turned ? 0 : 1;
            const auto how = [&](int a) { return b.measured[a] ? "measured" : (b.deduced[a] ? "deduced" : "unknown"); };
            estimate["size_m"] = {Sig9(b.size_m[ax]), Sig9(b.size_m[ay]), Sig9(b.size_m.z())};
            estimate["size_source"] = {how(ax), how(ay), how(2)};
            estimate["centre_K_m"] = {Sig9(b.centre_K_m.x()), Sig9(b.centre_K_m.y()), Sig9(b.centre_K_m.z())};
            estimate["face_std_m"] = {Sig9(desk.scan_width(k).left_std_m), Sig9(desk.scan_width(k).right_std_m)};
            estimate["clamp_torque_cap_nm"] = Sig9(desk.clamp_torque_nm(k));
            estimate["clamp_force_n"] = {Sig9(desk.clamp_force_n(k)[0]), Sig9(desk.clamp_force_n(k)[1])};
            if (desk.lifted(k)) {   // the pause after lift-off (D 5.2.4); NaN-free: -1 when not estimated
              const auto mass = [](const task::MassEstimate& e) {
                return e.status == task::MassEstimateStatus::kOk ? Sig9(e.mass_kg) : -1.0;
              };
              estimate["mass_kg_hip_pitch"] = mass(desk.mass_hip_pitch(k));
              estimate["mass_kg_least_squares"] = mass(desk.mass_least_squares(k));
              estimate["grip_force_n"] = Sig9(desk.grip_force_n(k));
            }
          }
        }
      }
      if (const auto* biped = dynamic_cast<const BipedMode*>(sim.stack().machine().mode_behavior(LocomotionMode::kBiped))) {
        // The biped's pick off a shelf (behavior/biped_pick_desk.h): its check before contact.
        const BipedPickDesk& picks = biped->picks();
        for (int k = 0; k < picks.count(); ++k) {
          if (picks.record(k).index != index) continue;
          const BipedShelfCheck& c = picks.check(k);
          const Vec3& p = picks.placement(k);
          grasp = {{"mode", "biped"},
                   {"verdict", ToString(c.verdict)},
                   {"pads", task::ToString(c.reach)},
                   {"turned_90_deg", picks.turned(k)},
                   {"body_height_m", Sig9(c.body_height_m)},
                   {"face_centre_above_hips_m", Sig9(c.face_centre_z_B_m)},
                   {"window_m", {Sig9(c.d_min_m), Sig9(c.d_max_m)}},
                   {"near_face_max_m", Sig9(c.near_face_max_m)},
                   {"faced_foot_far_edge_m", Sig9(c.faced_foot_far_m)},
                   {"overhang_needed_m", Sig9(c.overhang_needed_m)},
                   {"com_margin_planning_mass_m", Sig9(c.com_margin_m)},
                   {"box_along_heading_m", Sig9(p.x())},
                   {"box_across_heading_m", Sig9(p.y())},
                   {"box_yaw_off_deg", Sig9(p.z() * 180.0 / std::numbers::pi)}};
        }
      }
      Json entry = {{"type", ToString(task.request.kind)},
                      {"package", package},
                      {"limb", task.request.limb + 1},
                      {"status", rec ? ToString(rec->status) : "refused"},
                      {"reason", rec ? rec->reason : "no mode that performs it was active"},
                      {"t_request_s", Sig9(task.t_s)},
                      {"t_start_s", ran ? Json(Sig9(rec->t_start_s)) : Json()},
                      {"t_contact_s", ran && rec->t_contact_s >= 0.0 ? Json(Sig9(rec->t_contact_s)) : Json()},
                      {"t_end_s", ran && rec->t_end_s >= 0.0 ? Json(Sig9(rec->t_end_s)) : Json()},
                      {"estimate", estimate},
                      {"truth", truth}};
      if (!grasp.is_null()) entry["grasp"] = grasp;
      if (task.request.kind == TaskKind::kDrop && task.request.package >= 0) {
        // The delivery (issue 13): the package's rest on the truth at the end of the run against
        // the target (the last carry_to's point), horizontal.
        const std::vector<sim::PackageState> packages = sim.robot_const().PackageStates();
        const sim::PackageState& p = packages[task.request.package];
        const Vec3& target = task.request.point_W_m;
        entry["truth"]["target_m"] = {Sig9(target.x()), Sig9(target.y())};
        entry["truth"]["rest_pos_m"] = {Sig9(p.pos_W_m.x()), Sig9(p.pos_W_m.y()), Sig9(p.pos_W_m.z())};
        entry["truth"]["rest_miss_m"] = Sig9(std::hypot(p.pos_W_m.x() - target.x(), p.pos_W_m.y() - target.y()));
        entry["truth"]["upright"] = p.upright;
        entry["truth"]["on_back"] = p.on_back;
      }
      if (carry_k >= 0 && task.request.kind == TaskKind::kApproach) {
        // The approach (behavior/manip_approach.h): where it aimed, its stops, and the box's
        // placement lying (the estimate) from the pick's nominal one; beside it on the truth.
        const ApproachResult& a = carry->approach(carry_k);
        estimate["stand_target_m"] = {Sig9(a.p_stand_W_m.x()), Sig9(a.p_stand_W_m.y())};
        estimate["stand_target_yaw_deg"] = Sig9(a.yaw_stand_rad * 180.0 / std::numbers::pi);
        estimate["box_distance_nominal_m"] = Sig9(a.distance_m);
        estimate["stops"] = a.tries;
        estimate["stop_error_m"] = {Sig9(a.stop_error.x()), Sig9(a.stop_error.y())};
        estimate["stop_error_yaw_deg"] = Sig9(a.stop_error.z() * 180.0 / std::numbers::pi);
        if (a.lying) {
          estimate["placement_error_along_m"] = Sig9(a.placement_error.x());
          estimate["placement_error_across_m"] = Sig9(a.placement_error.y());
          estimate["placement_error_yaw_deg"] = Sig9(a.placement_error.z() * 180.0 / std::numbers::pi);
        }
        entry["estimate"] = estimate;
      } else if (carry_k >= 0) {
        // The trot's tracking while carrying (from the estimate) and the body the MPC planned for.
        const CarryTracking& t = carry->tracking(carry_k);
        Json c = {{"payload_model", carry->config().payload_model},
                  {"target_m", {Sig9(task.request.point_W_m.x()), Sig9(task.request.point_W_m.y())}},
                  {"miss_m", Sig9(carry->miss_m(carry_k))},
                  {"tracking",
                   {{"samples", t.samples},
                    {"velocity_rmse_mps", Sig9(t.velocity_rmse_mps)},
                    {"height_mean_m", Sig9(t.height_mean_m)},
                    {"height_std_m", Sig9(t.height_std_m)},
                    {"roll_rmse_rad", Sig9(t.roll_rmse_rad)},
                    {"pitch_rmse_rad", Sig9(t.pitch_rmse_rad)},
                    {"max_abs_roll_rad", Sig9(t.max_abs_roll_rad)},
                    {"max_abs_pitch_rad", Sig9(t.max_abs_pitch_rad)}}}};
        if (carry->payload_applied()) {
          const mpc::SrbBody& b = carry->body();
          c["mpc_body"] = {{"mass_kg", Sig9(b.params.mass_kg)},
                           {"com_B_m", {Sig9(b.p_BC_m.x()), Sig9(b.p_BC_m.y()), Sig9(b.p_BC_m.z())}},
                           {"inertia_kgm2", {Sig9(b.params.inertia_kgm2.x()), Sig9(b.params.inertia_kgm2.y()), Sig9(b.params.inertia_kgm2.z())}},
                           {"inertia_products_kgm2", {Sig9(b.params.inertia_products_kgm2.x()), Sig9(b.params.inertia_products_kgm2.y()),
                                                      Sig9(b.params.inertia_products_kgm2.z())}}};
        }
        entry["carry"] = c;
      }
      list.push_back(entry);
    }
    j["tasks"] = list;
  }
  if (!s.packages.empty()) {
    // Where each package ended (DESIGN.md `packages`).
    Json list = Json::array();
    for (const sim::PackageState& p : sim.robot_const().PackageStates())
      list.push_back({{"name", p.name},
                      {"pos_m", {Sig9(p.pos_W_m.x()), Sig9(p.pos_W_m.y()), Sig9(p.pos_W_m.z())}},
                      {"on_back", p.on_back},
                      {"upright", p.upright}});
    j["packages"] = list;
  }
  j["rejected_commands"] = const_cast<Simulation&>(sim).robot().rejected_commands();
  j["mujoco_warnings"] = sim::MujocoWarningCount();
  // The HAL-side safety layer's trips (serve adds the teleop rules' own) and the faults run.
  if (const SafetyLayer* hal = sim.safety_layer()) {
    Json trips = Json::array();
    for (std::size_t i = 0; i < std::min(hal->trips(), SafetyLayer::kMaxTrips); ++i) {
      const HalTripKind kind = hal->trip(i).kind;
      trips.push_back({{"t_s", Sig9(hal->trip(i).t_s)}, {"kind", ToString(kind)},
                       {"detail", kind == HalTripKind::kEstop || !hal->config().safe_sit
                                      ? "hal: the motors damp (kd " + std::to_string(hal->config().damping_kd) + " N m s/rad)"
                                      : "hal: the motors damp, then a safe sit, held until reset"}});
    }
    j["safety_trips"] = trips;
    j["safety"] = {{"state", ToString(hal->state())},
                   {"latched_s", hal->latched_since_s() >= 0.0 ? Json(Sig9(hal->latched_since_s())) : Json(nullptr)},
                   {"sit_start_s", hal->sit_start_s() >= 0.0 ? Json(Sig9(hal->sit_start_s())) : Json(nullptr)},
                   {"non_finite_commands", hal->rejected_commands() - sim.robot_const().rejected_commands()}};
  }
  if (!s.faults.empty()) {
    Json list = Json::array();
    for (const Fault& f : s.faults) {
      Json e = {{"t_s", f.t_s}, {"type", ToString(f.type)}};
      if (f.process != FaultProcess::kNone) e["process"] = ToString(f.process);
      if (f.stream != FaultStream::kNone) e["stream"] = ToString(f.stream);
      if (std::isfinite(f.duration_s)) e["duration_s"] = f.duration_s;
      if (f.type == FaultType::kDelay) e["delay_s"] = f.delay_s;
      list.push_back(e);
    }
    j["faults"] = list;
  }
  // A loop that is a process and was killed by a fault: the real SIGKILL (docs/runtime.md).
  Json killed = Json::array();
  auto add_killed = [&](const char* name, const process_link::Child& c) {
    if (c.killed_pid() > 0)
      killed.push_back({{"process", name}, {"pid", c.killed_pid()}, {"signal", "SIGKILL"}, {"t_s", Sig9(c.killed_s())}});
  };
  if (const ProcessEstimator* p = sim.process_estimator()) add_killed("estimator", p->process());
  if (const ProcessController* p = sim.process_controller()) add_killed("controller", p->process());
  if (const ProcessPlanner* p = sim.process_planner()) add_killed("planner", p->process());
  if (const ProcessMpc* p = sim.process_mpc()) add_killed("mpc", p->process());
  if (!killed.empty()) j["killed_processes"] = killed;
  return j.dump(2) + "\n";
}

}  // namespace alphred::app

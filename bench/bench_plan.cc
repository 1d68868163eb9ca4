#include "bench/bench_plan.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <time.h>

#include "bench/bench_perception.h"
#include "core/config_error.h"
#include "core/order_stats.h"
#include "bench/perception_bench.h"
#include "plan/footstep_nlp.h"
#include "plan/gait_problem.h"
#include "plan/zmp_qp.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred::app {
namespace {

using plan::ComPlan;
using plan::PlanProblem;
using plan::PlanResult;
using plan::PlanStatus;

using Stat = OrderStats;
Stat Stats(const std::vector<double>& v) { return OrderStatsOf(v); }

struct Recorded {
  PlanProblem problem;
  ComPlan previous_in_frame;   // the warm start (empty for the first plan)
  bool has_previous = false;
};

// The synthetic problems' robot: the default one, loaded once.
const RobotModel& DefaultRobot() {
  static const RobotModel robot = LoadRobotModel(std::string(ALPHRED_SOURCE_DIR) + "/robots/alphred2");
  return robot;
}

plan::GaitPlanSpec GaitSpec(GaitType gait, double stance_s, double swing_s, double vx_mps) {
  plan::GaitPlanSpec s;
  s.gait = gait;
  s.roles = DefaultRobot().roles;
  s.stance_s = stance_s;
  s.swing_s = swing_s;
  s.steps_per_foot = 2;
  s.v_cmd_P_mps = Vec2(vx_mps, 0.0);
  s.v_nominal_P_m = plan::NominalOffsets(DefaultRobot().mode_pose(ModePoseId::kDynamic));
  for (int j = 0; j < kNumLimbs; ++j) s.p0_P_m[j] << s.v_nominal_P_m[j], 0.0;
  return s;
}

// Plans the stitched sequence with the NLP (warm-started, as the robot would).
bool Record(int plans, std::vector<std::unique_ptr<Recorded>>* out) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> alpha(0.0, 0.9);
  plan::FootstepNlpPlanner nlp;
  plan::GaitPlanSpec spec = GaitSpec(GaitType::kTrot, 0.25, 0.25, 0.3);
  ComPlan current;
  for (int i = 0; i < plans; ++i) {
    auto rec = std::make_unique<Recorded>();
    if (i > 0) {
      plan::GaitPlanSpec next;
      plan::NextGaitSpec(spec, current, &next, &rec->previous_in_frame);
      spec = next;
      rec->has_previous = true;
    }
    rec->problem = plan::MakeGaitPlanProblem(spec);
    for (plan::FootSchedule& f : rec->problem.feet) f.steps[0].alpha = alpha(rng);
    const PlanResult r = nlp.Solve(rec->problem, rec->has_previous ? &rec->previous_in_frame : nullptr, &current);
    if (r.status != PlanStatus::kSolved) {
      std::fprintf(stderr, "bench plan: recording failed at plan %d (%s)\n", i, plan::ToString(r.status));
      return false;
    }
    out->push_back(std::move(rec));
  }
  return true;
}

// This thread's CPU time: on the shared 2-core machine the wall clock also counts the other
// jobs' share of the cores.
double ThreadCpuUs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e6 + t.tv_nsec * 1e-3;
}

// Pace plans with 0.05 s four-foot transitions (D 3.3.2) at 0 .. 0.3 m/s: the loads are
// bounded on every segment, so the QP's interior-point iterations run (the trot's
// unconstrained minimizer is feasible).
std::vector<std::unique_ptr<Recorded>> PaceProblems(int count) {
  std::vector<std::unique_ptr<Recorded>> out;
  for (int i = 0; i < count; ++i) {
    auto rec = std::make_unique<Recorded>();
    rec->problem = plan::MakeGaitPlanProblem(GaitSpec(GaitType::kPace, 0.25, 0.15, 0.3 * i / std::max(count - 1, 1)));
    out.push_back(std::move(rec));
  }
  return out;
}

// The problems the planning loop solved in a closed-loop run of a scenario (footholds moved
// by the vision adjuster on the camera's map, warm starts as stitched), as the robot met them.
bool RecordFromScenario(const std::string& path, std::vector<std::unique_ptr<Recorded>>* out) {
  std::vector<RecordedPlanProblem> sink;
  try {
    Simulation sim(LoadScenario(path));
    if (!sim.RecordPlanProblems(&sink)) {
      std::fprintf(stderr, "bench plan: %s has no planner\n", path.c_str());
      return false;
    }
    while (!sim.Done()) sim.Tick();
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return false;
  }
  for (const RecordedPlanProblem& p : sink) {
    auto rec = std::make_unique<Recorded>();
    rec->problem = p.problem;
    rec->previous_in_frame = p.warm;
    rec->has_previous = p.has_warm;
    out->push_back(std::move(rec));
  }
  return !out->empty();
}

struct CaseTimes {
  std::vector<double> solve_us, cpu_us, iterations;
  int failures = 0;
};

// One row of the case table: its parameters (JSON keys) and how it solves one recorded plan.
struct PlanBenchCase {
  std::string name;      // "zmp_qp", "nlp", ...
  std::string gait;      // of the replayed problems
  const std::vector<std::unique_ptr<Recorded>>* problems;
  std::string solver;    // what runs it
  std::string start;     // cold | warm | -
  std::function<PlanResult(const Recorded&, ComPlan*)> solve;
};

Json Stats(const perception::TimingStats& t) {
  return {{"median", t.median_us}, {"p99", t.p99_us}};
}

// The elevation-map update and the footstep adjustment on recorded depth frames: the vision
// half of a plan's compute time (D 3.4.2).
int BenchVision(const BenchPlanOptions& o, Json* cases) {
  PerceptionRecording rec;
  try {
    rec = RecordPerception(o.perception_scenario);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "alphred bench plan: %s\n", e.what());
    return 2;
  }
  const perception::PerceptionBenchResult r =
      perception::RunPerceptionBench(rec.inputs, rec.map_config, rec.adjuster_config, o.repeats);
  const perception::ElevationMapConfig& m = rec.map_config;
  if (!o.quiet) {
    std::printf("  vision: %zu depth frames (%d x %d) recorded from %s, every case x%d; map %d x %d cells of %.0f mm\n",
                rec.inputs.size(), rec.width_px, rec.height_px, o.perception_scenario.c_str(), o.repeats, m.size_cells,
                m.size_cells, 1000 * m.resolution_m);
    std::printf("  %-7s %-16s %-10s %-5s | %8.0f %8.0f | %17s | %15s | %s\n", "map", "-", "1 frame", "-", r.map_update.median_us,
                r.map_update.p99_us, "-", "-", "-");
    std::printf("  %-7s %-16s %-10s %-5s | %8.0f %8.0f | %17s | %15s | %.0f %% moved, %.0f %% no safe cell, %.0f %% unseen\n", "adjust",
                "-", "8 feet", "-", r.adjust.median_us, r.adjust.p99_us, "-", "-", 100 * r.moved_fraction,
                100 * r.no_safe_fraction, 100 * r.unseen_fraction);
  }
  cases->push_back({{"case", "map_update"}, {"pixels", rec.width_px * rec.height_px}, {"cells", m.size_cells},
                    {"resolution_m", m.resolution_m}, {"samples", r.map_update.samples},
                    {"points_per_frame", r.points_per_frame}, {"update_us", Stats(r.map_update)},
                    {"total_us", Stats(r.map_update)}});
  cases->push_back({{"case", "adjust"}, {"footholds", perception::kBenchFootholds}, {"samples", r.adjust.samples},
                    {"moved_fraction", r.moved_fraction}, {"no_safe_fraction", r.no_safe_fraction},
                    {"unseen_fraction", r.unseen_fraction}, {"mean_alpha", r.mean_alpha},
                    {"adjust_us", Stats(r.adjust)}, {"total_us", Stats(r.adjust)}});
  return 0;
}

}  // namespace

int BenchPlan(const BenchPlanOptions& o, Json* cases_json) {
  // A bad --scenario is bad input: found before a quarter minute of benchmarks, not after.
  if (!o.perception_scenario.empty()) {
    try {
      LoadScenario(o.perception_scenario);
    } catch (const ConfigError& e) {
      std::fprintf(stderr, "alphred bench plan: %s\n", e.what());
      return 2;
    }
  }
  std::vector<std::unique_ptr<Recorded>> recorded;
  if (!Record(o.plans, &recorded)) return 1;
  const std::vector<std::unique_ptr<Recorded>> pace = PaceProblems(std::max(o.plans / 5, 2));
  std::vector<std::unique_ptr<Recorded>> cinder, obstacle;
  const std::string dir = std::string(ALPHRED_SOURCE_DIR) + "/scenarios/";
  if (!RecordFromScenario(dir + "zmp_cinder_block.yaml", &cinder)) return 1;
  if (!RecordFromScenario(dir + "nlp_obstacle.yaml", &obstacle)) return 1;
  plan::ZmpQpPlanner qp;
  plan::FootstepNlpPlanner nlp;
  const std::vector<PlanBenchCase> cases = {
      {"zmp_qp", "zmp_cinder_block", &cinder, "dense_ipm", "-",
       [&](const Recorded& r, ComPlan* out) { return qp.Solve(r.problem, out); }},
      {"nlp", "nlp_obstacle", &obstacle, "ipopt", "cold",
       [&](const Recorded& r, ComPlan* out) { return nlp.Solve(r.problem, nullptr, out); }},
      {"nlp", "nlp_obstacle", &obstacle, "ipopt", "warm",
       [&](const Recorded& r, ComPlan* out) {
         return nlp.Solve(r.problem, r.has_previous ? &r.previous_in_frame : nullptr, out);
       }},
      {"zmp_qp", "trot", &recorded, "dense_ipm", "-",
       [&](const Recorded& r, ComPlan* out) { return qp.Solve(r.problem, out); }},
      {"zmp_qp", "pace", &pace, "dense_ipm", "-",
       [&](const Recorded& r, ComPlan* out) { return qp.Solve(r.problem, out); }},
      {"nlp", "trot", &recorded, "ipopt", "cold",
       [&](const Recorded& r, ComPlan* out) { return nlp.Solve(r.problem, nullptr, out); }},
      {"nlp", "trot", &recorded, "ipopt", "warm",
       [&](const Recorded& r, ComPlan* out) {
         return nlp.Solve(r.problem, r.has_previous ? &r.previous_in_frame : nullptr, out);
       }},
  };
  const PlanProblem& p0 = recorded.front()->problem;
  int steps = 0;
  for (const plan::FootSchedule& f : p0.feet) steps += f.num_steps;
  if (!o.quiet) {
    std::printf("bench plan: the problems the planning loop solved in closed-loop runs of\n"
                "  scenarios/zmp_cinder_block.yaml (%d, ZMP QP) and scenarios/nlp_obstacle.yaml (%d, NLP,\n"
                "  vision-adjusted footholds, stitched warm starts); and %d synthetic stitched plans of a\n"
                "  0.3 m/s trot (0.25/0.25 s), %d steps each, %.2f s horizon; %d pace plans (0.25/0.15 s,\n"
                "  0 .. 0.3 m/s) for the QP; every case x%d\n",
                static_cast<int>(cinder.size()), static_cast<int>(obstacle.size()), o.plans, steps, p0.duration_s,
                static_cast<int>(pace.size()), o.repeats);
    std::printf("  %-7s %-16s %-10s %-5s | %17s | %17s | %15s | %s\n", "case", "gait", "solver", "start", "solve_us med/p99",
                "cpu_us med/p99", "iters med/p99", "failures");
  }
  auto result = std::make_unique<ComPlan>();
  for (const PlanBenchCase& c : cases) {
    CaseTimes t;
    for (int rep = 0; rep < o.repeats; ++rep) {
      const auto& problems = *c.problems;
      for (std::size_t i = 0; i < problems.size(); ++i) {
        if (c.start == "warm" && !problems[i]->has_previous) continue;
        const double c0 = ThreadCpuUs();
        const auto t0 = std::chrono::steady_clock::now();
        const PlanResult r = c.solve(*problems[i], result.get());
        const auto t1 = std::chrono::steady_clock::now();
        t.cpu_us.push_back(ThreadCpuUs() - c0);
        t.solve_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
        t.iterations.push_back(r.iterations);
        t.failures += r.status != PlanStatus::kSolved;
      }
    }
    const Stat ss = Stats(t.solve_us), sc = Stats(t.cpu_us), si = Stats(t.iterations);
    if (!o.quiet) {
      std::printf("  %-7s %-16s %-10s %-5s | %8.0f %8.0f | %8.0f %8.0f | %7.0f %7.0f | %d\n", c.name.c_str(),
                  c.gait.c_str(), c.solver.c_str(), c.start.c_str(), ss.median, ss.p99, sc.median, sc.p99, si.median, si.p99,
                  t.failures);
    }
    const PlanProblem& pc = c.problems->front()->problem;
    int case_steps = 0;
    for (const plan::FootSchedule& f : pc.feet) case_steps += f.num_steps;
    cases_json->push_back({{"case", c.name},
                           {"gait", c.gait},
                           {"solver", c.solver},
                           {"start", c.start},
                           {"steps", case_steps},
                           {"horizon_s", pc.duration_s},
                           {"samples", t.solve_us.size()},
                           {"solve_us", {{"median", ss.median}, {"p99", ss.p99}}},
                           {"total_us", {{"median", ss.median}, {"p99", ss.p99}}},
                           {"cpu_us", {{"median", sc.median}, {"p99", sc.p99}}},
                           {"iterations", {{"median", si.median}, {"p99", si.p99}}},
                           {"failures", t.failures}});
  }
  return o.perception_scenario.empty() ? 0 : BenchVision(o, cases_json);
}

}  // namespace alphred::app

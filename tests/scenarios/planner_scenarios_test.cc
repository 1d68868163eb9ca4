// The trajectory planner in the loop (issue 6: planner zmp_qp | nlp, stitching, safe stop):
// the acceptance scenarios under scenarios/ run in-process, checked against the terrain the
// scenario file gives (not against what the planner believed).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "plan/com_plan.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"
#include "testing/ipopt.h"

namespace alphred {
namespace {

std::string ScenarioPath(const std::string& name) {
  return std::string(ALPHRED_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

std::unique_ptr<Simulation> RunSim(const Scenario& s) {
  auto sim = std::make_unique<Simulation>(s);
  while (!sim->Done()) sim->Tick();
  return sim;
}

// One line per plan, for failure messages.
std::string DescribePlans(const Simulation& sim) {
  std::string out;
  char buf[256];
  for (const PlanRecord& r : sim.plan_records()) {
    std::snprintf(buf, sizeof(buf), "  plan %d: request %.3f ready %.3f start %.3f %s, %d iterations, %.1f ms\n",
                  r.index, r.t_request_s, r.t_ready_s, r.t_start_s, r.status, r.iterations, r.solve_ms);
    out += buf;
  }
  return out;
}

}  // namespace
}  // namespace alphred

namespace alphred {
namespace {

// x-y distance from p to the perimeter of a box's top face (inside or outside it).
double DistanceToTopEdge(const sim::TerrainItem& box, const Vec2& p) {
  const double x0 = box.pos_W_m[0] - 0.5 * box.size_m[0], x1 = box.pos_W_m[0] + 0.5 * box.size_m[0];
  const double y0 = box.pos_W_m[1] - 0.5 * box.size_m[1], y1 = box.pos_W_m[1] + 0.5 * box.size_m[1];
  const bool inside = p.x() > x0 && p.x() < x1 && p.y() > y0 && p.y() < y1;
  if (inside) return std::min({p.x() - x0, x1 - p.x(), p.y() - y0, y1 - p.y()});
  const double dx = std::max({x0 - p.x(), 0.0, p.x() - x1});
  const double dy = std::max({y0 - p.y(), 0.0, p.y() - y1});
  return std::hypot(dx, dy);
}

int UsedPlans(const Simulation& sim) {
  int n = 0;
  for (const PlanRecord& r : sim.plan_records()) n += r.used ? 1 : 0;
  return n;
}

// D 3.5: trot 1 m on flat ground, then onto and over a 0.04 m obstacle on the NLP with vision.
TEST(PlannerScenarios, NlpObstacleStitchesPlansWithNoFootOnAnEdge) {
  ALPHRED_SKIP_WITHOUT_IPOPT();
  const auto sim = RunSim(LoadScenario(ScenarioPath("nlp_obstacle")));
  const RunMetrics m = sim->metrics();
  EXPECT_FALSE(m.fell) << m.fall_reason << " at " << m.fall_time_s;
  EXPECT_NEAR(m.sim_time_s, sim->scenario().duration_s, 1e-6);
  const PlanningLoop& planning = *sim->planning();
  EXPECT_EQ(planning.stats().plans_failed, 0) << DescribePlans(*sim);
  EXPECT_EQ(planning.stats().plans_late, 0);
  EXPECT_EQ(planning.stats().safe_stops, 0);
  // At least 8 plans stitched: every used plan after the first starts at t_s1 of the one before.
  const std::vector<PlanRecord>& rec = sim->plan_records();
  int stitched = 0;
  for (std::size_t k = 1; k < rec.size(); ++k) {
    if (!rec[k].used || !rec[k - 1].used) continue;
    EXPECT_NEAR(rec[k].t_start_s, rec[k - 1].t_start_s + rec[k - 1].plan.FirstStepsDone_s(), 1e-6);
    EXPECT_LE(rec[k].t_ready_s, rec[k].t_start_s + 1e-9);
    ++stitched;
  }
  EXPECT_GE(stitched, 8) << DescribePlans(*sim);
  EXPECT_GE(UsedPlans(*sim), 9);

  // Every stance foot (ground-truth contact force above 20 N), at every log row, farther than
  // the foot radius from every edge of the terrain boxes, and the robot over the obstacle.
  const LogBuffer& log = sim->log();
  const double r_foot = sim->params().foot_radius_m;
  int stance_samples = 0, on_box = 0;
  double closest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kNumLimbs; ++i) {
    const std::string limb = "limb" + std::to_string(i + 1);
    const int cx = log.Column("foot_x_" + limb + "_m"), cy = log.Column("foot_y_" + limb + "_m");
    const int cf = log.Column("fz_" + limb + "_n");
    for (std::size_t k = 0; k < log.rows(); ++k) {
      if (log.value(k, cf) < 20.0) continue;
      ++stance_samples;
      const Vec2 p(log.value(k, cx), log.value(k, cy));
      for (const sim::TerrainItem& t : sim->scenario().terrain) {
        if (t.type != sim::TerrainType::kBox) continue;
        const double d = DistanceToTopEdge(t, p);
        closest = std::min(closest, d);
        EXPECT_GT(d, r_foot) << "limb " << i + 1 << " at t = " << log.value(k, log.Column("t_s")) << " s, ("
                             << p.x() << ", " << p.y() << ")";
        const bool inside = std::abs(p.x() - t.pos_W_m[0]) < 0.5 * t.size_m[0] &&
                            std::abs(p.y() - t.pos_W_m[1]) < 0.5 * t.size_m[1];
        on_box += inside ? 1 : 0;
      }
    }
  }
  EXPECT_GT(stance_samples, 1000);
  EXPECT_GT(on_box, 100);   // the feet did stand on the obstacle
  std::printf("closest stance foot to an obstacle edge: %.3f m (foot radius %.3f m)\n", closest, r_foot);
  const sim::TerrainItem& box = sim->scenario().terrain.front();
  const double x_end = log.value(log.rows() - 1, log.Column("base_x_m"));
  EXPECT_GT(x_end - 0.45, box.pos_W_m[0] + 0.5 * box.size_m[0]);   // rear feet past the far edge
}

// D 3.3.1: up onto and over a 0.14 m block, footholds from the vision adjuster.
TEST(PlannerScenarios, ZmpCinderBlockUpOntoAndOver) {
  const auto sim = RunSim(LoadScenario(ScenarioPath("zmp_cinder_block")));
  const RunMetrics m = sim->metrics();
  EXPECT_FALSE(m.fell) << m.fall_reason << " at " << m.fall_time_s;
  EXPECT_NEAR(m.sim_time_s, sim->scenario().duration_s, 1e-6);
  EXPECT_EQ(sim->planning()->stats().plans_failed, 0) << DescribePlans(*sim);
  const LogBuffer& log = sim->log();
  const sim::TerrainItem& block = sim->scenario().terrain.front();
  ASSERT_NEAR(block.size_m[2], 0.14, 1e-12);
  const double top = block.pos_W_m[2] + 0.5 * block.size_m[2];
  // On top: all four feet on the block at once (ground-truth foot centres at top + radius).
  const double r_foot = sim->params().foot_radius_m;
  bool all_on_top = false;
  for (std::size_t k = 0; k < log.rows() && !all_on_top; ++k) {
    bool all = true;
    for (int i = 0; i < kNumLimbs; ++i) {
      const std::string limb = "limb" + std::to_string(i + 1);
      all = all && std::abs(log.value(k, log.Column("foot_z_" + limb + "_m")) - (top + r_foot)) < 0.01 &&
            log.value(k, log.Column("fz_" + limb + "_n")) > 20.0;
    }
    all_on_top = all;
  }
  EXPECT_TRUE(all_on_top);
  // Over: the rear feet (0.38 m behind the body) past the block's far edge, back on the floor.
  const std::size_t last = log.rows() - 1;
  EXPECT_GT(log.value(last, log.Column("base_x_m")) - 0.45, block.pos_W_m[0] + 0.5 * block.size_m[0]);
  EXPECT_NEAR(log.value(last, log.Column("base_z_m")), 0.4, 0.03);
  // The adjuster moved footholds (the block's edges) rather than the plan being hand-placed.
  int moved = 0;
  for (const PlanRecord& r : sim->plan_records())
    for (int f = 0; f < kNumLimbs; ++f)
      for (int i = 0; i < 2; ++i) moved += (r.adjusted_W_m[f][i] - r.nominal_W_m[f][i]).head<2>().norm() > 0.01 ? 1 : 0;
  EXPECT_GT(moved, 0);
}

// Not tuned to one noise draw: both acceptance scenarios hold on the EKF for other seeds
// (sensor noise, IMU biases, depth noise) too, and on the UKF. A sweep over more seeds is in
// docs/planning.md ("Robustness").
TEST(PlannerScenarios, BothHoldOnOtherSeedsAndTheUkf) {
  ALPHRED_SKIP_WITHOUT_IPOPT();
  struct Case { const char* name; std::uint32_t seed; EstimatorKind estimator; };
  for (const Case& c : {Case{"nlp_obstacle", 2, EstimatorKind::kEkf}, Case{"nlp_obstacle", 3, EstimatorKind::kEkf},
                        Case{"nlp_obstacle", 4, EstimatorKind::kUkf}, Case{"zmp_cinder_block", 2, EstimatorKind::kEkf},
                        Case{"zmp_cinder_block", 3, EstimatorKind::kEkf}, Case{"zmp_cinder_block", 4, EstimatorKind::kUkf}}) {
    Scenario s = LoadScenario(ScenarioPath(c.name));
    s.seed = c.seed;
    s.estimator = c.estimator;
    const auto sim = RunSim(s);
    const RunMetrics m = sim->metrics();
    EXPECT_FALSE(m.fell) << c.name << " seed " << c.seed << " " << ToString(c.estimator) << ": " << m.fall_reason
                         << " at " << m.fall_time_s;
    std::printf("%s seed %u %s: no fall %d, max |roll| %.3f rad, plans %d, failed %d\n", c.name, c.seed,
                ToString(c.estimator), !m.fell, m.max_abs_roll_rad, sim->planning()->stats().plans,
                sim->planning()->stats().plans_failed);
  }
}

// A yaw-rate command turns each stitched plan's frame by the yaw it asks for over the plan's
// t_s1: both planners turn the trot (0.3 m/s, 0.3 rad/s) through half a circle, plan by
// plan, the heading one plan (0.18 rad) behind the command at most, plus the tracking lag.
TEST(PlannerScenarios, PlansTurnWithTheYawRateCommand) {
  ALPHRED_SKIP_WITHOUT_IPOPT();
  for (PlannerKind planner : {PlannerKind::kNlp, PlannerKind::kZmpQp}) {
    Scenario s = LoadScenario(ScenarioPath("nlp_obstacle"));
    s.terrain.clear();
    s.camera.enabled = false;
    s.planner = planner;
    s.duration_s = 12.0;
    Command walk;
    walk.t_s = 0.8;
    walk.vx_mps = 0.3;
    walk.yaw_rate_radps = 0.3;
    s.commands = {Command{}, walk};
    const auto sim = RunSim(s);
    const RunMetrics m = sim->metrics();
    EXPECT_FALSE(m.fell) << ToString(planner) << ": " << m.fall_reason << " at " << m.fall_time_s;
    EXPECT_EQ(sim->planning()->stats().plans_failed, 0) << DescribePlans(*sim);
    const LogBuffer& log = sim->log();
    const double yaw = log.value(log.rows() - 1, log.Column("yaw_rad"));
    const double commanded = 0.3 * (s.duration_s - 0.8);   // 3.36 rad
    std::printf("%s: yaw %.2f rad after %.2f rad commanded, yaw-rate RMSE %.3f rad/s\n", ToString(planner), yaw,
                commanded, m.yaw_rate_tracking_rmse_radps);
    EXPECT_LT(std::abs(std::remainder(yaw - commanded, 2 * std::numbers::pi)), 0.45) << ToString(planner);
    EXPECT_LT(m.yaw_rate_tracking_rmse_radps, 0.2) << ToString(planner);
  }
}

// The default compute-time accounting (a fixed latency per plan) keeps runs deterministic:
// the same scenario twice gives the same log and the same plans, bit for bit, NLP included.
TEST(PlannerScenarios, NlpRunsAreBitIdentical) {
  ALPHRED_SKIP_WITHOUT_IPOPT();
  Scenario s = LoadScenario(ScenarioPath("nlp_obstacle"));
  s.duration_s = 3.0;
  const auto a = RunSim(s);
  const auto b = RunSim(s);
  ASSERT_EQ(a->log().rows(), b->log().rows());
  std::size_t differing = 0;
  for (std::size_t k = 0; k < a->log().rows(); ++k)
    for (std::size_t c = 0; c < a->log().columns(); ++c)
      differing += a->log().value(k, c) == b->log().value(k, c) ? 0 : 1;
  EXPECT_EQ(differing, 0u);
  ASSERT_EQ(a->plan_records().size(), b->plan_records().size());
  ASSERT_GE(a->plan_records().size(), 4u);
  for (std::size_t i = 0; i < a->plan_records().size(); ++i) {
    const PlanRecord &ra = a->plan_records()[i], &rb = b->plan_records()[i];
    EXPECT_EQ(ra.t_ready_s, rb.t_ready_s);
    EXPECT_EQ(ra.iterations, rb.iterations);
    for (int f = 0; f < kNumLimbs; ++f)
      for (int j = 0; j < ra.plan.feet[f].num_steps; ++j)
        EXPECT_EQ(ra.plan.feet[f].steps[j].p_P_m, rb.plan.feet[f].steps[j].p_P_m);
  }
}

// A planner slower than the gait (fixed latency 0.7 s > t_s1 = 0.6 s): every stitched plan is
// late, is not used, and the robot executes the current plan's safe stop each time.
TEST(PlannerScenarios, LatePlansAreNotUsedAndEndInTheSafeStop) {
  Scenario s = LoadScenario(ScenarioPath("zmp_cinder_block"));
  s.terrain.clear();
  s.camera.enabled = false;
  s.duration_s = 5.0;
  s.planning.latency_s = 0.7;
  const auto sim = RunSim(s);
  const RunMetrics m = sim->metrics();
  EXPECT_FALSE(m.fell) << m.fall_reason << " at " << m.fall_time_s;
  const PlanningStats& st = sim->planning()->stats();
  EXPECT_EQ(st.plans_failed, 0) << DescribePlans(*sim);
  EXPECT_GE(st.plans_late, 2);
  EXPECT_EQ(st.safe_stops, st.plans_late);
  for (const PlanRecord& r : sim->plan_records()) {
    EXPECT_NEAR(r.t_ready_s - r.t_request_s, 0.7, 1e-12);
    EXPECT_EQ(r.used, r.t_ready_s <= r.t_start_s + 1e-9) << r.index;
  }
}

// timing: measured counts each plan's wall time (adjustment + solve) as its compute time.
TEST(PlannerScenarios, MeasuredTimingCountsTheWallTime) {
  Scenario s = LoadScenario(ScenarioPath("zmp_cinder_block"));
  s.duration_s = 2.0;
  s.planning.timing = PlanTiming::kMeasured;
  const auto sim = RunSim(s);
  ASSERT_GE(sim->plan_records().size(), 3u);
  for (const PlanRecord& r : sim->plan_records())
    EXPECT_NEAR(r.t_ready_s - r.t_request_s, 1e-3 * r.solve_ms, 1e-12) << r.index;
  EXPECT_FALSE(sim->metrics().fell);
}

// The NLP fails mid-walk (planning.fail_plan): the robot executes the current plan's safe stop,
// comes to rest at that plan's final rest point on its nominal path, and stands.
TEST(PlannerScenarios, NlpFailureMidWalkEndsInTheSafeStop) {
  ALPHRED_SKIP_WITHOUT_IPOPT();
  Scenario s = LoadScenario(ScenarioPath("nlp_obstacle"));
  s.terrain.clear();
  s.camera.enabled = false;
  s.duration_s = 6.0;
  s.planning.fail_plan = 4;
  s.planning.restart_after_stop = false;
  const auto sim = RunSim(s);
  const RunMetrics m = sim->metrics();
  EXPECT_FALSE(m.fell) << m.fall_reason << " at " << m.fall_time_s;
  EXPECT_NEAR(m.sim_time_s, s.duration_s, 1e-6);
  const PlanningStats& st = sim->planning()->stats();
  EXPECT_EQ(st.plans, 5) << DescribePlans(*sim);
  EXPECT_EQ(st.plans_failed, 1);
  EXPECT_EQ(st.safe_stops, 1);
  const std::vector<PlanRecord>& rec = sim->plan_records();
  ASSERT_EQ(rec.size(), 5u);
  EXPECT_FALSE(rec[4].used);
  const PlanRecord& last = rec[3];
  ASSERT_TRUE(last.used);
  // Its final state: at rest on its nominal path, in the world.
  const plan::PlanSample end = last.plan.Sample(last.plan.duration_s);
  EXPECT_LT(end.v_PC_mps.head<2>().norm(), 1e-6);
  const double c = std::cos(last.yaw_W_rad), sn = std::sin(last.yaw_W_rad);
  const Vec2 rest_W = last.origin_W_m.head<2>() +
                      Vec2(c * end.p_PC_m.x() - sn * end.p_PC_m.y(), sn * end.p_PC_m.x() + c * end.p_PC_m.y());
  const double t_rest = last.t_start_s + last.plan.duration_s;
  ASSERT_LT(t_rest + 1.0, s.duration_s);
  const LogBuffer& log = sim->log();
  const int ct = log.Column("t_s"), cx = log.Column("base_x_m"), cy = log.Column("base_y_m");
  const int cvx = log.Column("vx_W_mps"), cvy = log.Column("vy_W_mps");
  double walking_speed = 0.0, max_speed_after = 0.0;
  for (std::size_t k = 0; k < log.rows(); ++k) {
    const double t = log.value(k, ct), v = std::hypot(log.value(k, cvx), log.value(k, cvy));
    if (t > 1.5 && t < rec[4].t_request_s) walking_speed = std::max(walking_speed, v);
    if (t > t_rest + 0.5) max_speed_after = std::max(max_speed_after, v);
  }
  EXPECT_GT(walking_speed, 0.3);        // it was walking when the plan failed
  EXPECT_LT(max_speed_after, 0.05);     // and stands still after the safe stop
  const std::size_t end_row = log.rows() - 1;
  EXPECT_LT(std::hypot(log.value(end_row, cx) - rest_W.x(), log.value(end_row, cy) - rest_W.y()), 0.05);
  for (int i = 0; i < kNumLimbs; ++i)
    EXPECT_GT(log.value(end_row, log.Column("fz_limb" + std::to_string(i + 1) + "_n")), 20.0) << "limb " << i + 1;
}

}  // namespace
}  // namespace alphred

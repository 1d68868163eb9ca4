// The trajectory planner in the loop (issue 6: planner zmp_qp | nlp, stitching, safe stop):
// the acceptance scenarios under scenarios/ run in-process, checked against the terrain the
// scenario file gives (not against what the planner believed).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred {
namespace {

[[maybe_unused]] std::string ScenarioPath(const std::string& name) {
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

TEST(PlannerDebug, DumpScenario) {
  const char* path = std::getenv("PLANNER_DEBUG_SCENARIO");
  if (path == nullptr) GTEST_SKIP() << "set PLANNER_DEBUG_SCENARIO to a scenario file";
  const auto sim = RunSim(LoadScenario(path));
  const RunMetrics m = sim->metrics();
  std::printf("%s", DescribePlans(*sim).c_str());
  for (const PlanRecord& r : sim->plan_records()) {
    std::printf("plan %d dur %.2f:", r.index, r.plan.duration_s);
    for (int f = 0; f < kNumLimbs; ++f)
      for (int i = 0; i < r.plan.feet[f].num_steps; ++i)
        std::printf(" %d/%d td %.2f p (%.3f %.3f %.3f) tgt (%.3f %.3f) a %.2f;", f, i, r.plan.feet[f].steps[i].touchdown_s,
                    r.plan.feet[f].steps[i].p_P_m.x(), r.plan.feet[f].steps[i].p_P_m.y(), r.plan.feet[f].steps[i].p_P_m.z(),
                    r.plan.targets[f].steps[i].p_P_m.x(), r.plan.targets[f].steps[i].p_P_m.y(), r.alpha[f][std::min(i, 1)]);
    std::printf("\n");
  }
  std::printf("fell %d at %.3f %s\n", m.fell, m.fall_time_s, m.fall_reason);
}

}  // namespace
}  // namespace alphred

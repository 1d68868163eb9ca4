// The planning loop's configuration, the scenario's `planner:` and `planning:` keys
// (docs/planning.md "Planning loop"), with their reader.
#pragma once

#include "core/yaml_reader.h"

namespace alphred {

// straight_line: no trajectory planner (the controllers follow the command); zmp_qp: the
// ZMP CoM QP (D 3.2); nlp: the CoM + footstep NLP (D 3.4, needs IPOPT).
enum class PlannerKind { kStraightLine, kZmpQp, kNlp };
enum class PlanTiming { kFixed, kMeasured };   // planning: timing
const char* ToString(PlannerKind p);   // straight_line, zmp_qp, nlp
const char* ToString(PlanTiming t);    // fixed, measured

// How the planning loop's compute time is accounted for in simulated time, and its test hooks.
struct PlanningConfig {
  // fixed: every plan is ready latency_s after its request (deterministic, the default);
  // measured: after the wall time its footstep adjustment and solve took (machine dependent).
  PlanTiming timing = PlanTiming::kFixed;
  double latency_s = 0.05;   // D 3.5 measured ~0.3 s in Python; ours solves in ~20 ms
  // Test hook: the plan with this index (0, 1, ...) reports a solver failure. -1: none.
  int fail_plan = -1;
  // After a safe stop, plan again from rest (at the next gait-period boundary).
  bool restart_after_stop = true;
};

// `planning:` by key: latency_s in [0, 10] s, fail_plan >= -1.
PlanningConfig ReadPlanningConfig(const YamlMap& m);

}  // namespace alphred

#include "planner/planning_config.h"

#include <string>

#include "core/check.h"
#include "core/yaml_values.h"

namespace alphred {

const char* ToString(PlannerKind p) {
  switch (p) {
    case PlannerKind::kStraightLine: return "straight_line";
    case PlannerKind::kZmpQp: return "zmp_qp";
    case PlannerKind::kNlp: return "nlp";
  }
  FailCheck("valid PlannerKind", __FILE__, __LINE__, std::to_string(static_cast<int>(p)));
}

const char* ToString(PlanTiming t) {
  switch (t) {
    case PlanTiming::kFixed: return "fixed";
    case PlanTiming::kMeasured: return "measured";
  }
  FailCheck("valid PlanTiming", __FILE__, __LINE__, std::to_string(static_cast<int>(t)));
}

PlanningConfig ReadPlanningConfig(const YamlMap& m) {
  PlanningConfig c;
  c.timing = yaml::Enum(m, "timing", {PlanTiming::kFixed, PlanTiming::kMeasured}, c.timing,
                        [](PlanTiming t) { return ToString(t); });
  c.latency_s = yaml::NonNegative(m, "latency_s", c.latency_s, 10.0);
  c.fail_plan = m.Int("fail_plan", c.fail_plan);
  if (c.fail_plan < -1) m.Fail("fail_plan", "must be -1 (none) or a plan index >= 0");
  c.restart_after_stop = m.Bool("restart_after_stop", c.restart_after_stop);
  m.Finish();
  return c;
}

}  // namespace alphred

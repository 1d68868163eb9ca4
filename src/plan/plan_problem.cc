#include "plan/plan_problem.h"

#include <cmath>
#include <string>

#include "core/config_error.h"

namespace alphred::plan {
namespace {

[[noreturn]] void Bad(const std::string& key, const std::string& problem) {
  throw ConfigError("plan", key, problem);
}

void Finite(const std::string& key, double v) {
  if (!std::isfinite(v)) Bad(key, "must be finite");
}

template <class V>
void FiniteVec(const std::string& key, const V& v) {
  if (!v.allFinite()) Bad(key, "must be finite");
}

}  // namespace

void ValidatePlanProblem(const PlanProblem& pb) {
  if (!(pb.duration_s > 0.0) || !std::isfinite(pb.duration_s)) Bad("duration_s", "must be > 0");
  if (!(pb.segment_s > 0.0) || !std::isfinite(pb.segment_s)) Bad("segment_s", "must be > 0");
  FiniteVec("r0_P_m", pb.r0_P_m);
  FiniteVec("v0_P_mps", pb.v0_P_mps);
  FiniteVec("rf_P_m", pb.rf_P_m);
  FiniteVec("vf_P_mps", pb.vf_P_mps);
  Finite("z0_P_m", pb.z0_P_m);
  if (!(pb.com_height_m > 0.0)) Bad("com_height_m", "must be > 0");
  if (!(pb.kinematic_half_box_m.array() > 0.0).all() || !pb.kinematic_half_box_m.allFinite())
    Bad("kinematic_half_box_m", "both half sizes must be > 0");
  if (!(pb.weights.theta_a >= 0.0) || !std::isfinite(pb.weights.theta_a)) Bad("weights.theta_a", "must be >= 0");
  if (!(pb.weights.theta_l > 0.0) || !std::isfinite(pb.weights.theta_l))
    Bad("weights.theta_l", "must be > 0 (it makes the problem strictly convex)");
  if (!(pb.weights.theta_p >= 0.0) || !std::isfinite(pb.weights.theta_p)) Bad("weights.theta_p", "must be >= 0");
  for (int j = 0; j < kNumLimbs; ++j) {
    const std::string foot = "feet[" + std::to_string(j) + "]";
    const FootSchedule& f = pb.feet[j];
    FiniteVec(foot + ".p0_P_m", f.p0_P_m);
    FiniteVec("v_nominal_P_m[" + std::to_string(j) + "]", pb.v_nominal_P_m[j]);
    if (f.num_steps < 0 || f.num_steps > kMaxStepsPerFoot)
      Bad(foot + ".num_steps", "must be in [0, " + std::to_string(kMaxStepsPerFoot) + "]");
    double prev_touchdown = -1e300;
    for (int i = 0; i < f.num_steps; ++i) {
      const PlannedStep& s = f.steps[i];
      const std::string step = foot + ".steps[" + std::to_string(i) + "]";
      Finite(step + ".liftoff_s", s.liftoff_s);
      Finite(step + ".touchdown_s", s.touchdown_s);
      FiniteVec(step + ".p_P_m", s.p_P_m);
      if (!(s.touchdown_s > s.liftoff_s)) Bad(step + ".touchdown_s", "must be after the liftoff");
      if (i > 0 && !(s.liftoff_s > prev_touchdown))
        Bad(step + ".liftoff_s", "must be after the previous step's touchdown");
      if (i > 0 && s.liftoff_s <= 0.0) Bad(step + ".liftoff_s", "only the first step may start before t = 0");
      if (!(s.alpha >= 0.0 && s.alpha <= 1.0)) Bad(step + ".alpha", "must be in [0, 1]");
      prev_touchdown = s.touchdown_s;
    }
  }
}

double FootholdWeight(double theta_p, double alpha) {
  return theta_p * 10.0 * (std::exp(1.5 * alpha) - 1.0) / (std::exp(1.5) - 1.0);
}

}  // namespace alphred::plan

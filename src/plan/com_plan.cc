#include "plan/com_plan.h"

#include <algorithm>

namespace alphred::plan {

int ComPlan::SegmentAt(double t) const {
  if (num_segments == 0) return 0;
  int lo = 0, hi = num_segments - 1;
  while (lo < hi) {
    const int mid = (lo + hi + 1) / 2;
    if (segments[mid].t0_s <= t) lo = mid; else hi = mid - 1;
  }
  return lo;
}

PlanSample ComPlan::Sample(double t) const {
  PlanSample out;
  if (num_segments == 0) return out;
  const bool after_end = t > duration_s;
  const double tc = std::clamp(t, 0.0, duration_s);
  const int k = SegmentAt(tc);
  const ComPlanSegment& s = segments[k];
  const double tau = tc - s.t0_s;
  const Basis b = BasisAt(tau), bd = BasisRateAt(tau), bdd = BasisAccelAt(tau);
  out.segment = k;
  out.p_PC_m.head<2>() = s.a * b;
  if (!after_end) {
    out.v_PC_mps.head<2>() = s.a * bd;
    out.a_PC_mps2.head<2>() = s.a * bdd;
  }
  const HeightSample hs = HeightAt(knots.data(), num_knots, tc);
  out.p_PC_m.z() = hs.z_m;
  if (!after_end) {
    out.v_PC_mps.z() = hs.zd_mps;
    out.a_PC_mps2.z() = hs.zdd_mps2;
  }
  out.lambda = s.lambda;
  Vec2 cop = Vec2::Zero();
  for (int j = 0; j < kNumLimbs; ++j) {
    if (s.lambda[j] != 0.0) cop += s.lambda[j] * feet[j].Foothold(s.foothold[j]).head<2>();
  }
  out.p_P_cop_m << cop, s.z_cop_m;
  return out;
}

double ComPlan::FirstStepsDone_s() const {
  double t = 0.0;
  for (const FootSchedule& f : feet) {
    if (f.num_steps > 0) t = std::max(t, f.steps[0].touchdown_s);
  }
  return t;
}

void InitPlanFromTimeline(const PlanProblem& pb, const SupportTimeline& tl, ComPlan* plan) {
  plan->duration_s = pb.duration_s;
  plan->num_segments = tl.num_segments;
  for (int k = 0; k < tl.num_segments; ++k) {
    const Segment& s = tl.segments[k];
    ComPlanSegment& p = plan->segments[k];
    p.t0_s = s.t0_s;
    p.duration_s = s.duration_s;
    p.contact = s.contact;
    p.foothold = s.foothold;
    p.z_cop_m = s.z_cop_m;
    p.a.setZero();
    p.lambda.setZero();
  }
  plan->num_knots = tl.num_knots;
  plan->knots = tl.knots;
  plan->feet = pb.feet;
  plan->targets = pb.feet;
}

double PlanObjective(const PlanProblem& pb, const SupportTimeline& tl, const ComPlan& plan,
                     bool with_footholds) {
  double f = 0.0;
  for (int k = 0; k < plan.num_segments; ++k) {
    const ComPlanSegment& s = plan.segments[k];
    const Eigen::Matrix3d G = AccelGram(s.duration_s);
    for (int d = 0; d < 2; ++d) {
      const Eigen::Vector3d a = s.a.row(d).tail<3>().transpose();
      f += pb.weights.theta_a * a.dot(G * a);
    }
    for (int j = 0; j < kNumLimbs; ++j) {
      const double e = s.lambda[j] - tl.segments[k].lambda_star[j];
      f += pb.weights.theta_l * s.duration_s * e * e;
    }
  }
  if (with_footholds) {
    for (int j = 0; j < kNumLimbs; ++j) {
      const FootSchedule& foot = plan.feet[j];
      if (foot.num_steps == 0 || pb.feet[j].steps[0].alpha >= 1.0) continue;
      const double w = FootholdWeight(pb.weights.theta_p, pb.feet[j].steps[0].alpha);
      f += w * (foot.steps[0].p_P_m.head<2>() - pb.feet[j].steps[0].p_P_m.head<2>()).squaredNorm();
    }
  }
  return f;
}

}  // namespace alphred::plan

#include "plan/gait_problem.h"

#include <algorithm>
#include <limits>
#include <string>

#include "core/config_error.h"

namespace alphred::plan {

std::array<Vec2, kNumLimbs> NominalOffsets(const ModePose& pose) {
  std::array<Vec2, kNumLimbs> v;
  for (int j = 0; j < kNumLimbs; ++j) v[j] = pose.foot_pos_B_m[j].head<2>();
  return v;
}

void NextGaitSpec(const GaitPlanSpec& spec, const ComPlan& prev, GaitPlanSpec* next, ComPlan* prev_in_N,
                  double dyaw_rad) {
  const double ts1 = prev.FirstStepsDone_s();
  const Vec2 origin = spec.nominal_origin_P_m + spec.v_cmd_P_mps * ts1;
  TransformPlan(prev, FrameAt(origin, dyaw_rad), ts1, prev_in_N);
  *next = spec;
  next->t0_s = spec.t0_s + ts1;
  const PlanSample s = prev_in_N->Sample(0.0);
  next->r0_P_m = s.p_PC_m.head<2>();
  next->v0_P_mps = s.v_PC_mps.head<2>();
  next->nominal_origin_P_m.setZero();
  for (int f = 0; f < kNumLimbs; ++f) next->p0_P_m[f] = prev_in_N->feet[f].p0_P_m;
}

PlanProblem MakeGaitPlanProblem(const GaitPlanSpec& spec) {
  if (spec.steps_per_foot < 0 || spec.steps_per_foot > kMaxStepsPerFoot)
    throw ConfigError("plan", "steps_per_foot", "must be in [0, " + std::to_string(kMaxStepsPerFoot) + "]");
  const GaitSchedule schedule(spec.gait, spec.roles, spec.stance_s, spec.swing_s);
  PlanProblem pb;
  pb.segment_s = spec.segment_s;
  pb.r0_P_m = spec.r0_P_m;
  pb.v0_P_mps = spec.v0_P_mps;
  pb.com_height_m = spec.com_height_m;
  pb.v_nominal_P_m = spec.v_nominal_P_m;
  pb.kinematic_half_box_m = spec.kinematic_half_box_m;
  pb.weights = spec.weights;
  double last_touchdown = 0.0, z_sum = 0.0;
  for (int j = 0; j < kNumLimbs; ++j) {
    FootSchedule& f = pb.feet[j];
    f.p0_P_m = spec.p0_P_m[j];
    z_sum += spec.p0_P_m[j].z();
    f.num_steps = spec.gait == GaitType::kStand ? 0 : spec.steps_per_foot;
    const LegPhase ph = schedule.Phase(j, spec.t0_s);
    double liftoff = ph.in_stance ? ph.time_to_liftoff_s : -ph.elapsed_s;
    for (int i = 0; i < f.num_steps; ++i) {
      PlannedStep& s = f.steps[i];
      s.liftoff_s = liftoff;
      s.touchdown_s = liftoff + spec.swing_s;
      const Vec2 r_nom = spec.nominal_origin_P_m + spec.v_cmd_P_mps * (s.touchdown_s + 0.5 * spec.stance_s);
      s.p_P_m << r_nom + spec.v_nominal_P_m[j], 0.0;
      s.alpha = 1.0;
      last_touchdown = std::max(last_touchdown, s.touchdown_s);
      liftoff = s.touchdown_s + spec.stance_s;
    }
  }
  pb.duration_s = last_touchdown + (spec.settle_s >= 0.0 ? spec.settle_s : spec.stance_s);
  pb.rf_P_m = spec.nominal_origin_P_m + spec.v_cmd_P_mps * pb.duration_s;
  pb.vf_P_mps.setZero();
  pb.z0_P_m = spec.com_height_m + z_sum / kNumLimbs;
  ValidatePlanProblem(pb);
  return pb;
}

bool FitRestPointToFinalFootholds(PlanProblem* pb, double margin_m) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Vec2 lo = Vec2::Constant(-kInf), hi = Vec2::Constant(kInf);
  for (int j = 0; j < kNumLimbs; ++j) {
    const FootSchedule& f = pb->feet[j];
    // D (3.17): |p_j - r - v_j| <= r_xy, so r in [p_j - v_j - r_xy, p_j - v_j + r_xy].
    const Vec2 centre = f.Foothold(f.num_steps).head<2>() - pb->v_nominal_P_m[j];
    const Vec2 half = pb->kinematic_half_box_m - Vec2::Constant(margin_m);
    lo = lo.cwiseMax(centre - half);
    hi = hi.cwiseMin(centre + half);
  }
  if ((lo.array() > hi.array()).any()) return false;
  pb->rf_P_m = pb->rf_P_m.cwiseMax(lo).cwiseMin(hi);
  return true;
}

}  // namespace alphred::plan

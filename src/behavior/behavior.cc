#include "behavior/behavior.h"

#include <limits>

namespace alphred {

Behavior::Behavior(const BehaviorConfig& config)
    : config_(config),
      schedule_(config.gait.name, config.roles, config.gait.stance_s, config.gait.swing_s, config.gait_start_s),
      tracker_(config.plans ? std::make_unique<PlanTracker>() : nullptr) {}

void Behavior::AdvancePlan(double t_s) {
  if (!tracker_) return;
  if (inbox_.sequence() != taken_) {
    const WorldPlan& w = inbox_.Latest();
    tracker_->Schedule(w.plan, w.origin_W_m, w.yaw_W_rad, w.t_start_s, w.index);
    taken_ = inbox_.sequence();
  }
  tracker_->Advance(t_s);
}

void Behavior::Expect(double t_s, ContactExpectation* out) const {
  ExpectFromSchedule(schedule_, tracker_.get(), config_.foot_radius_m, t_s, out);
}

void Behavior::RestartGait(GaitType gait, double stance_s, double swing_s, double t_start_s) {
  schedule_ = GaitSchedule(gait, config_.roles, stance_s, swing_s, t_start_s);
}

void ExpectFromSchedule(const GaitSchedule& schedule, const PlanTracker* plan, double foot_radius_m, double t_s,
                        ContactExpectation* out) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const bool planned = plan && plan->active();
  for (int i = 0; i < kNumLimbs; ++i) {
    FootExpectation& f = out->feet[i];
    const double stand_from_s = planned ? plan->StandFrom_s(i) : kInf;
    const bool standing = t_s < schedule.start_s() || t_s + 1e-9 >= stand_from_s;
    const LegPhase phase = schedule.Phase(i, t_s);
    f.scheduled_stance = standing || phase.in_stance;
    f.elapsed_s = standing ? kInf : phase.elapsed_s;
    f.remaining_s = standing ? kInf : phase.remaining_s;
    f.ground_from_plan = planned;
    f.ground_z_W_m = planned ? plan->FootholdZ(t_s, i) - foot_radius_m : 0.0;
  }
}

}  // namespace alphred

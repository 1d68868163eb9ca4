// Behavior: the layer above the controllers (DESIGN.md "Data flow"). Today it owns the two
// facts every loop below must agree on, once:
//   - the contact schedule (D 3.1): the one GaitSchedule the planner, the controllers and the
//     contact stage read (before, the controller and the planner each built their own from
//     the same numbers and a default-constructed start time);
//   - the plan being executed (planner: zmp_qp | nlp): the planner hands plans over here
//     (PlanSink), the controllers read them; only this layer advances the tracker.
// Each control cycle it also writes what the schedule and the plan expect of each foot, the
// contact stage's prior (ContactExpectation). The mode machine and tasks (the modes and
// manipulation issues) grow here. Nothing here allocates after construction.
#pragma once

#include <memory>

#include "control/plan_tracker.h"
#include "estimate/contact_stage.h"
#include "gait/gait_schedule.h"

namespace alphred {

struct BehaviorConfig {
  GaitType gait = GaitType::kStand;
  double stance_s = 0.25;
  double swing_s = 0.25;
  double gait_start_s = 0.3;     // every foot stands until then; the schedule's phase origin
  bool plans = false;            // a trajectory planner hands plans over (planner: zmp_qp | nlp)
  double foot_radius_m = 0.0;    // plan footholds are foot-sphere centres; the ground is below
};

class Behavior final : public PlanSink {
 public:
  explicit Behavior(const BehaviorConfig& config);

  const GaitSchedule& schedule() const { return schedule_; }
  // The plan being executed; nullptr without a trajectory planner.
  const PlanTracker* plan() const { return tracker_.get(); }

  // The pending plan becomes current once t_s reaches its start (PlanTracker::Advance).
  void AdvancePlan(double t_s) {
    if (tracker_) tracker_->Advance(t_s);
  }
  void Schedule(const plan::ComPlan& plan, const Vec2& origin_W_m, double yaw_W_rad, double t_start_s,
                int index) override;

  // What the schedule and the plan expect of each foot at t_s: every foot stands until the
  // gait starts and after its last planned step; with a plan, the terrain under its foothold.
  void Expect(double t_s, ContactExpectation* out) const;

 private:
  BehaviorConfig config_;
  GaitSchedule schedule_;
  std::unique_ptr<PlanTracker> tracker_;
};

}  // namespace alphred

// Behavior: the layer above the controllers (DESIGN.md "Data flow"). Today it owns the two
// facts every loop below must agree on, once:
//   - the contact schedule (D 3.1): the one GaitSchedule the planner, the controllers and the
//     contact stage read (before, the controller and the planner each built their own from
//     the same numbers and a default-constructed start time);
//   - the plan being executed (planner: zmp_qp | nlp): the planner publishes each new plan
//     to plan_inbox() (a mailbox: WorldPlan is fixed size); this layer takes it over into
//     the tracker and advances the tracker; the planner and the controllers only read it.
// Each control cycle it also writes what the schedule and the plan expect of each foot, the
// contact stage's prior (ContactExpectation). The mode machine and tasks (the modes and
// manipulation issues) grow here. Nothing here allocates after construction.
#pragma once

#include <memory>

#include <cstdint>

#include "control/plan_tracker.h"
#include "core/mailbox.h"
#include "estimate/contact_stage.h"
#include "gait/gait_config.h"
#include "gait/gait_schedule.h"

namespace alphred {

struct BehaviorConfig {
  // The scenario's gait (read once, by ReadGaitConfig): the schedule's pattern and phase
  // times. Everything below reads them from schedule(), never from a copy.
  GaitConfig gait;
  double gait_start_s = 0.3;     // every foot stands until then; the schedule's phase origin
  bool plans = false;            // a trajectory planner hands plans over (planner: zmp_qp | nlp)
  double foot_radius_m = 0.0;    // plan footholds are foot-sphere centres; the ground is below
  LimbRoles roles;               // the robot's (RobotModel::roles): the gait's pairs by role
};

// What `schedule` (and `plan`, when it holds an active plan) expect of each foot at t_s:
// every foot stands until the gait starts and after its last planned step; with a plan, the
// terrain under its foothold (foot_radius_m: plan footholds are foot-sphere centres).
void ExpectFromSchedule(const GaitSchedule& schedule, const PlanTracker* plan, double foot_radius_m, double t_s,
                        ContactExpectation* out);

class Behavior {
 public:
  explicit Behavior(const BehaviorConfig& config);

  const GaitSchedule& schedule() const { return schedule_; }
  // The plan being executed; nullptr without a trajectory planner.
  const PlanTracker* plan() const { return tracker_.get(); }

  // Where the planner publishes new plans (nullptr without a trajectory planner).
  Mailbox<WorldPlan>* plan_inbox() { return tracker_ ? &inbox_ : nullptr; }
  // Takes a newly published plan over as the pending one (it replaces a pending plan not
  // started yet), then the pending plan becomes current once t_s reaches its start
  // (PlanTracker::Schedule, Advance). Run before each reader of the plan.
  void AdvancePlan(double t_s);

  // What the schedule and the plan expect of each foot at t_s (ExpectFromSchedule).
  void Expect(double t_s, ContactExpectation* out) const;

  // The one schedule restarted (the mode machine's gait changes): `gait` with its phase
  // origin at t_start_s, so every foot stands until then (a leg in swing lands first) and
  // the controllers, which read the schedule through their context, follow at once.
  // stance_s, swing_s > 0 unless stand (validated by the scenario loader; ConfigError
  // otherwise, which the loader's checks make unreachable in the cycle). Allocates nothing.
  void RestartGait(GaitType gait, double stance_s, double swing_s, double t_start_s);

 private:
  BehaviorConfig config_;
  GaitSchedule schedule_;
  std::unique_ptr<PlanTracker> tracker_;
  Mailbox<WorldPlan> inbox_;
  std::uint64_t taken_ = 0;   // the inbox's last message taken over
};

}  // namespace alphred

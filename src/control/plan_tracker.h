// PlanTracker: the trajectory planner's output as the locomotion controller reads it
// (planner: zmp_qp | nlp, D 3.4, Fig. 3.5). The planning loop hands over each plan with its
// local frame P in the world and the world time of plan time 0 (its stitch time t_s1 of the
// previous plan, D 3.4.3.2); the controller then takes from it, every cycle, the desired CoM
// position and velocity, each foot's coming footholds and, after a foot's last planned
// touchdown, "stand": so a plan that is not followed by another one ends in its own safe stop
// (every plan ends at rest on the nominal path, D 3.4.3.2).
//
// Two slots (current, pending), no copies on the control side: Advance(), Sample(),
// Footholds() and StandFrom_s() allocate nothing and never throw.
#pragma once

#include <array>

#include "core/types.h"
#include "gait/footstep_planner.h"
#include "plan/com_plan.h"

namespace alphred {

// A plan placed in the world: p_W = Rz(yaw_W) p_P + origin_W (z: P's z is the world's).
struct WorldPlan {
  plan::ComPlan plan;
  Vec2 origin_W_m = Vec2::Zero();
  double yaw_W_rad = 0.0;
  double t_start_s = 0.0;   // world (simulated) time of plan time 0
  int index = -1;           // the planning loop's plan number
};

struct PlanReference {
  Vec3 p_W_m = Vec3::Zero();     // desired CoM, world (z: the plan's height, D (3.22)-(3.23))
  Vec3 v_W_mps = Vec3::Zero();
};

class PlanTracker {
 public:
  // Planning side: `plan` (in its frame P) is executed from t_start_s on; it replaces a
  // pending plan not started yet. Copies into the free slot (no allocation).
  void Schedule(const plan::ComPlan& plan, const Vec2& origin_W_m, double yaw_W_rad, double t_start_s, int index);
  // Control side: the pending plan becomes current once t_s reaches its start.
  void Advance(double t_s);
  bool active() const { return current_ >= 0; }
  const WorldPlan& current() const { return slots_[current_ < 0 ? 0 : current_]; }

  // Desired CoM at world time t_s: the plan's Sample (before its start: the start; after its
  // end: the final rest). Requires active().
  PlanReference Sample(double t_s) const;
  // Leg `leg`'s planned footholds (foot-sphere centres, world) whose touchdown is after t_s,
  // in touchdown order: steps[0] is the target of the current or coming swing.
  void Footholds(double t_s, int leg, LegFootsteps* out) const;
  // Foot-centre z of the foothold the leg stands on or, once its swing to the next one has
  // begun, of that next one (the terrain the contact estimate expects under the foot).
  double FootholdZ(double t_s, int leg) const;
  // World time of the leg's last planned touchdown (plan start if it has no step): from then
  // on the leg stands. +inf when no plan is active.
  double StandFrom_s(int leg) const;
  // Plans that became current so far.
  int plans_started() const { return started_; }

 private:
  std::array<WorldPlan, 2> slots_{};
  int current_ = -1, pending_ = -1;
  int started_ = 0;
};

}  // namespace alphred

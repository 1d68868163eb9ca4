#include "control/plan_tracker.h"

#include <cmath>
#include <limits>

namespace alphred {
namespace {

Vec2 Rot(double yaw, const Vec2& v) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

}  // namespace

void PlanTracker::Schedule(const plan::ComPlan& plan, const Vec2& origin_W_m, double yaw_W_rad, double t_start_s,
                           int index) {
  const int slot = current_ == 0 ? 1 : 0;
  WorldPlan& w = slots_[slot];
  w.plan = plan;
  w.origin_W_m = origin_W_m;
  w.yaw_W_rad = yaw_W_rad;
  w.t_start_s = t_start_s;
  w.index = index;
  pending_ = slot;
}

void PlanTracker::Advance(double t_s) {
  if (pending_ >= 0 && t_s + 1e-9 >= slots_[pending_].t_start_s) {
    current_ = pending_;
    pending_ = -1;
    ++started_;
  }
}

PlanReference PlanTracker::Sample(double t_s) const {
  const WorldPlan& w = current();
  const plan::PlanSample s = w.plan.Sample(t_s - w.t_start_s);
  PlanReference r;
  r.p_W_m << Rot(w.yaw_W_rad, s.p_PC_m.head<2>()) + w.origin_W_m, s.p_PC_m.z();
  r.v_W_mps << Rot(w.yaw_W_rad, s.v_PC_mps.head<2>()), s.v_PC_mps.z();
  return r;
}

void PlanTracker::Footholds(double t_s, int leg, LegFootsteps* out) const {
  const WorldPlan& w = current();
  const plan::FootSchedule& f = w.plan.feet[leg];
  out->num_steps = 0;
  for (int i = 0; i < f.num_steps && out->num_steps < kMaxStepsPerLeg; ++i) {
    const plan::PlannedStep& s = f.steps[i];
    const double t_td = w.t_start_s + s.touchdown_s;
    if (t_td <= t_s) continue;
    Foothold& h = out->steps[out->num_steps++];
    h = Foothold{};
    h.t_touchdown_s = t_td;
    // The stance ends at the next step's liftoff, or never within this plan.
    h.t_liftoff_s = i + 1 < f.num_steps ? w.t_start_s + f.steps[i + 1].liftoff_s
                                        : std::numeric_limits<double>::infinity();
    h.p_W_m << Rot(w.yaw_W_rad, s.p_P_m.head<2>()) + w.origin_W_m, s.p_P_m.z();
  }
}

double PlanTracker::FootholdZ(double t_s, int leg) const {
  const WorldPlan& w = current();
  const plan::FootSchedule& f = w.plan.feet[leg];
  double z = f.p0_P_m.z();
  for (int i = 0; i < f.num_steps && t_s >= w.t_start_s + f.steps[i].liftoff_s; ++i) z = f.steps[i].p_P_m.z();
  return z;
}

double PlanTracker::StandFrom_s(int leg) const {
  if (!active()) return std::numeric_limits<double>::infinity();
  const WorldPlan& w = current();
  const plan::FootSchedule& f = w.plan.feet[leg];
  return w.t_start_s + (f.num_steps > 0 ? f.steps[f.num_steps - 1].touchdown_s : 0.0);
}

}  // namespace alphred

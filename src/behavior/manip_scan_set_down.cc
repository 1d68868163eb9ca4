// Letting go of the box (manip_scan.h): open, the pads off the latched box (or the box set down
// on the support); clear, the pair home; untuck, the faced limb back down. And the ways out of
// a lift: set_down (the path backwards to the support) and Abort.
#include <algorithm>

#include "behavior/manip_scan.h"
#include "core/ramp.h"

namespace alphred {

// The pads open off the faces in the lift's pose (PadJointsOnThePath widens the faces by
// open_m_); then joint space home.
void ManipScan::StepOpen(const ControlInput& in, double elapsed) {
  open_m_ = CosineRamp(elapsed / config_.close_time_s) * (config_.standoff_m + config_.inside_m);
  if (elapsed >= config_.close_time_s + 0.2) {
    // Joint space home with the pads open, then the faced limb back down.
    BeginJointHome(in);
    Begin(Phase::kClear, in.t_s);
  }
}

ManipScan::PairMotion ManipScan::StepClear(const ControlInput& in, double elapsed) {
  if (elapsed >= config_.reach_time_s + 0.2) {
    BeginFacedMove(in, faced_park_q_);
    Begin(Phase::kUntuck, in.t_s);
  }
  return {true, CosineRamp(elapsed / config_.reach_time_s)};
}

// The faced limb back where it stood: after the pair came home the pick ends; setting down, the
// path goes on backwards from the lift-off's top.
bool ManipScan::StepUntuck(const ControlInput& in, double elapsed) {
  if (!FoldFacedLimb(elapsed)) return true;
  faced_busy_ = tucked_ = false;
  if (set_down_) {
    from_ = at_;
    leg_ = 1;
    leg_time_s_ = LegTime(plan_.w[leg_]);
    Begin(Phase::kSetDown, in.t_s);
    return true;
  }
  Begin(failure_[0] != '\0' ? Phase::kFailed : Phase::kDone, in.t_s);
  return false;
}

// Back along the path, waypoint by waypoint, the faced limb unfolded on the way; on the
// support the pads open.
bool ManipScan::StepSetDown(const ControlInput& in, double elapsed) {
  const double t = in.t_s;
  if (!FollowPath(elapsed)) return true;
  if (leg_ == 0) {
    // On the support: the pads open off the faces in the lift's own pose (as after the
    // latch), the pair goes home in joint space and the faced limb, already down, stays.
    // (The scan's Cartesian release from here asked a pose out of the legs' reach once the
    // grip had held the box past the lift-off.)
    set_down_ = false;
    weight_ff_kg_ = 0.0;   // the box rests on the support
    Begin(Phase::kOpen, t);
    return false;
  }
  if (leg_ == 2 && tucked_) {
    BeginFacedMove(in, faced_park_q_);
    Begin(Phase::kUntuck, t);
  } else {
    from_ = at_;
    --leg_;
    leg_time_s_ = LegTime(plan_.w[leg_]);
    Begin(Phase::kSetDown, t);
  }
  return true;
}

void ManipScan::BeginSetDown(const ControlInput& in, const char* why) {
  failure_ = why;
  set_down_ = true;
  slip_.Disarm();
  from_ = at_;
  if (phase_ == Phase::kTuck) {
    // The box is still away from the body: the faced limb first back down where it stood.
    BeginFacedMove(in, faced_park_q_);
    Begin(Phase::kUntuck, in.t_s);
    return;
  }
  // Back along the path, waypoint by waypoint, to the support.
  leg_ = std::max(0, leg_ - 1);
  leg_time_s_ = LegTime(plan_.w[leg_]);
  Begin(Phase::kSetDown, in.t_s);
}

void ManipScan::Abort(const ControlInput& in, const char* why) {
  if (!active() || failure_[0] != '\0') return;   // idle, or already on its way out
  switch (phase_) {
    case Phase::kReach: case Phase::kWidth: case Phase::kRise: case Phase::kDescend: case Phase::kLength:
    case Phase::kClampApproach:
      failure_ = why;
      BeginReturn(in);
      break;
    case Phase::kClose: case Phase::kHold:
      failure_ = why;
      c_from_K_m_ = c_K_m_;
      Begin(Phase::kRelease, in.t_s);
      break;
    case Phase::kRegrip: case Phase::kLiftOff: case Phase::kWeigh: case Phase::kCarry: case Phase::kTuck:
      BeginSetDown(in, why);
      break;
    default:   // latching over the back, or already releasing or returning: it ends by itself
      break;
  }
}

}  // namespace alphred

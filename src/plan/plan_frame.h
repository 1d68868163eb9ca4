// Moving a plan into a new local inertial frame and time origin (D 3.4.3.2, Fig. 3.7): the
// next plan starts at t_s1 of the current one in a frame N whose origin is the nominal
// trajectory's point there. The new problem's initial CoM state and footholds and the warm
// start of the NLP come from the transformed current plan. (The stitching itself, deciding
// when and from which state to replan, belongs to the runtime.)
#pragma once

#include "core/types.h"
#include "plan/com_plan.h"

namespace alphred::plan {

// Planar rigid transform from frame O to frame N: p_N = R(yaw_NO) p_O + p_NO (z unchanged).
struct PlanFrameTransform {
  double yaw_NO_rad = 0.0;
  Vec2 p_NO_m = Vec2::Zero();   // O's origin in N

  Vec2 Point(const Vec2& p_O) const;
  Vec2 Vector(const Vec2& v_O) const;
};

// The transform into the frame N with origin `origin_O_m` and heading `yaw_O_rad` (both in O).
PlanFrameTransform FrameAt(const Vec2& origin_O_m, double yaw_O_rad);

// out = `in` seen from frame N with time origin at in's t_shift_s (0 <= t_shift_s): segments
// that end before t_shift_s are dropped and the one holding it re-expanded to start there
// (the same curve); coefficient vectors rotate, positions also translate; steps that landed
// by t_shift_s are folded into p0 (the foot stands there); the height knots are shifted, with
// the height at t_shift_s as the first knot. No allocation.
void TransformPlan(const ComPlan& in, const PlanFrameTransform& X_NO, double t_shift_s, ComPlan* out);

}  // namespace alphred::plan

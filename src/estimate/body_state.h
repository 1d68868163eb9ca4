// The floating-base state every planner and controller works from.
#pragma once

#include <cmath>

#include "core/types.h"

namespace alphred {

struct BodyState {
  double t_s = 0.0;
  Vec3 p_WB_m = Vec3::Zero();        // body origin in world
  Quat q_WB = Quat::Identity();      // body orientation (R_WB maps body vectors to world)
  Vec3 v_WB_mps = Vec3::Zero();      // body origin velocity, world frame
  Vec3 w_B_radps = Vec3::Zero();     // angular velocity, body frame
  bool valid = false;                // false until the estimator has converged
};

inline bool AllFinite(const BodyState& s) {
  return std::isfinite(s.t_s) && s.p_WB_m.allFinite() && s.q_WB.coeffs().allFinite() && s.v_WB_mps.allFinite() &&
         s.w_B_radps.allFinite();
}

}  // namespace alphred

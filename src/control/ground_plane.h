// The ground under the feet as the least-squares plane z = z_c + s . (p - c) through four
// foot positions (world, m), c their x-y centroid and z_c their mean height. Used by the
// locomotion controller for terrain-following height and attitude (LocomotionController::
// UpdateGround). Fixed-size, no allocation.
#pragma once

#include "core/types.h"

namespace alphred {

struct GroundPlaneFit {
  Vec2 centroid_W_m = Vec2::Zero();   // c
  double z_mean_m = 0.0;              // z_c
  Vec2 slope = Vec2::Zero();          // s = (dz/dx, dz/dy); zero when the feet are nearly on a line
  bool has_slope = false;             // false: the feet are nearly on a line (only z_c is kept)
  // Largest |z_i - plane(p_i)|, m: 0 for feet on one plane; a step under one foot of an
  // otherwise level rectangle shows a quarter of its height here.
  double max_residual_m = 0.0;

  double HeightAt(const Vec2& p_W_m) const { return z_mean_m + slope.dot(p_W_m - centroid_W_m); }
};

GroundPlaneFit FitGroundPlane(const LimbArray3& feet_W_m);

}  // namespace alphred

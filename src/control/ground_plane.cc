#include "control/ground_plane.h"

#include <algorithm>
#include <cmath>

namespace alphred {

GroundPlaneFit FitGroundPlane(const LimbArray3& feet) {
  GroundPlaneFit g;
  for (const Vec3& p : feet) {
    g.centroid_W_m += p.head<2>() / kNumLimbs;
    g.z_mean_m += p.z() / kNumLimbs;
  }
  // Normal equations of the centred fit: (sum d d^T) s = sum d (z - z_c).
  Mat2 A = Mat2::Zero();
  Vec2 r = Vec2::Zero();
  for (const Vec3& p : feet) {
    const Vec2 d = p.head<2>() - g.centroid_W_m;
    A += d * d.transpose();
    r += d * (p.z() - g.z_mean_m);
  }
  g.has_slope = A.determinant() > 1e-4;   // feet spread over more than ~3 cm both ways
  if (g.has_slope) g.slope = A.ldlt().solve(r);
  for (const Vec3& p : feet) g.max_residual_m = std::max(g.max_residual_m, std::abs(p.z() - g.HeightAt(p.head<2>())));
  return g;
}

}  // namespace alphred

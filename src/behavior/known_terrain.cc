#include "behavior/known_terrain.h"

#include <cmath>

namespace alphred {

bool KnownTerrain::Add(const KnownBox& box) {
  if (count >= kMaxKnownBoxes) return false;
  boxes[count++] = box;
  return true;
}

double PointBoxDistance(const Vec3& p_W_m, const KnownBox& box) {
  const Vec3 nearest = p_W_m.cwiseMax(box.min_W_m).cwiseMin(box.max_W_m);
  return (p_W_m - nearest).norm();
}

double SegmentBoxDistance(const Vec3& a_W_m, const Vec3& b_W_m, const KnownBox& box) {
  // Golden-section search on the convex f(s) = PointBoxDistance(a + s (b - a)).
  constexpr double kInvPhi = 0.61803398874989484820;
  const Vec3 d = b_W_m - a_W_m;
  auto f = [&](double s) { return PointBoxDistance(a_W_m + s * d, box); };
  double lo = 0.0, hi = 1.0;
  double x1 = hi - kInvPhi * (hi - lo), x2 = lo + kInvPhi * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int k = 0; k < 48 && f1 + f2 > 0.0; ++k) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kInvPhi * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kInvPhi * (hi - lo);
      f2 = f(x2);
    }
  }
  return std::fmin(std::fmin(f(0.0), f(1.0)), std::fmin(f1, f2));
}

}  // namespace alphred

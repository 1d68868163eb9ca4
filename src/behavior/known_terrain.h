// KnownTerrain: the obstacles a behaviour may plan around before it touches them, as
// world-frame axis-aligned boxes. Today they are the scenario's `terrain:` boxes and steps
// (the a-priori map, as the manipulation tasks take a package's scenario pose, D 5.2.3),
// seen through the state estimate's world frame, which starts on the truth's. Fixed capacity:
// reading it in a control cycle allocates nothing.
//
// Distances (metres, >= 0, 0 inside or touching):
//   PointBoxDistance(p, b)      = | p - clamp(p, b.min, b.max) |                    (closed form)
//   SegmentBoxDistance(a, c, b) = min over s in [0, 1] of PointBoxDistance(a + s (c - a), b):
//                                 the distance is convex along the segment (a convex set's
//                                 distance function is convex), so a golden-section search
//                                 finds the minimum to 1e-9 of the segment's length.
#pragma once

#include <array>

#include "core/types.h"

namespace alphred {

inline constexpr int kMaxKnownBoxes = 32;

struct KnownBox {
  Vec3 min_W_m = Vec3::Zero();
  Vec3 max_W_m = Vec3::Zero();
};

struct KnownTerrain {
  std::array<KnownBox, kMaxKnownBoxes> boxes{};
  int count = 0;
  // Adds a box (false, unchanged, when full).
  bool Add(const KnownBox& box);
  bool empty() const { return count == 0; }
};

double PointBoxDistance(const Vec3& p_W_m, const KnownBox& box);
double SegmentBoxDistance(const Vec3& a_W_m, const Vec3& b_W_m, const KnownBox& box);

}  // namespace alphred

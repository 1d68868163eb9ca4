// The support polygon of D 2.1's quasi-static transitions: the convex hull of the contact
// points on the ground (foot-sphere contact points, two ends of each winged bar, caster
// contacts), in the world's horizontal plane. The margin is the signed distance of the
// projected centre of mass to the hull's boundary: positive inside, negative outside, the
// figure every transition reports as `min_support_margin_m` (DESIGN.md). Fixed size and
// allocation-free: the control cycle calls it.
#pragma once

#include <array>

#include "core/types.h"

namespace alphred {

inline constexpr int kMaxSupportPoints = 12;   // 4 feet x 2 bar ends, plus 4 casters

struct SupportPoints {
  std::array<Vec2, kMaxSupportPoints> p_W_m{};   // contact points, world xy
  int count = 0;
  // ALPHRED_CHECK on overflow.
  void Add(const Vec2& p_W_m);
  void Clear() { count = 0; }
};

// Signed distance of com_W_m (world xy) to the boundary of the convex hull of `points`:
// > 0 inside. With one point it is minus the distance to it; with two, minus the distance to
// the segment (a line support has no inside); with none, -infinity.
double SupportMargin(const SupportPoints& points, const Vec2& com_W_m);

}  // namespace alphred

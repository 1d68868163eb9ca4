#include "behavior/support_polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.h"

namespace alphred {
namespace {

double Cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Distance from p to the segment [a, b].
double SegmentDistance(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + s * ab - p).norm();
}

bool Less(const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); }

}  // namespace

void SupportPoints::Add(const Vec2& p) {
  ALPHRED_CHECK(count < kMaxSupportPoints, "more support points than kMaxSupportPoints");
  p_W_m[count++] = p;
}

double SupportMargin(const SupportPoints& points, const Vec2& com) {
  const int n = std::clamp(points.count, 0, kMaxSupportPoints);
  if (n == 0) return -std::numeric_limits<double>::infinity();
  // Andrew's monotone chain on a sorted copy (at most kMaxSupportPoints: stays on the stack).
  std::array<Vec2, kMaxSupportPoints> sorted = points.p_W_m;
  // Insertion sort by (x, y): n <= 12, and std::sort trips GCC 12's -Warray-bounds here.
  for (int i = 1; i < n; ++i)
    for (int j = i; j > 0 && Less(sorted[j], sorted[j - 1]); --j) std::swap(sorted[j], sorted[j - 1]);
  std::array<Vec2, 2 * kMaxSupportPoints> hull;
  int k = 0;
  for (int i = 0; i < n; ++i) {   // lower hull
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], sorted[i]) <= 0.0) --k;
    hull[k++] = sorted[i];
  }
  for (int i = n - 2, lower = k + 1; i >= 0; --i) {   // upper hull
    while (k >= lower && Cross(hull[k - 2], hull[k - 1], sorted[i]) <= 0.0) --k;
    hull[k++] = sorted[i];
  }
  const int m = n == 1 ? 1 : k - 1;   // the last point repeats the first
  if (m == 1) return -(hull[0] - com).norm();
  double distance = std::numeric_limits<double>::infinity();
  bool inside = m >= 3;
  for (int i = 0; i < m; ++i) {
    const Vec2& a = hull[i];
    const Vec2& b = hull[(i + 1) % m];
    distance = std::min(distance, SegmentDistance(a, b, com));
    if (Cross(a, b, com) < 0.0) inside = false;   // counter-clockwise hull: right of an edge is outside
  }
  return inside ? distance : -distance;
}

}  // namespace alphred

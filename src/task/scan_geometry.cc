#include "task/scan_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace alphred::task {
namespace {

struct Accumulator {
  int n = 0;
  double sum = 0.0, sum2 = 0.0;
  void Add(double v) {
    ++n;
    sum += v;
    sum2 += v * v;
  }
  double Mean() const { return sum / n; }
  double Std() const { return std::sqrt(std::max(0.0, sum2 / n - Mean() * Mean())); }
};

bool IsFaceHit(const RangeSample& s, double face_y_m, const ScanParams& params) {
  return InWindow(s, params) && std::abs(HitPoint(s).y() - face_y_m) <= params.gate_m;
}

// Where the beam of `s` crosses the face plane y = face_y, along `axis`; the sensor's own
// coordinate when the beam runs parallel to the face.
double CrossingOfFacePlane(const RangeSample& s, double face_y_m, int axis) {
  if (std::abs(s.d_K.y()) < 1e-6) return s.p_KS_m[axis];
  const double lambda = (face_y_m - s.p_KS_m.y()) / s.d_K.y();
  return s.p_KS_m[axis] + lambda * s.d_K[axis];
}

}  // namespace

const char* ToString(ScanStatus status) {
  switch (status) {
    case ScanStatus::kOk: return "ok";
    case ScanStatus::kTooFewHits: return "too_few_hits";
    case ScanStatus::kNoEdge: return "no_edge";
  }
  return "?";
}

bool InWindow(const RangeSample& s, const ScanParams& params) {
  return s.valid && std::isfinite(s.range_m) && s.p_KS_m.allFinite() && s.d_K.allFinite() &&
         s.range_m >= params.min_range_m && s.range_m <= params.max_range_m;
}

Vec3 HitPoint(const RangeSample& s) { return s.p_KS_m + s.range_m * s.d_K; }

WidthScan EstimateWidth(std::span<const RangeSample> left, std::span<const RangeSample> right,
                        const ScanParams& params) {
  WidthScan out;
  Accumulator l, r;
  for (const RangeSample& s : left)
    if (InWindow(s, params)) l.Add(HitPoint(s).y());
  for (const RangeSample& s : right)
    if (InWindow(s, params)) r.Add(HitPoint(s).y());
  if (l.n < params.min_hits || r.n < params.min_hits) return out;
  out.left_face_y_m = l.Mean();
  out.right_face_y_m = r.Mean();
  out.left_std_m = l.Std();
  out.right_std_m = r.Std();
  out.width_m = out.left_face_y_m - out.right_face_y_m;
  out.centre_y_m = 0.5 * (out.left_face_y_m + out.right_face_y_m);
  out.status = ScanStatus::kOk;
  return out;
}

EdgeScan FindFaceEdge(std::span<const RangeSample> sweep, double face_y_m, int axis, bool leaving,
                      const ScanParams& params) {
  EdgeScan out;
  const int n = static_cast<int>(sweep.size());
  const int run = std::max(1, params.min_miss_run);
  // On the face after `run` hits in a row. leaving: the first `run` misses in a row after
  // that; entering: the first time on the face after at least one miss.
  int hits = 0, misses = 0, last_hit = -1, last_miss = -1;
  bool on_face = false;
  for (int i = 0; i < n; ++i) {
    const bool hit = IsFaceHit(sweep[i], face_y_m, params);
    if (hit) {
      ++hits;
      misses = 0;
      last_hit = i;
    } else {
      ++misses;
      hits = 0;
      last_miss = i;
    }
    if (leaving) {
      if (!on_face && hits >= run) on_face = true;
      if (on_face && misses >= run) {
        out.last_hit = last_hit;
        out.first_miss = last_hit + 1;
        break;
      }
    } else if (hits >= run && last_miss >= 0) {
      out.last_hit = i - run + 1;   // the run's first hit
      out.first_miss = last_miss;   // the miss just before it
      break;
    }
  }
  if (out.last_hit < 0) return out;
  const double on = HitPoint(sweep[out.last_hit])[axis];
  const double off = CrossingOfFacePlane(sweep[out.first_miss], face_y_m, axis);
  // The face is seen while any of the spot is on it: the axis is beam_half_width past the edge.
  const double toward_off = off >= on ? 1.0 : -1.0;
  out.edge_m = 0.5 * (on + off) - toward_off * params.beam_half_width_m;
  out.half_step_m = 0.5 * std::abs(off - on);
  out.status = ScanStatus::kOk;
  return out;
}

BoxScan CombineScan(const WidthScan& width, const EdgeScan& top, const EdgeScan& front, const EdgeScan& back) {
  BoxScan out;
  if (width.status == ScanStatus::kOk) {
    out.size_m.y() = width.width_m;
    out.centre_K_m.y() = width.centre_y_m;
    out.measured[1] = true;
  }
  if (top.status == ScanStatus::kOk) {
    out.size_m.z() = top.edge_m;   // above the support, z = 0
    out.centre_K_m.z() = 0.5 * top.edge_m;
    out.measured[2] = true;
  }
  if (front.status == ScanStatus::kOk && back.status == ScanStatus::kOk) {
    out.size_m.x() = std::abs(back.edge_m - front.edge_m);
    out.centre_K_m.x() = 0.5 * (front.edge_m + back.edge_m);
    out.measured[0] = true;
  }
  return out;
}

bool DeduceFromKnownSizes(std::span<const Vec3> known_sizes_m, double tol_m, BoxScan* scan) {
  int missing = -1, count = 0;
  for (int a = 0; a < 3; ++a) {
    if (scan->measured[a]) ++count;
    else missing = a;
  }
  if (count != 2) return false;
  const int a = (missing + 1) % 3, b = (missing + 2) % 3;
  // The closest match (the smaller of the two edges' larger deviation), not the first within
  // tol_m: box 8's 21 x 13.5 cm lies within 1 cm of box 4's 21.5 x 14 too.
  double best_dev = std::numeric_limits<double>::infinity();
  double best_edge = 0.0;
  for (const Vec3& k : known_sizes_m) {
    // Which edge of k is left over when two match scan's a and b (in either order)?
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        if (i == j) continue;
        const double dev = std::max(std::abs(k[i] - scan->size_m[a]), std::abs(k[j] - scan->size_m[b]));
        if (dev <= tol_m && dev < best_dev) {
          best_dev = dev;
          best_edge = k[3 - i - j];
        }
      }
    }
  }
  if (!std::isfinite(best_dev)) return false;
  scan->size_m[missing] = best_edge;
  scan->deduced[missing] = true;
  // The centre along the missing axis stays unknown unless it is the height.
  if (missing == 2) scan->centre_K_m.z() = 0.5 * scan->size_m.z();
  return true;
}

double EndEffectorStandoff(const ScanParams& params, double setback_m, double margin_m) {
  return params.min_range_m + margin_m - setback_m;
}

}  // namespace alphred::task

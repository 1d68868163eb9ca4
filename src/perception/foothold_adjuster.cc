#include "perception/foothold_adjuster.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.h"

namespace alphred::perception {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

int Cells(double length_m, double res_m) { return static_cast<int>(std::ceil(length_m / res_m - 1e-9)); }

}  // namespace

const char* ToString(FootholdStatus s) {
  switch (s) {
    case FootholdStatus::kKept: return "kept";
    case FootholdStatus::kMoved: return "moved";
    case FootholdStatus::kNoSafeCell: return "no_safe_cell";
    case FootholdStatus::kUnseen: return "unseen";
    case FootholdStatus::kBadInput: return "bad_input";
  }
  return "?";
}

FootholdAdjusterConfig MakeFootholdAdjusterConfig(const RobotModel& robot) {
  FootholdAdjusterConfig c;
  c.foot_radius_m = robot.foot_radius_m;
  return c;
}

double LegLengthM(const RobotModel& robot) {
  const LinkLengths& l = robot.link_lengths;
  return l.yaw_to_pitch_m + l.femur_m + l.tibia_m;
}

FootholdAdjuster::FootholdAdjuster(const FootholdAdjusterConfig& config, double map_resolution_m)
    : config_(config), res_(map_resolution_m) {
  const FootholdAdjusterConfig& c = config_;
  ALPHRED_CHECK(res_ > 0, "foothold adjuster: map resolution must be positive");
  ALPHRED_CHECK(c.search_radius_m >= 0 && c.patch_radius_m >= 0 && c.min_edge_distance_m >= 0 &&
                    c.alpha_radius_m > res_ && c.edge_height_m > 0 && c.max_step_height_m > 0 &&
                    c.max_slope_deg > 0 && c.max_roughness_m > 0,
                "foothold adjuster: radii, heights and limits must be positive (alpha_radius > resolution)");
  r_safe_ = Cells(c.search_radius_m + c.alpha_radius_m, res_) + 1;
  r_edge_ = r_safe_ + Cells(c.min_edge_distance_m, res_);
  r_h_ = std::max(r_edge_ + 1, r_safe_ + Cells(c.patch_radius_m, res_));
  w_ = 2 * r_h_ + 1;
  auto disk = [this](double radius_m, bool strict) {
    std::vector<Offset> out;
    const int r = Cells(radius_m, res_);
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const double d = res_ * std::hypot(dx, dy);
        if (strict ? d < radius_m - 1e-9 : d <= radius_m + 1e-9) out.push_back({dx, dy, d});
      }
    std::stable_sort(out.begin(), out.end(), [](const Offset& a, const Offset& b) { return a.dist_m < b.dist_m; });
    return out;
  };
  patch_ = disk(c.patch_radius_m, false);
  edge_disk_ = disk(c.min_edge_distance_m, true);
  search_disk_ = disk(c.search_radius_m + res_, false);   // + one cell: the nominal is off-centre
  alpha_disk_ = disk(c.alpha_radius_m, false);
  const auto cells = static_cast<std::size_t>(w_ * w_);
  h_.assign(cells, 0.0f);
  known_.assign(cells, 0);
  edge_.assign(cells, 0);
  safe_.assign(cells, -1);
}

bool FootholdAdjuster::TerrainSafe(int dx, int dy, double* slope_rad, double* roughness_m) const {
  const FootholdAdjusterConfig& c = config_;
  // Known patch, then the plane fit. The full patch is point-symmetric about the centre, so
  // the normal equations decouple: b = sum(dx h) / sum(dx^2), c = sum(dy h) / sum(dy^2),
  // a = mean(h) (heights relative to the centre cell, offsets in metres).
  const float h0 = h_[static_cast<std::size_t>(Slot(dx, dy))];
  double s_h = 0, s_xh = 0, s_yh = 0, s_xx = 0, s_yy = 0;
  for (const Offset& o : patch_) {
    const auto slot = static_cast<std::size_t>(Slot(dx + o.dx, dy + o.dy));
    if (!known_[slot]) return false;
    const double h = h_[slot] - h0, x = o.dx * res_, y = o.dy * res_;
    s_h += h;
    s_xh += x * h;
    s_yh += y * h;
    s_xx += x * x;
    s_yy += y * y;
  }
  const double n = static_cast<double>(patch_.size());
  const double a = s_h / n;
  const double b = s_xx > 0 ? s_xh / s_xx : 0.0;
  const double cc = s_yy > 0 ? s_yh / s_yy : 0.0;
  double ss = 0;
  for (const Offset& o : patch_) {
    const double h = h_[static_cast<std::size_t>(Slot(dx + o.dx, dy + o.dy))] - h0;
    const double r = h - a - b * o.dx * res_ - cc * o.dy * res_;
    ss += r * r;
  }
  *slope_rad = std::atan(std::hypot(b, cc));
  *roughness_m = std::sqrt(ss / n);
  if (*slope_rad > c.max_slope_deg * kDegToRad || *roughness_m > c.max_roughness_m) return false;
  for (const Offset& o : edge_disk_)
    if (edge_[static_cast<std::size_t>(Slot(dx + o.dx, dy + o.dy))]) return false;
  return true;
}

FootholdResult FootholdAdjuster::Adjust(const ElevationMap& map, const FootholdRequest& q) {
  const FootholdAdjusterConfig& c = config_;
  FootholdResult out;
  out.p_W_m = q.p_nominal_W_m;
  out.slope_rad = out.roughness_m = out.clearance_m = kNaN;
  if (!q.p_nominal_W_m.allFinite() || !q.p_hip_W_m.allFinite() || !(q.reach_m > 0) ||
      std::abs(map.resolution_m() - res_) > 1e-12) {
    out.status = FootholdStatus::kBadInput;
    return out;
  }
  const int cx = map.CellX(q.p_nominal_W_m.x()), cy = map.CellY(q.p_nominal_W_m.y());
  // Heights around the nominal cell, then edges.
  for (int dy = -r_h_; dy <= r_h_; ++dy)
    for (int dx = -r_h_; dx <= r_h_; ++dx) {
      const auto slot = static_cast<std::size_t>(Slot(dx, dy));
      const bool known = map.Known(cx + dx, cy + dy);
      known_[slot] = known;
      h_[slot] = known ? map.Cell(cx + dx, cy + dy).height_m : 0.0f;
      safe_[slot] = -1;
    }
  const auto e = static_cast<float>(c.edge_height_m);
  // kUnseen's test: the known heights within the search radius span less than a step (an
  // unseen patch beside a rim, the floor seen beyond it, is a drop, not level ground).
  const int r_search = Cells(c.search_radius_m, res_) + 1;
  float h_min = std::numeric_limits<float>::infinity(), h_max = -h_min;
  for (int dy = -r_edge_; dy <= r_edge_; ++dy)
    for (int dx = -r_edge_; dx <= r_edge_; ++dx) {
      const auto slot = static_cast<std::size_t>(Slot(dx, dy));
      // Unknown ground counts as an edge: the shadow behind a block is unknown and a drop.
      // So does the known cell that borders it: the drop's rim lies within that cell or at
      // its border, not a cell later (a rim cell seen at a grazing angle, or shifted by the
      // pose estimate's drift, reads as the top: the first unknown cell overstates the top).
      char edge = known_[slot] ? 0 : 1;
      if (known_[slot]) {
        const float h = h_[slot];
        for (int s : {Slot(dx + 1, dy), Slot(dx - 1, dy), Slot(dx, dy + 1), Slot(dx, dy - 1)}) {
          const auto n = static_cast<std::size_t>(s);
          if (!known_[n] || std::abs(h_[n] - h) > e) edge = 1;
        }
        if (std::abs(dx) <= r_search && std::abs(dy) <= r_search) {
          h_min = std::min(h_min, h);
          h_max = std::max(h_max, h);
        }
      }
      edge_[slot] = edge;
    }
  // Safety (terrain and step height) of the cell at an offset, evaluated once per request.
  const bool step_limited = std::isfinite(q.z_liftoff_W_m);
  auto safe = [&](int dx, int dy) {
    const auto slot = static_cast<std::size_t>(Slot(dx, dy));
    if (safe_[slot] < 0) {
      double slope, rough;
      bool ok = TerrainSafe(dx, dy, &slope, &rough);
      if (ok && step_limited) ok = std::abs(h_[slot] + c.foot_radius_m - q.z_liftoff_W_m) <= c.max_step_height_m;
      safe_[slot] = ok ? 1 : 0;
    }
    return safe_[slot] == 1;
  };
  auto foot_centre = [&](int dx, int dy, const Vec2& xy) {
    return Vec3(xy.x(), xy.y(), h_[static_cast<std::size_t>(Slot(dx, dy))] + c.foot_radius_m);
  };
  auto in_reach = [&](const Vec3& p) { return (p - q.p_hip_W_m).norm() <= q.reach_m; };

  const Vec2 nominal_xy = q.p_nominal_W_m.head<2>();
  int best_dx = 0, best_dy = 0;
  bool found = false;
  Vec3 best_p = Vec3::Zero();
  if (safe(0, 0) && in_reach(foot_centre(0, 0, nominal_xy))) {
    found = true;
    best_p = foot_centre(0, 0, nominal_xy);
    out.status = FootholdStatus::kKept;
  } else {
    // Closest safe candidate in x-y; offsets come sorted by cell distance, which differs from
    // the distance to the off-centre nominal by at most half a cell diagonal.
    double best_d = std::numeric_limits<double>::infinity();
    const double slack = res_ * std::sqrt(0.5);
    for (const Offset& o : search_disk_) {
      if (o.dist_m - slack > best_d) break;
      const Vec2 xy = map.CellCentre(cx + o.dx, cy + o.dy);
      const double d = (xy - nominal_xy).norm();
      if (d > c.search_radius_m || d >= best_d) continue;
      if (!safe(o.dx, o.dy)) continue;
      const Vec3 p = foot_centre(o.dx, o.dy, xy);
      if (!in_reach(p)) continue;
      best_d = d;
      best_dx = o.dx;
      best_dy = o.dy;
      best_p = p;
      found = true;
    }
    out.status = found ? FootholdStatus::kMoved : FootholdStatus::kNoSafeCell;
  }
  if (!found) {
    const auto centre = static_cast<std::size_t>(Slot(0, 0));
    if (known_[centre]) out.p_W_m.z() = h_[centre] + c.foot_radius_m;
    else if (!(h_max - h_min > e)) out.status = FootholdStatus::kUnseen;   // also: nothing known near
    return out;
  }
  out.p_W_m = best_p;
  out.moved_m = (best_p.head<2>() - nominal_xy).norm();
  double clearance = c.alpha_radius_m;
  for (const Offset& o : alpha_disk_) {
    if (o.dist_m == 0.0) continue;
    if (!safe(best_dx + o.dx, best_dy + o.dy)) {
      clearance = o.dist_m;
      break;
    }
  }
  out.clearance_m = clearance;
  out.alpha = std::clamp(1.0 - (clearance - res_) / (c.alpha_radius_m - res_), 0.0, 1.0);
  TerrainSafe(best_dx, best_dy, &out.slope_rad, &out.roughness_m);
  return out;
}

void FootholdAdjuster::AdjustAll(const ElevationMap& map, const FootholdRequest* requests, int n, FootholdResult* out) {
  for (int i = 0; i < n; ++i) out[i] = Adjust(map, requests[i]);
}

}  // namespace alphred::perception

#include "perception/elevation_map.h"

#include <cmath>
#include <limits>

#include "core/check.h"

namespace alphred::perception {
namespace {

constexpr float kUnknown = std::numeric_limits<float>::infinity();

// Floor modulo: slot of a world index in a buffer of n.
int Mod(int i, int n) {
  const int r = i % n;
  return r < 0 ? r + n : r;
}

}  // namespace

const char* ToString(MapUpdateStatus s) {
  switch (s) {
    case MapUpdateStatus::kOk: return "ok";
    case MapUpdateStatus::kNoFrame: return "no_frame";
    case MapUpdateStatus::kInvalidFrame: return "invalid_frame";
    case MapUpdateStatus::kInvalidPose: return "invalid_pose";
  }
  return "?";
}

ElevationMap::ElevationMap(const ElevationMapConfig& config)
    : config_(config), res_(config.resolution_m), n_(config.size_cells) {
  ALPHRED_CHECK(res_ > 0 && std::isfinite(res_), "elevation map resolution_m must be positive");
  ALPHRED_CHECK(n_ >= 3 && n_ <= kMaxMapCells, "elevation map size_cells must be in [3, 512]");
  ALPHRED_CHECK(config.noise_frac_at_2m >= 0 && config.min_sigma_m > 0 && config.gate > 0 &&
                    config.multi_height_noise_m2 >= 0 && config.pixel_stride >= 1,
                "elevation map noise, gate and stride must be positive");
  cells_.resize(static_cast<std::size_t>(n_) * static_cast<std::size_t>(n_));
  Clear();
}

void ElevationMap::Clear() {
  for (MapCell& c : cells_) c = MapCell{0.0f, kUnknown, -1};
}

int ElevationMap::CellX(double x_W_m) const { return static_cast<int>(std::floor(x_W_m / res_)); }
int ElevationMap::CellY(double y_W_m) const { return static_cast<int>(std::floor(y_W_m / res_)); }

Vec2 ElevationMap::CellCentre(int ix, int iy) const { return Vec2((ix + 0.5) * res_, (iy + 0.5) * res_); }

MapCell& ElevationMap::MutableCell(int ix, int iy) {
  return cells_[static_cast<std::size_t>(Mod(ix, n_) + n_ * Mod(iy, n_))];
}

const MapCell& ElevationMap::Cell(int ix, int iy) const {
  ALPHRED_CHECK(Inside(ix, iy), "elevation map cell outside the window");
  return cells_[static_cast<std::size_t>(Mod(ix, n_) + n_ * Mod(iy, n_))];
}

bool ElevationMap::Known(int ix, int iy) const {
  return Inside(ix, iy) && std::isfinite(cells_[static_cast<std::size_t>(Mod(ix, n_) + n_ * Mod(iy, n_))].variance_m2);
}

double ElevationMap::HeightAt(double x_W_m, double y_W_m) const {
  const int ix = CellX(x_W_m), iy = CellY(y_W_m);
  return Known(ix, iy) ? static_cast<double>(Cell(ix, iy).height_m) : std::numeric_limits<double>::quiet_NaN();
}

void ElevationMap::ClearColumn(int ix) {
  const int sx = Mod(ix, n_);
  for (int sy = 0; sy < n_; ++sy) cells_[static_cast<std::size_t>(sx + n_ * sy)] = MapCell{0.0f, kUnknown, -1};
}

void ElevationMap::ClearRow(int iy) {
  const int sy = Mod(iy, n_);
  for (int sx = 0; sx < n_; ++sx) cells_[static_cast<std::size_t>(sx + n_ * sy)] = MapCell{0.0f, kUnknown, -1};
}

void ElevationMap::Recentre(const Vec2& p_xy_W_m) {
  const int new_x = CellX(p_xy_W_m.x()) - n_ / 2;
  const int new_y = CellY(p_xy_W_m.y()) - n_ / 2;
  const int dx = new_x - origin_x_, dy = new_y - origin_y_;
  if (std::abs(dx) >= n_ || std::abs(dy) >= n_) {
    Clear();
  } else {
    // The columns entering share slots with those leaving: clear them for the new cells.
    if (dx > 0) for (int ix = origin_x_ + n_; ix < new_x + n_; ++ix) ClearColumn(ix);
    if (dx < 0) for (int ix = new_x; ix < origin_x_; ++ix) ClearColumn(ix);
    if (dy > 0) for (int iy = origin_y_ + n_; iy < new_y + n_; ++iy) ClearRow(iy);
    if (dy < 0) for (int iy = new_y; iy < origin_y_; ++iy) ClearRow(iy);
  }
  origin_x_ = new_x;
  origin_y_ = new_y;
}

void ElevationMap::Fuse(MapCell& c, float z, float var, std::int32_t frame, MapUpdateResult* r) const {
  if (!std::isfinite(c.variance_m2)) {
    c = MapCell{z, var, frame};
    ++r->points_replaced;
    return;
  }
  const float innovation = z - c.height_m;
  const float total = c.variance_m2 + var;
  const float gate = static_cast<float>(config_.gate);
  if (innovation * innovation <= gate * gate * total) {
    c.height_m = (var * c.height_m + c.variance_m2 * z) / total;
    c.variance_m2 = c.variance_m2 * var / total;
    c.frame = frame;
    ++r->points_fused;
  } else if (innovation > 0) {
    c = MapCell{z, var, frame};
    ++r->points_replaced;
  } else {
    if (c.frame != frame) c.variance_m2 += static_cast<float>(config_.multi_height_noise_m2);
    ++r->points_rejected;
  }
}

MapUpdateResult ElevationMap::Update(const hal::DepthImage& image, const BodyState& body) {
  MapUpdateResult r;
  if (image.t_s < 0) {
    r.status = MapUpdateStatus::kNoFrame;
    return r;
  }
  const hal::CameraIntrinsics& k = image.intrinsics;
  if (k.width_px < 1 || k.height_px < 1 || k.width_px * k.height_px > hal::kMaxDepthPixels ||
      !(k.fx_px > 0) || !(k.fy_px > 0) || !image.p_BC_m.allFinite() || !image.q_BC.coeffs().allFinite()) {
    r.status = MapUpdateStatus::kInvalidFrame;
    return r;
  }
  if (!body.p_WB_m.allFinite() || !body.q_WB.coeffs().allFinite() || std::abs(body.q_WB.norm() - 1.0) > 1e-6) {
    r.status = MapUpdateStatus::kInvalidPose;
    return r;
  }
  Recentre(body.p_WB_m.head<2>());
  const Mat3 R_WB = body.q_WB.toRotationMatrix();
  const Mat3 R_WC = R_WB * image.q_BC.toRotationMatrix();
  const Vec3 p_WC = body.p_WB_m + R_WB * image.p_BC_m;
  const double k_noise = config_.noise_frac_at_2m / 2.0;   // sigma_d = k d^2 (per metre)
  const double var_min = config_.min_sigma_m * config_.min_sigma_m;
  const auto frame = static_cast<std::int32_t>(image.sequence);
  const int stride = config_.pixel_stride;
  for (int v = 0; v < k.height_px; v += stride) {
    for (int u = 0; u < k.width_px; u += stride) {
      const double d = image.Depth(u, v);
      if (!(d > 0.0 && d <= k.max_depth_m)) continue;   // no return (0), or not a depth (NaN, inf)
      const Vec3 ray_W = R_WC * k.RayC(u, v);   // per unit depth
      const Vec3 p_W = p_WC + d * ray_W;
      const int ix = CellX(p_W.x()), iy = CellY(p_W.y());
      if (!Inside(ix, iy)) {
        ++r.points_outside;
        continue;
      }
      const double sigma_z = k_noise * d * d * std::abs(ray_W.z());
      Fuse(MutableCell(ix, iy), static_cast<float>(p_W.z()), static_cast<float>(sigma_z * sigma_z + var_min), frame, &r);
    }
  }
  return r;
}

}  // namespace alphred::perception

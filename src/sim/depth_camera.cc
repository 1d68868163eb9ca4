#include "sim/depth_camera.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace alphred::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::runtime_error("depth camera: " + what);
}

}  // namespace

Quat SimDepthCamera::MountRotation(double pitch_deg) {
  // Columns of R_BC are the camera axes in B: z_C the optical axis (cos p, 0, -sin p), x_C
  // (image right) = -y_B, y_C (image down) = z_C x x_C.
  const double p = pitch_deg * kDegToRad;
  const Vec3 z_C(std::cos(p), 0.0, -std::sin(p));
  const Vec3 x_C(0.0, -1.0, 0.0);
  Mat3 R_BC;
  R_BC.col(0) = x_C;
  R_BC.col(1) = z_C.cross(x_C);
  R_BC.col(2) = z_C;
  return Quat(R_BC);
}

hal::CameraIntrinsics SimDepthCamera::MakeIntrinsics(const hal::DepthCameraConfig& c) {
  hal::CameraIntrinsics k;
  k.width_px = c.width_px;
  k.height_px = c.height_px;
  k.fx_px = 0.5 * c.width_px / std::tan(0.5 * c.hfov_deg * kDegToRad);
  k.fy_px = 0.5 * c.height_px / std::tan(0.5 * c.vfov_deg * kDegToRad);
  k.cx_px = 0.5 * c.width_px;
  k.cy_px = 0.5 * c.height_px;
  k.min_depth_m = c.min_depth_m;
  k.max_depth_m = c.max_depth_m;
  return k;
}

SimDepthCamera::SimDepthCamera(const mjModel* m, const hal::DepthCameraConfig& config, int body_id,
                               std::uint64_t seed)
    : config_(config), body_id_(body_id), rng_(seed) {
  const hal::DepthCameraConfig& c = config_;
  Require(c.width_px >= 1 && c.width_px <= hal::kMaxDepthWidthPx,
          "width_px must be in [1, " + std::to_string(hal::kMaxDepthWidthPx) + "]");
  Require(c.height_px >= 1 && c.height_px <= hal::kMaxDepthHeightPx,
          "height_px must be in [1, " + std::to_string(hal::kMaxDepthHeightPx) + "]");
  Require(c.hfov_deg > 0 && c.hfov_deg < 180, "hfov_deg must be in (0, 180)");
  Require(c.vfov_deg > 0 && c.vfov_deg < 180, "vfov_deg must be in (0, 180)");
  Require(c.rate_hz > 0, "rate_hz must be positive");
  Require(c.min_depth_m >= 0 && c.max_depth_m > c.min_depth_m, "need 0 <= min_depth_m < max_depth_m");
  Require(c.noise_frac_at_2m >= 0, "noise_frac_at_2m must not be negative");
  Require(c.quantization_m >= 0, "quantization_m must not be negative");
  Require(c.p_BC_m.allFinite() && std::isfinite(c.pitch_deg), "the mount must be finite");
  Require(body_id >= 0 && body_id < m->nbody, "no such body");
  intrinsics_ = MakeIntrinsics(c);
  q_BC_ = MountRotation(c.pitch_deg);
  for (int g = 0; g < m->ngeom; ++g)
    if (m->geom_bodyid[g] == 0) terrain_geoms_.push_back(g);
  const auto n = static_cast<std::size_t>(c.width_px * c.height_px);
  ray_unit_C_.resize(n);
  inv_ray_norm_.resize(n);
  dir_W_.resize(n);
  range_.resize(n);
  for (int v = 0; v < c.height_px; ++v) {
    for (int u = 0; u < c.width_px; ++u) {
      const Vec3 r_C = intrinsics_.RayC(u, v);
      const auto i = static_cast<std::size_t>(v * c.width_px + u);
      ray_unit_C_[i] = r_C.normalized();
      inv_ray_norm_[i] = 1.0 / r_C.norm();
      max_ray_norm_ = std::max(max_ray_norm_, r_C.norm());
    }
  }
}

// Conservative pixel rectangle [u0, u1) x [v0, v1) of the image covering a sphere (centre
// c_C in the camera frame, radius r): in the x-z plane the sphere projects to a disk whose
// tangents from the optical centre bound x / z by tan(theta_c -+ delta), delta = asin(r / |c|),
// and likewise in y-z. Each axis's bounds are written only when that disk lies wholly in
// front of the optical centre (then they hold for every visible point of the sphere); the
// caller's full-image defaults stay otherwise. Returns whether both axes were bounded.
bool SimDepthCamera::PixelRect(const Vec3& c_C, double r, int* u0, int* u1, int* v0, int* v1) const {
  const hal::CameraIntrinsics& k = intrinsics_;
  auto bounds = [r](double a, double z, double f, double centre, int size, int* lo, int* hi) {
    const double d = std::hypot(a, z);
    if (d <= r) return false;
    const double theta = std::atan2(a, z), delta = std::asin(r / d);
    if (theta - delta <= -kPi / 2 + 1e-6 || theta + delta >= kPi / 2 - 1e-6) return false;
    // Pixel u sees x / z in [(u - cx) / f, (u + 1 - cx) / f).
    *lo = std::max(0, static_cast<int>(std::floor(f * std::tan(theta - delta) + centre)) - 1);
    *hi = std::min(size, static_cast<int>(std::ceil(f * std::tan(theta + delta) + centre)) + 1);
    return true;
  };
  if (!(c_C.z() > r)) return false;
  return bounds(c_C.x(), c_C.z(), k.fx_px, k.cx_px, k.width_px, u0, u1) &&
         bounds(c_C.y(), c_C.z(), k.fy_px, k.cy_px, k.height_px, v0, v1);
}

void SimDepthCamera::Capture(const mjModel* m, const mjData* d, hal::DepthImage* out) {
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WB(d->xmat + 9 * body_id_);
  Capture(m, d, Vec3(d->xpos + 3 * body_id_), Mat3(R_WB), out);
}

void SimDepthCamera::Capture(const mjModel* m, const mjData* d, const Vec3& p_WB, const Mat3& R_WB,
                             hal::DepthImage* out) {
  const hal::DepthCameraConfig& c = config_;
  const Mat3 R_WC = R_WB * q_BC_.toRotationMatrix();
  const Vec3 p_WC = p_WB + R_WB * c.p_BC_m;
  const int w = c.width_px, n = c.width_px * c.height_px;
  for (int i = 0; i < n; ++i) {
    dir_W_[static_cast<std::size_t>(i)] = R_WC * ray_unit_C_[static_cast<std::size_t>(i)];
    range_[static_cast<std::size_t>(i)] = -1.0;
  }
  // Each terrain geom is tested against the rays of the pixels its bounding sphere covers
  // (planes: all of them), keeping the nearest hit per pixel.
  for (int g : terrain_geoms_) {
    int u0 = 0, u1 = w, v0 = 0, v1 = c.height_px;
    if (m->geom_type[g] != mjGEOM_PLANE) {
      const Vec3 c_C = R_WC.transpose() * (Vec3(d->geom_xpos + 3 * g) - p_WC);
      if (c_C.norm() - m->geom_rbound[g] > c.max_depth_m * max_ray_norm_) continue;   // out of range
      if (PixelRect(c_C, m->geom_rbound[g], &u0, &u1, &v0, &v1) && (u0 >= u1 || v0 >= v1)) continue;
    }
    for (int v = v0; v < v1; ++v) {
      for (int u = u0; u < u1; ++u) {
        const auto i = static_cast<std::size_t>(v * w + u);
        const double x = mju_rayGeom(d->geom_xpos + 3 * g, d->geom_xmat + 9 * g, m->geom_size + 3 * g,
                                     p_WC.data(), dir_W_[i].data(), m->geom_type[g]);
        if (x >= 0 && (range_[i] < 0 || x < range_[i])) range_[i] = x;
      }
    }
  }
  // sigma(z) = k z^2 with k = frac_at_2m * 2 m / (2 m)^2 = frac_at_2m / 2 m.
  const double k_noise = c.noise ? c.noise_frac_at_2m / 2.0 : 0.0;
  for (int i = 0; i < n; ++i) {
    const double best = range_[static_cast<std::size_t>(i)];
    double z = best < 0 ? 0.0 : best * inv_ray_norm_[static_cast<std::size_t>(i)];   // range -> depth along z_C
    if (z > 0) {
      if (k_noise > 0) z += k_noise * z * z * normal_(rng_);
      if (c.quantization_m > 0) z = std::round(z / c.quantization_m) * c.quantization_m;
      if (z < c.min_depth_m || z > c.max_depth_m) z = 0.0;
    }
    out->depth_m[static_cast<std::size_t>(i)] = static_cast<float>(z);
  }
  out->t_s = d->time;
  out->sequence = ++sequence_;
  out->intrinsics = intrinsics_;
  out->p_BC_m = c.p_BC_m;
  out->q_BC = q_BC_;
  // Frames are due on a fixed grid k / rate of simulated time: no drift with the tick length.
  next_capture_s_ = (std::floor(d->time * c.rate_hz + 1e-6) + 1.0) / c.rate_hz;
}

}  // namespace alphred::sim

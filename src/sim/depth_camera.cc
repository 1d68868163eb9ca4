#include "sim/depth_camera.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace alphred::sim {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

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
  ray_C_.resize(static_cast<std::size_t>(c.width_px * c.height_px));
  for (int v = 0; v < c.height_px; ++v)
    for (int u = 0; u < c.width_px; ++u) ray_C_[static_cast<std::size_t>(v * c.width_px + u)] = intrinsics_.RayC(u, v);
}

void SimDepthCamera::Capture(const mjModel* m, const mjData* d, hal::DepthImage* out) {
  const hal::DepthCameraConfig& c = config_;
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WB(d->xmat + 9 * body_id_);
  const Vec3 p_WB(d->xpos + 3 * body_id_);
  const Mat3 R_WC = R_WB * q_BC_.toRotationMatrix();
  const Vec3 p_WC = p_WB + R_WB * c.p_BC_m;
  // sigma(z) = k z^2 with k = frac_at_2m * 2 m / (2 m)^2 = frac_at_2m / 2 m.
  const double k_noise = c.noise ? c.noise_frac_at_2m / 2.0 : 0.0;
  const int n = c.width_px * c.height_px;
  for (int i = 0; i < n; ++i) {
    const Vec3& r_C = ray_C_[static_cast<std::size_t>(i)];
    const double r_norm = r_C.norm();
    const Vec3 dir_W = R_WC * (r_C / r_norm);
    double best = -1.0;
    for (int g : terrain_geoms_) {
      if (m->geom_type[g] != mjGEOM_PLANE) {
        // Bounding-sphere rejection before the exact test.
        const Vec3 to_centre = Vec3(d->geom_xpos + 3 * g) - p_WC;
        const double along = to_centre.dot(dir_W);
        const double rb = m->geom_rbound[g];
        if (along < -rb || to_centre.squaredNorm() - along * along > rb * rb) continue;
        if (best >= 0 && along - rb > best) continue;
      }
      const double x = mju_rayGeom(d->geom_xpos + 3 * g, d->geom_xmat + 9 * g, m->geom_size + 3 * g,
                                   p_WC.data(), dir_W.data(), m->geom_type[g]);
      if (x >= 0 && (best < 0 || x < best)) best = x;
    }
    double z = best < 0 ? 0.0 : best / r_norm;   // range along the unit ray -> depth along z_C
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

// SimDepthCamera: the depth camera of hal/depth_camera_config.h rendered by MuJoCo ray casts.
//
// One ray per pixel centre from the optical centre, intersected by mju_rayGeom (MuJoCo's own
// ray-geom test, the one mj_ray calls) with the terrain geoms only: the plane and the boxes of
// the world body. The robot never sees itself, by construction. Instead of every geom per ray,
// as mj_ray does, each terrain box is tested only against the rays of the pixel rectangle its
// bounding sphere projects to, which keeps a 160 x 90 frame cheap (docs/perception.md). The hit distance along the ray becomes depth
// along the optical axis; noise (sigma = k z^2, Gaussian), the range window and the 1 mm
// quantization follow.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include <mujoco/mujoco.h>

#include "hal/depth_camera_config.h"
#include "hal/depth_image.h"

namespace alphred::sim {

class SimDepthCamera {
 public:
  // Validates `config` (std::runtime_error naming the field) and finds the terrain geoms.
  // `body_id` is the body carrying the camera; `seed` its own noise stream.
  SimDepthCamera(const mjModel* m, const hal::DepthCameraConfig& config, int body_id, std::uint64_t seed);

  // True when a frame is due at simulated time t_s (the first at t = 0, then every 1 / rate).
  bool Due(double t_s) const { return t_s + 1e-9 >= next_capture_s_; }
  // Renders the frame seen from body pose (p_WB, R_WB) at time d->time into `out`; the
  // terrain's poses come from `d` (static: valid after any mj_forward / mj_step). Reads `d`
  // only. Allocation-free.
  void Capture(const mjModel* m, const mjData* d, const Vec3& p_WB_m, const Mat3& R_WB, hal::DepthImage* out);
  // Same, from the body's pose in d->xpos / d->xmat (as computed by mj_forward).
  void Capture(const mjModel* m, const mjData* d, hal::DepthImage* out);

  const hal::CameraIntrinsics& intrinsics() const { return intrinsics_; }
  const hal::DepthCameraConfig& config() const { return config_; }
  // R_BC of the mount: optical axis pitched `pitch_deg` below the body's +x axis.
  static Quat MountRotation(double pitch_deg);
  // Pinhole intrinsics of a config: f = (size / 2) / tan(fov / 2), principal point centred.
  static hal::CameraIntrinsics MakeIntrinsics(const hal::DepthCameraConfig& config);

 private:
  hal::DepthCameraConfig config_;
  hal::CameraIntrinsics intrinsics_;
  Quat q_BC_;
  int body_id_;
  bool PixelRect(const Vec3& c_C, double r, int* u0, int* u1, int* v0, int* v1) const;

  std::vector<int> terrain_geoms_;           // world-body geoms, sized once
  // Per pixel, sized once: unit ray in C, 1 / |r_C| (range -> depth), and per frame the ray
  // in W and the nearest hit's range (-1: none).
  std::vector<Vec3> ray_unit_C_;
  std::vector<double> inv_ray_norm_;
  std::vector<Vec3> dir_W_;
  std::vector<double> range_;
  double max_ray_norm_ = 1.0;
  double next_capture_s_ = 0.0;
  long sequence_ = 0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace alphred::sim

// A depth frame from the body-mounted camera (hal/depth_camera_config.h), as a RealSense
// driver delivers it: depth along the optical axis per pixel (0: no return), the pinhole
// intrinsics, the camera's pose in the body frame and the capture time.
//
// Camera frame C (OpenCV / RealSense convention): origin at the optical centre, z along the
// optical axis, x right, y down in the image. Pixel (u, v), u the column, v the row, has its
// centre on the ray  r_C = ((u + 0.5 - cx) / fx, (v + 0.5 - cy) / fy, 1)  and the point seen
// there is  p_C = depth * r_C.
#pragma once

#include <array>

#include "core/types.h"

namespace alphred::hal {

inline constexpr int kMaxDepthWidthPx = 320;
inline constexpr int kMaxDepthHeightPx = 180;
inline constexpr int kMaxDepthPixels = kMaxDepthWidthPx * kMaxDepthHeightPx;

struct CameraIntrinsics {
  int width_px = 0;
  int height_px = 0;
  double fx_px = 0.0, fy_px = 0.0;   // focal lengths, pixels
  double cx_px = 0.0, cy_px = 0.0;   // principal point, pixels (image centre: width / 2)
  double min_depth_m = 0.0;          // returns outside [min, max] read 0
  double max_depth_m = 0.0;

  // Ray through the centre of pixel (u, v), scaled to unit depth (z_C = 1).
  Vec3 RayC(int u, int v) const {
    return Vec3((u + 0.5 - cx_px) / fx_px, (v + 0.5 - cy_px) / fy_px, 1.0);
  }
};

// Fixed capacity (kMaxDepthPixels), so frames copy without allocating (~230 kB: hold them by
// reference or inside a heap-allocated owner, not on small stacks).
struct DepthImage {
  double t_s = -1.0;             // capture time, simulated seconds; < 0: no frame yet
  long sequence = 0;             // frames captured so far (1 for the first)
  CameraIntrinsics intrinsics;
  Vec3 p_BC_m = Vec3::Zero();    // optical centre in the body frame
  Quat q_BC = Quat::Identity();  // R_BC maps camera-frame vectors to the body frame
  std::array<float, kMaxDepthPixels> depth_m{};   // row-major: index v * width_px + u

  float Depth(int u, int v) const { return depth_m[static_cast<std::size_t>(v * intrinsics.width_px + u)]; }
};

}  // namespace alphred::hal

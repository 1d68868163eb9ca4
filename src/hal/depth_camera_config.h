// The simulated depth camera of the HAL (scenario `camera:` block, docs/perception.md): an Intel
// RealSense D435-class stereo depth sensor at the front of the body, looking forward-down.
//
// D435 figures: depth up to 1280 x 720 at up to 90 Hz, depth field of view ~87 x 58 deg,
// ideal range ~0.3-3 m (10 m max), RMS depth error < 2 % at 2 m, growing with the square of
// the depth (stereo: a constant sub-pixel disparity error). The default here is the 1280 x 720
// stream through the camera's x8 decimation filter, 160 x 90 pixels, at 30 Hz: one pixel spans
// ~0.55 deg, about one 2 cm map cell at 1.5 m, and 14 400 rays a frame keep the ray casts of
// the simulation and the map update small beside the 1 kHz physics (docs/perception.md).
#pragma once

#include "core/types.h"
#include "core/yaml_reader.h"
#include "hal/depth_image.h"

namespace alphred::hal {

struct DepthCameraConfig {
  bool enabled = false;                  // off unless the scenario asks: rays cost simulation time
  int width_px = 160;                    // at most kMaxDepthWidthPx (depth_image.h)
  int height_px = 90;                    // at most kMaxDepthHeightPx
  double hfov_deg = 87.0;                // horizontal field of view (D435 depth)
  double vfov_deg = 58.0;                // vertical field of view
  double rate_hz = 30.0;                 // frames per simulated second
  double min_depth_m = 0.2;              // closer returns are dropped (stereo blind zone)
  double max_depth_m = 4.0;              // farther returns are dropped
  // Depth noise: sigma(z) = noise_frac_at_2m * z^2 / 2 m (2 % at 2 m: 4 cm at 2 m, 1 cm at 1 m).
  bool noise = true;
  double noise_frac_at_2m = 0.02;
  double quantization_m = 0.001;         // depth unit of the D435 (1 mm); 0: none
  // Mount: optical centre in the body frame B, and the pitch of the optical axis below the
  // body's +x axis (the robot is radially symmetric; +x is its front). Default: just ahead of
  // the body cylinder (radius 0.16 m) at the hip plane, pitched 45 deg down, so that at the
  // nominal 0.4 m base height the vertical field (45 +- 29 deg) sees flat ground from 0.29 m
  // to 1.56 m ahead of the body origin.
  Vec3 p_BC_m = Vec3(0.17, 0.0, 0.0);
  double pitch_deg = 45.0;
};

// `camera:` by key and range: its presence switches the camera on unless `enabled: false`;
// rate_hz at most max_rate_hz (one frame per loop tick).
DepthCameraConfig ReadDepthCameraConfig(const YamlMap& m, double max_rate_hz);

}  // namespace alphred::hal

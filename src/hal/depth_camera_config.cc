#include "hal/depth_camera_config.h"

#include "core/yaml_values.h"

namespace alphred::hal {

using yaml::CheckEach, yaml::NonNegative, yaml::Num, yaml::PositiveAtMost;

DepthCameraConfig ReadDepthCameraConfig(const YamlMap& m, double max_rate_hz) {
  DepthCameraConfig c;
  c.enabled = m.Bool("enabled", true);
  c.width_px = m.Int("width_px", c.width_px);
  m.CheckRange("width_px", c.width_px, 1, kMaxDepthWidthPx);
  c.height_px = m.Int("height_px", c.height_px);
  m.CheckRange("height_px", c.height_px, 1, kMaxDepthHeightPx);
  c.hfov_deg = m.Double("hfov_deg", c.hfov_deg);
  m.CheckRange("hfov_deg", c.hfov_deg, 1.0, 170.0);
  c.vfov_deg = m.Double("vfov_deg", c.vfov_deg);
  m.CheckRange("vfov_deg", c.vfov_deg, 1.0, 170.0);
  c.rate_hz = PositiveAtMost(m, "rate_hz", c.rate_hz, max_rate_hz);
  c.min_depth_m = NonNegative(m, "min_depth_m", c.min_depth_m, 100.0);
  c.max_depth_m = PositiveAtMost(m, "max_depth_m", c.max_depth_m, 100.0);
  if (!(c.max_depth_m > c.min_depth_m))
    m.Fail("max_depth_m", "must exceed min_depth_m = " + Num(c.min_depth_m) + ", got " + Num(c.max_depth_m));
  c.noise = m.Bool("noise", c.noise);
  c.noise_frac_at_2m = NonNegative(m, "noise_frac_at_2m", c.noise_frac_at_2m, 1.0);
  c.quantization_m = NonNegative(m, "quantization_m", c.quantization_m, 1.0);
  const auto p = m.Doubles<3>("pos_B_m", {c.p_BC_m.x(), c.p_BC_m.y(), c.p_BC_m.z()});
  CheckEach(m, "pos_B_m", p, 2.0);   // on the robot
  c.p_BC_m = Vec3(p[0], p[1], p[2]);
  c.pitch_deg = m.Double("pitch_deg", c.pitch_deg);
  m.CheckRange("pitch_deg", c.pitch_deg, -90.0, 90.0);
  m.Finish();
  return c;
}

}  // namespace alphred::hal

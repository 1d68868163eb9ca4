#include "hal/sensor_config.h"

#include "core/yaml_values.h"

namespace alphred::hal {

using yaml::NonNegative, yaml::Num, yaml::PositiveAtMost;

SensorConfig ReadSensorConfig(const YamlMap& m, double max_latency_s) {
  SensorConfig c;
  c.latency_s = m.Double("latency_s", c.latency_s);
  m.CheckRange("latency_s", c.latency_s, 0.0, max_latency_s);
  c.imu_noise = m.Bool("imu_noise", c.imu_noise);
  // Noise far beyond any IMU's datasheet (x100 and more) only tests the filter's arithmetic.
  c.gyro_noise_radps = NonNegative(m, "gyro_noise_radps", c.gyro_noise_radps, 1.0);
  c.accel_noise_mps2 = NonNegative(m, "accel_noise_mps2", c.accel_noise_mps2, 10.0);
  c.gyro_bias_walk_radps = NonNegative(m, "gyro_bias_walk_radps", c.gyro_bias_walk_radps, 0.1);
  c.accel_bias_walk_mps2 = NonNegative(m, "accel_bias_walk_mps2", c.accel_bias_walk_mps2, 1.0);
  c.gyro_bias_init_radps = NonNegative(m, "gyro_bias_init_radps", c.gyro_bias_init_radps, 0.5);
  c.accel_bias_init_mps2 = NonNegative(m, "accel_bias_init_mps2", c.accel_bias_init_mps2, 5.0);
  c.encoder_quantization = m.Bool("encoder_quantization", c.encoder_quantization);
  c.encoder_resolution_rad = PositiveAtMost(m, "encoder_resolution_rad", c.encoder_resolution_rad, 0.1);
  c.contact_threshold_n = PositiveAtMost(m, "contact_threshold_n", c.contact_threshold_n, 1000.0);
  c.contact_delay_s = NonNegative(m, "contact_delay_s", c.contact_delay_s);
  // The switch's delay line holds 199 ticks of 1 ms (sim/contact_switch.h).
  m.CheckRange("contact_delay_s", c.contact_delay_s, 0.0, 0.199);
  c.contact_touchdown_delay_s = NonNegative(m, "contact_touchdown_delay_s", c.contact_touchdown_delay_s);
  m.CheckRange("contact_touchdown_delay_s", c.contact_touchdown_delay_s, 0.0, 1.0);
  c.contact_false_swing_fraction = m.Double("contact_false_swing_fraction", c.contact_false_swing_fraction);
  m.CheckRange("contact_false_swing_fraction", c.contact_false_swing_fraction, 0.0, 1.0);
  c.contact_false_pulse_s = NonNegative(m, "contact_false_pulse_s", c.contact_false_pulse_s);
  m.CheckRange("contact_false_pulse_s", c.contact_false_pulse_s, 0.0, 1.0);
  c.contact_false_pulse_start_s = m.Doubles<2>("contact_false_pulse_start_s", c.contact_false_pulse_start_s);
  const auto [lo, hi] = c.contact_false_pulse_start_s;
  if (!(lo >= 0.0 && hi >= lo && hi <= 10.0))
    m.Fail("contact_false_pulse_start_s",
           "expected [lo, hi] seconds with 0 <= lo <= hi <= 10, got [" + Num(lo) + ", " + Num(hi) + "]");
  // IR range sensors (manipulation, docs/manipulation.md): voltage noise up to 0.5 V.
  c.ir_noise = m.Bool("ir_noise", c.ir_noise);
  c.ir_noise_v = NonNegative(m, "ir_noise_v", c.ir_noise_v, 0.5);
  m.Finish();
  return c;
}

}  // namespace alphred::hal

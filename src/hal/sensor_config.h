// What the sensors of a robot look like, for the simulated HAL (scenario `sensors:` block).
// Defaults are realistic (noise on); a scenario switches parts off.
#pragma once

#include <array>

#include "core/yaml_reader.h"

namespace alphred::hal {

struct SensorConfig {
  // The sensor link's latency: the stack sees each frame this long after it was measured
  // (0 to 0.5 s; the same delay line as the `delay stream: sensors` fault, runtime/faults.h).
  double latency_s = 0.0;
  // IMU: white noise densities and bias random walk of a typical MEMS IMU (BMI088 class).
  bool imu_noise = true;
  double gyro_noise_radps = 0.003;          // white noise std per sample at 1 kHz
  double accel_noise_mps2 = 0.03;           // white noise std per sample at 1 kHz
  double gyro_bias_walk_radps = 2e-5;       // bias random-walk std per sample
  double accel_bias_walk_mps2 = 2e-4;
  double gyro_bias_init_radps = 0.002;      // std of the initial bias
  double accel_bias_init_mps2 = 0.02;
  // Joint encoders: 14-bit absolute on the output (2 pi / 16384 rad steps).
  bool encoder_quantization = true;
  double encoder_resolution_rad = 6.283185307179586 / 16384.0;
  // Foot contact switch: closes above threshold_n (D 4.3.5, ~10 N), reported after delay_s
  // (the ADC and bus latency: it shifts both edges, closing and opening).
  double contact_threshold_n = 10.0;
  double contact_delay_s = 0.005;
  // Faults of D 4.3.5's switch, off by default (docs/sensors.md):
  // extra delay on closing only (a stiff rubber case that must compress further before the
  // switch closes), on top of contact_delay_s; a closure shorter than it is never reported.
  double contact_touchdown_delay_s = 0.0;
  // False closures during swings (the foot's own inertia compresses the rubber in a fast
  // swing): this fraction of swings, drawn per swing from the seed, gets one pulse of
  // contact_false_pulse_s starting uniformly in contact_false_pulse_start_s after the
  // reported liftoff. A swing that ends before its pulse starts gets none.
  double contact_false_swing_fraction = 0.0;
  double contact_false_pulse_s = 0.02;
  std::array<double, 2> contact_false_pulse_start_s{0.02, 0.2};   // [earliest, latest]
  // GP2Y0A21YK IR range sensors (sim/ir_range_sensor.h): white noise on the output voltage,
  // std per reading (the datasheet's output ripple is of this order; 0.01 V is 1 mm at 15 cm,
  // 2 cm at 80 cm through the curve's slope).
  bool ir_noise = true;
  double ir_noise_v = 0.01;
};

// `sensors:` by key and range; latency_s at most max_latency_s (the stack's delay line).
SensorConfig ReadSensorConfig(const YamlMap& m, double max_latency_s);

}  // namespace alphred::hal

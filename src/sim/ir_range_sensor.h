// The Sharp GP2Y0A21YK infrared range sensor (D 5.1) on each manipulation end-effector, as the
// robot sees it: an analog voltage that depends on the distance to the first surface along its
// ray (MuJoCo's mj_ray), sampled once per measurement period (38.3 ms, ~26 Hz) and held in
// between, with voltage noise, converted to metres through the datasheet's curve.
//
// Voltage curve (datasheet "analog output voltage vs distance", white paper, typical):
//   d >= d_peak:  V(d) = a / (d + b), a and b through (0.10 m, 2.30 V) and (0.80 m, 0.40 V);
//   d <  d_peak:  V(d) = V(d_peak) d / d_peak    (the fold-back: the curve rises to its peak
//                 near 7 cm and falls towards 0 V at contact).
// The robot's conversion inverts the first branch, d = a / V - b, and keeps it only inside the
// datasheet's window [min_range_m, max_range_m] (else -1). So a surface closer than d_peak reads
// farther than it is (5 cm reads 11.7 cm): the fold-back the placement avoids
// (docs/manipulation.md "IR sensor"). The fit undershoots the datasheet's ~3.1 V peak by 7 %.
#pragma once

#include <random>

#include <mujoco/mujoco.h>

#include "model/robot_parts.h"

namespace alphred::sim {

struct Gp2y0a21ykCurve {
  // Datasheet anchor points (typical curve, white paper) and the peak's distance.
  double near_m = 0.10, near_v = 2.30;
  double far_m = 0.80, far_v = 0.40;
  double peak_m = 0.07;

  double a_vm() const { return near_v * (near_m + b_m()); }
  double b_m() const { return (far_v * far_m - near_v * near_m) / (near_v - far_v); }
  // Output voltage for a surface at distance_m (>= 0); a ray with no hit is infinitely far: 0 V.
  double Voltage(double distance_m) const;
  // The robot's conversion: distance from voltage on the curve's far branch, or -1 outside
  // [min_range_m, max_range_m] (and for V <= 0).
  double Range(double voltage_v, double min_range_m, double max_range_m) const;
};

class IrRangeSensor {
 public:
  // `site` the sensor's MJCF site (ray along its z), `exclude_body` its own body (the tool).
  // noise_v: std of the voltage noise, V (0: none); `seed` its own noise stream.
  IrRangeSensor(const IrSensors& config, int site, int exclude_body, double noise_v, unsigned long long seed);

  // Samples a new reading when one is due at time t_s (k period_s, k = 0, 1, ...), from the
  // site's pose in `d`; returns the held reading (m, or -1). No allocation.
  double Update(const mjModel* m, const mjData* d, double t_s);
  double reading_m() const { return reading_m_; }
  // The true distance along the ray at the last sample (-1: no hit), for tests.
  double last_true_distance_m() const { return true_m_; }

 private:
  IrSensors config_;
  Gp2y0a21ykCurve curve_;
  int site_ = -1, exclude_body_ = -1;
  double noise_v_ = 0.0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  long next_sample_ = 0;   // index k of the next sample time k period_s
  double reading_m_ = -1.0;
  double true_m_ = -1.0;
};

}  // namespace alphred::sim

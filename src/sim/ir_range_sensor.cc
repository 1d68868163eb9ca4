#include "sim/ir_range_sensor.h"

#include <cmath>

namespace alphred::sim {

double Gp2y0a21ykCurve::Voltage(double distance_m) const {
  if (!(distance_m >= 0.0) || std::isinf(distance_m)) return 0.0;
  if (distance_m >= peak_m) return a_vm() / (distance_m + b_m());
  return a_vm() / (peak_m + b_m()) * distance_m / peak_m;   // the fold-back below the peak
}

double Gp2y0a21ykCurve::Range(double voltage_v, double min_range_m, double max_range_m) const {
  if (!(voltage_v > 0.0)) return -1.0;
  const double d = a_vm() / voltage_v - b_m();
  return (d >= min_range_m && d <= max_range_m) ? d : -1.0;
}

IrRangeSensor::IrRangeSensor(const IrSensors& config, int site, int exclude_body, double noise_v,
                             unsigned long long seed)
    : config_(config), site_(site), exclude_body_(exclude_body), noise_v_(noise_v), rng_(seed) {}

double IrRangeSensor::Update(const mjModel* m, const mjData* d, double t_s) {
  // Sample k is due at k period_s; a tick that crosses several (a long tick) takes one sample.
  if (t_s + 1e-12 < next_sample_ * config_.period_s) return reading_m_;
  while (next_sample_ * config_.period_s <= t_s + 1e-12) ++next_sample_;
  const mjtNum* p = d->site_xpos + 3 * site_;
  const mjtNum* R = d->site_xmat + 9 * site_;
  const mjtNum dir[3] = {R[2], R[5], R[8]};   // the site's z axis in the world
  int geom = -1;
  // Terrain is boxes only (sim/terrain.h): MuJoCo 2.2.2's height-field ray hits are not needed.
  const mjtNum dist = mj_ray(m, d, p, dir, nullptr, 1, exclude_body_, &geom);
  true_m_ = dist >= 0 ? dist : -1.0;
  double v = curve_.Voltage(dist >= 0 ? dist : INFINITY);
  if (noise_v_ > 0.0) v += noise_v_ * normal_(rng_);
  reading_m_ = curve_.Range(v, config_.min_range_m, config_.max_range_m);
  return reading_m_;
}

}  // namespace alphred::sim

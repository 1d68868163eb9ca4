// Smooth time scalings for moves between two poses.
#pragma once

#include <cmath>
#include <numbers>

namespace alphred {

// 0 -> 1 over s in [0, 1] with zero slope at both ends: (1 - cos(pi s)) / 2, clamped outside.
inline double CosineRamp(double s) { return s <= 0.0 ? 0.0 : (s >= 1.0 ? 1.0 : 0.5 * (1.0 - std::cos(std::numbers::pi * s))); }

// d CosineRamp / ds: (pi / 2) sin(pi s) inside (0, 1), 0 outside (where the ramp is flat). A
// move over T seconds at s = t / T has the rate CosineRampRate(s) / T.
inline double CosineRampRate(double s) {
  return s <= 0.0 || s >= 1.0 ? 0.0 : 0.5 * std::numbers::pi * std::sin(std::numbers::pi * s);
}

}  // namespace alphred

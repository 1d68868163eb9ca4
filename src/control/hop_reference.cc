#include "control/hop_reference.h"

#include <algorithm>
#include <cmath>

namespace alphred {
namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

double HopTakeoffSpeed(double flight_s, double gravity_mps2) { return 0.5 * gravity_mps2 * flight_s; }

HopVertical HopVerticalAt(const LegPhase& phase, double stance_s, double flight_s, double gravity_mps2) {
  const double v0 = HopTakeoffSpeed(flight_s, gravity_mps2);
  HopVertical h;
  if (phase.in_stance) {
    const double tau = std::clamp(phase.elapsed_s, 0.0, stance_s);
    const double w = kPi / stance_s;
    h.vz_mps = -v0 * std::cos(w * tau);
    h.dz_m = -(v0 / w) * std::sin(w * tau);
    h.az_mps2 = v0 * w * std::sin(w * tau);
  } else {
    const double tau = std::clamp(phase.elapsed_s, 0.0, flight_s);
    h.vz_mps = v0 - gravity_mps2 * tau;
    h.dz_m = v0 * tau - 0.5 * gravity_mps2 * tau * tau;
    h.az_mps2 = -gravity_mps2;
  }
  return h;
}

}  // namespace alphred

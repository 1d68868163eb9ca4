#include "control/swing_trajectory.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/check.h"

namespace alphred {

double SwingTrajectory::ApexRise() const {
  const double dz = p_final_m.z() - p_initial_m.z();
  return std::max(dz + step_height_m, step_height_m);
}

SwingSample SwingTrajectory::Evaluate(double tau_s) const {
  ALPHRED_CHECK(duration_s > 0.0, "swing duration must be > 0");
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  SwingSample out;
  if (tau_s <= 0.0) {
    out.p_m = p_initial_m;
    return out;
  }
  if (tau_s >= duration_s) {
    out.p_m = p_final_m;
    return out;
  }
  const double T = duration_s;
  const double s = kTwoPi * tau_s / T;
  const double sd = kTwoPi / T;
  const double sn = std::sin(s), cs = std::cos(s);
  const Vec3 dp = p_final_m - p_initial_m;
  // D (4.3)
  out.p_m.head<2>() = p_initial_m.head<2>() + dp.head<2>() * ((s - sn) / kTwoPi);
  out.v_mps.head<2>() = dp.head<2>() * ((1.0 - cs) / T);
  out.a_mps2.head<2>() = dp.head<2>() * (kTwoPi * sn / (T * T));
  // D (4.4)
  const double H = ApexRise();
  double A;
  if (s < std::numbers::pi) {
    A = H;
    out.p_m.z() = p_initial_m.z() + H * 0.5 * (1.0 - cs);
  } else {
    A = p_initial_m.z() + H - p_final_m.z();
    out.p_m.z() = p_final_m.z() + A * 0.5 * (1.0 - cs);
  }
  out.v_mps.z() = 0.5 * A * sn * sd;
  out.a_mps2.z() = 0.5 * A * cs * sd * sd;
  return out;
}

}  // namespace alphred

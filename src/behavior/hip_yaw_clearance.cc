#include "behavior/hip_yaw_clearance.h"

#include <algorithm>

namespace alphred {

double RadialFromHipYawAxisM(const LegKinematics& kin, int limb, const Vec3& p_BF_m) {
  return (kin.R_BL(limb).transpose() * (p_BF_m - kin.p_BH(limb))).x();
}

double MaxShiftFraction(const LegKinematics& kin, int limb, const Vec3& p_BF_m, const Vec3& d_B_m,
                        double min_radial_m) {
  const double x0 = RadialFromHipYawAxisM(kin, limb, p_BF_m);
  const Vec3 d_xy(d_B_m.x(), d_B_m.y(), 0.0);
  const double slope = (kin.R_BL(limb).transpose() * d_xy).x();   // x_L falls by slope per unit s
  if (slope <= 0.0) return 1.0;   // the travel moves the foot outward or along the plane
  if (x0 <= min_radial_m) return 0.0;
  return std::clamp((x0 - min_radial_m) / slope, 0.0, 1.0);
}

}  // namespace alphred

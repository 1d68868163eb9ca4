#include "behavior/leg_clearance.h"

#include <cmath>
#include <limits>

namespace alphred {

LegPoints LegPointsInWorld(const RobotModel& model, int limb, const Vec3& q_rad, const Vec3& p_WB_m, const Mat3& R_WB) {
  const LegKinematics& kin = model.kinematics();
  const LinkLengths& l = model.link_lengths;
  const double c1 = std::cos(q_rad.x()), s1 = std::sin(q_rad.x());
  const double rho_k = l.yaw_to_pitch_m + l.femur_m * std::cos(q_rad.y());
  const Vec3 pitch_L(l.yaw_to_pitch_m * c1, l.yaw_to_pitch_m * s1, 0.0);
  const Vec3 knee_L(rho_k * c1, rho_k * s1, -l.femur_m * std::sin(q_rad.y()));
  auto to_W = [&](const Vec3& p_L) { return Vec3(p_WB_m + R_WB * (kin.p_BH(limb) + kin.R_BL(limb) * p_L)); };
  LegPoints p;
  p.hip_W_m = to_W(Vec3::Zero());
  p.pitch_W_m = to_W(pitch_L);
  p.knee_W_m = to_W(knee_L);
  p.foot_W_m = p_WB_m + R_WB * kin.FootPosition(limb, q_rad);
  return p;
}

double LegClearance(const RobotModel& model, const LegEnvelope& envelope, int limb, const Vec3& q_rad,
                    const Vec3& p_WB_m, const Mat3& R_WB, const KnownTerrain& terrain) {
  double clearance = std::numeric_limits<double>::infinity();
  if (terrain.empty()) return clearance;
  const LegPoints p = LegPointsInWorld(model, limb, q_rad, p_WB_m, R_WB);
  for (int k = 0; k < terrain.count; ++k) {
    const KnownBox& b = terrain.boxes[k];
    clearance = std::fmin(clearance, SegmentBoxDistance(p.hip_W_m, p.pitch_W_m, b) - envelope.yaw_link_radius_m);
    clearance = std::fmin(clearance, SegmentBoxDistance(p.pitch_W_m, p.knee_W_m, b) - envelope.femur_radius_m);
    clearance = std::fmin(clearance, SegmentBoxDistance(p.knee_W_m, p.foot_W_m, b) - envelope.tibia_radius_m);
    clearance = std::fmin(clearance, PointBoxDistance(p.foot_W_m, b) - model.foot_radius_m);
  }
  return clearance;
}

}  // namespace alphred

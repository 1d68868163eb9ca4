#include "task/tip_margin.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace alphred::task {

Vec3 RobotComB(const RobotModel& params, const std::array<Vec3, kNumLimbs>& q_rad, double* mass_kg) {
  Vec3 sum = Vec3::Zero();   // kg m
  double m = params.body_mass_kg;   // at B's origin (robots/generate.py: the body's inertial)
  if (const Casters* c = params.casters()) {
    // The balls' height does not move the ground point; only their ring positions count.
    for (int k = 0; k < c->count; ++k) {
      const double a = 2.0 * std::numbers::pi * k / c->count;
      sum += c->ball_mass_kg * c->ring_radius_m * Vec3(std::cos(a), std::sin(a), 0.0);
      m += c->ball_mass_kg;
    }
  }
  const LinkLengths& l = params.link_lengths;
  const Wings* wings = params.wings();
  const LegKinematics& kin = params.kinematics();
  for (int i = 0; i < kNumLimbs; ++i) {
    const Vec3& q = q_rad[i];
    const double c1 = std::cos(q[0]), s1 = std::sin(q[0]);
    const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
    const double c23 = std::cos(q[1] + q[2]), s23 = std::sin(q[1] + q[2]);
    // A point at radial distance rho and height z in the leg's plane (leg_kinematics.h), in B.
    auto at = [&](double rho, double z) { return Vec3(kin.p_BH(i) + kin.R_BL(i) * Vec3(rho * c1, rho * s1, z)); };
    const double knee_rho = l.yaw_to_pitch_m + l.femur_m * c2, knee_z = -l.femur_m * s2;
    sum += params.yaw_link.mass_kg * at(params.yaw_link.com_m.x(), 0.0);
    sum += params.femur.mass_kg * at(l.yaw_to_pitch_m + params.femur.com_m.x() * c2, -params.femur.com_m.x() * s2);
    sum += params.tibia.mass_kg * at(knee_rho + params.tibia.com_m.x() * c23, knee_z - params.tibia.com_m.x() * s23);
    m += params.yaw_link.mass_kg + params.femur.mass_kg + params.tibia.mass_kg;
    if (wings != nullptr && wings->on_limb[i]) {
      // Two wings, each with its CoM com_m.x() along the tibia from the foot centre.
      const double x = l.tibia_m + wings->link.com_m.x();
      sum += 2.0 * wings->link.mass_kg * at(knee_rho + x * c23, knee_z - x * s23);
      m += 2.0 * wings->link.mass_kg;
    }
  }
  *mass_kg = m;
  return sum / m;
}

double CasterTipMarginM(const RobotModel& params, const std::array<Vec3, kNumLimbs>& q_rad, const Vec3& p_box_B_m,
                        double box_mass_kg) {
  const Casters* c = params.casters();
  if (c == nullptr || c->count < 3) return -std::numeric_limits<double>::infinity();
  double m_robot = 0.0;
  const Vec3 com_robot = RobotComB(params, q_rad, &m_robot);
  const double m_box = std::max(0.0, box_mass_kg);
  const Vec3 com = (m_robot * com_robot + m_box * p_box_B_m) / (m_robot + m_box);
  // The casters' regular polygon: each edge between balls k and k+1, its inward normal.
  double margin = std::numeric_limits<double>::infinity();
  for (int k = 0; k < c->count; ++k) {
    const double a0 = 2.0 * std::numbers::pi * k / c->count, a1 = 2.0 * std::numbers::pi * (k + 1) / c->count;
    const Vec2 p0(c->ring_radius_m * std::cos(a0), c->ring_radius_m * std::sin(a0));
    const Vec2 p1(c->ring_radius_m * std::cos(a1), c->ring_radius_m * std::sin(a1));
    const Vec2 e = (p1 - p0).normalized();
    const Vec2 inward(-e.y(), e.x());   // counter-clockwise polygon: the inside is to the left
    margin = std::min(margin, inward.dot(com.head<2>() - p0));
  }
  return margin;
}

}  // namespace alphred::task

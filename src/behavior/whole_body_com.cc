#include "behavior/whole_body_com.h"

#include "model/leg_kinematics.h"

namespace alphred {
namespace {

Mat3 Rz(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }
Mat3 Ry(double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); }

}  // namespace

WholeBodyCom::WholeBodyCom(const RobotModel& params)
    : kin_(params.kinematics()),
      l0_(params.link_lengths.yaw_to_pitch_m),
      l1_(params.link_lengths.femur_m),
      l2_(params.link_lengths.tibia_m),
      total_mass_kg_(params.total_mass_kg),
      yaw_(params.yaw_link),
      femur_(params.femur),
      tibia_(params.tibia) {
  if (const Wings* w = params.wings()) {
    // Stowed (w = 0) both wings lie along the tibia from the foot centre (l2, 0, 0).
    const double m_w = 2.0 * w->link.mass_kg;
    const Vec3 c_w = Vec3(l2_, 0.0, 0.0) + w->link.com_m;
    tibia_.com_m = (tibia_.mass_kg * tibia_.com_m + m_w * c_w) / (tibia_.mass_kg + m_w);
    tibia_.mass_kg += m_w;
  }
}

Vec3 WholeBodyCom::LimbMoment(int limb, const Vec3& q) const {
  const Mat3 R0 = kin_.R_BL(limb) * Rz(q[0]);
  const Mat3 R1 = R0 * Ry(q[1]);
  const Mat3 R2 = R1 * Ry(q[2]);
  const Vec3 o0 = kin_.p_BH(limb);
  const Vec3 o1 = o0 + R0 * Vec3(l0_, 0.0, 0.0);
  const Vec3 o2 = o1 + R1 * Vec3(l1_, 0.0, 0.0);
  return yaw_.mass_kg * (o0 + R0 * yaw_.com_m) + femur_.mass_kg * (o1 + R1 * femur_.com_m) +
         tibia_.mass_kg * (o2 + R2 * tibia_.com_m);
}

Vec3 WholeBodyCom::InBody(const JointVector& q) const {
  Vec3 moment = Vec3::Zero();   // the body's own CoM is at B's origin (robots/generate.py)
  for (int i = 0; i < kNumLimbs; ++i) moment += LimbMoment(i, q.segment<3>(3 * i));
  return moment / total_mass_kg_;
}

}  // namespace alphred

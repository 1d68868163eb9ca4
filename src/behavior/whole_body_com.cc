#include "behavior/whole_body_com.h"

#include <Eigen/Geometry>

namespace alphred {
namespace {

Mat3 Rz(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }
Mat3 Ry(double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); }

}  // namespace

Vec3 WholeBodyComB(const RobotModel& model, const JointVector& q_rad, const std::array<double, kNumLimbs>& wing_rad) {
  const LinkLengths& l = model.link_lengths;
  const Wings* wings = model.wings();
  double m_total = model.body_mass_kg;
  Vec3 moment = Vec3::Zero();   // sum m_i c_i; the body's CoM is its origin
  auto add = [&](double m, const Vec3& c) {
    m_total += m;
    moment += m * c;
  };
  for (int i = 0; i < kNumLimbs; ++i) {
    const Vec3 q = q_rad.segment<3>(3 * i);
    const Mat3 R_yaw = Rz(model.limbs[i].limb_angle_rad) * Rz(q[0]);
    const Mat3 R_fem = R_yaw * Ry(q[1]);
    const Mat3 R_tib = R_fem * Ry(q[2]);
    const Vec3& h = model.limbs[i].hip_pos_B_m;
    const Vec3 o_fem = h + R_yaw * Vec3(l.yaw_to_pitch_m, 0, 0);
    const Vec3 o_tib = o_fem + R_fem * Vec3(l.femur_m, 0, 0);
    add(model.yaw_link.mass_kg, h + R_yaw * model.yaw_link.com_m);
    add(model.femur.mass_kg, o_fem + R_fem * model.femur.com_m);
    add(model.tibia.mass_kg, o_tib + R_tib * model.tibia.com_m);
    if (wings != nullptr && wings->On(i)) {
      const Vec3 foot = o_tib + R_tib * Vec3(l.tibia_m, 0, 0);
      add(wings->link.mass_kg, foot + R_tib * Rz(wing_rad[i]) * wings->link.com_m);
      add(wings->link.mass_kg, foot + R_tib * Rz(-wing_rad[i]) * wings->link.com_m);
    }
  }
  return moment / m_total;
}

}  // namespace alphred

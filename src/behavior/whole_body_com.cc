#include "behavior/whole_body_com.h"


#include <Eigen/Geometry>

namespace alphred {
namespace {

Mat3 Rz(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }
Mat3 Ry(double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); }

double LimbMass(const RobotModel& model, int limb) {
  const Wings* wings = model.wings();
  const double m_wings = wings != nullptr && wings->On(limb) ? 2.0 * wings->link.mass_kg : 0.0;
  return model.yaw_link.mass_kg + model.femur.mass_kg + model.tibia.mass_kg + m_wings;
}

}  // namespace

Vec3 LimbMassMomentB(const RobotModel& model, int i, const Vec3& q, double wing_rad) {
  const LinkLengths& l = model.link_lengths;
  const Mat3 R_yaw = Rz(model.limbs[i].limb_angle_rad) * Rz(q[0]);
  const Mat3 R_fem = R_yaw * Ry(q[1]);
  const Mat3 R_tib = R_fem * Ry(q[2]);
  const Vec3& h = model.limbs[i].hip_pos_B_m;
  const Vec3 o_fem = h + R_yaw * Vec3(l.yaw_to_pitch_m, 0, 0);
  const Vec3 o_tib = o_fem + R_fem * Vec3(l.femur_m, 0, 0);
  Vec3 moment = model.yaw_link.mass_kg * (h + R_yaw * model.yaw_link.com_m) +
                model.femur.mass_kg * (o_fem + R_fem * model.femur.com_m) +
                model.tibia.mass_kg * (o_tib + R_tib * model.tibia.com_m);
  const Wings* wings = model.wings();
  if (wings != nullptr && wings->On(i)) {
    const Vec3 foot = o_tib + R_tib * Vec3(l.tibia_m, 0, 0);
    moment += wings->link.mass_kg * (foot + R_tib * Rz(wing_rad) * wings->link.com_m);
    moment += wings->link.mass_kg * (foot + R_tib * Rz(-wing_rad) * wings->link.com_m);
  }
  return moment;
}

Vec3 WholeBodyComB(const RobotModel& model, const JointVector& q_rad, const std::array<double, kNumLimbs>& wing_rad) {
  double m_total = model.body_mass_kg;   // the body's CoM is its origin
  Vec3 moment = Vec3::Zero();
  // The caster balls (their own bodies on ball joints) on a ring centred under the origin: no
  // horizontal moment; their centres lie a caster radius above the ground when the body sits
  // on them, i.e. (caster pose height - radius) below the origin (robots/generate.py).
  if (const Casters* c = model.casters()) {
    const double m_c = c->count * c->ball_mass_kg;
    m_total += m_c;
    moment.z() -= m_c * (model.mode_pose(ModePoseId::kCaster).base_height_m - c->radius_m);
  }
  for (int i = 0; i < kNumLimbs; ++i) {
    m_total += LimbMass(model, i);
    moment += LimbMassMomentB(model, i, q_rad.segment<3>(3 * i), wing_rad[i]);
  }
  return moment / m_total;
}

}  // namespace alphred

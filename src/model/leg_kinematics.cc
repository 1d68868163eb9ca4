#include "model/leg_kinematics.h"

#include <cmath>

namespace alphred {
namespace {

// Below this distance (m) a direction is undetermined: on the yaw axis (q1 free) or at the
// hip-pitch axis (q2 free). 1e-9 m is far below any foot placement the planner asks for.
constexpr double kDegenerateM = 1e-9;

double WrapPi(double a) {
  while (a > M_PI) a -= 2.0 * M_PI;
  while (a <= -M_PI) a += 2.0 * M_PI;
  return a;
}

}  // namespace

const char* ToString(IkStatus status) {
  switch (status) {
    case IkStatus::kOk: return "ok";
    case IkStatus::kUnreachable: return "unreachable";
    case IkStatus::kJointLimit: return "joint_limit";
  }
  return "unknown";
}

const char* ToString(LegKinematicsKind kind) {
  switch (kind) {
    case LegKinematicsKind::kHipYawPitchKnee: return "hip_yaw_pitch_knee";
  }
  return "unknown";
}

LegKinematics::LegKinematics(const std::array<LimbGeometry, kNumLimbs>& limbs, const JointLimits& limits)
    : limits_(limits) {
  for (int i = 0; i < kNumLimbs; ++i) {
    R_BL_[i] = Eigen::AngleAxisd(limbs[i].limb_angle_rad, Vec3::UnitZ()).toRotationMatrix();
    p_BH_[i] = limbs[i].hip_pos_B_m;
  }
}

bool LegKinematics::ClampToLimits(const Vec3& q, Vec3* q_out) const {
  bool within = true;
  for (int j = 0; j < kJointsPerLimb; ++j) {
    const JointRange& range = limits_.Limb(j);
    within = within && range.Contains(q[j]);
    (*q_out)[j] = range.Clamp(q[j]);
  }
  return within;
}

HipYawLegKinematics::HipYawLegKinematics(const LinkLengths& lengths,
                                         const std::array<LimbGeometry, kNumLimbs>& limbs,
                                         const JointLimits& limits)
    : LegKinematics(limbs, limits),
      l0_(lengths.yaw_to_pitch_m),
      l1_(lengths.femur_m),
      l2_(lengths.tibia_m) {}

Vec3 HipYawLegKinematics::FootPositionLimb(const Vec3& q) const {
  const double q23 = q[1] + q[2];
  const double rho = l0_ + l1_ * std::cos(q[1]) + l2_ * std::cos(q23);
  const double z = -(l1_ * std::sin(q[1]) + l2_ * std::sin(q23));
  return Vec3(rho * std::cos(q[0]), rho * std::sin(q[0]), z);
}

// With a = l1 s2 + l2 s23 and b = l1 c2 + l2 c23 (rho = l0 + b, z = -a):
//   drho/dq2 = -a, drho/dq3 = -l2 s23, dz/dq2 = -b, dz/dq3 = -l2 c23.
Mat3 HipYawLegKinematics::JacobianLimb(const Vec3& q) const {
  const double c1 = std::cos(q[0]), s1 = std::sin(q[0]);
  const double s2 = std::sin(q[1]), c2 = std::cos(q[1]);
  const double s23 = std::sin(q[1] + q[2]), c23 = std::cos(q[1] + q[2]);
  const double a = l1_ * s2 + l2_ * s23;
  const double b = l1_ * c2 + l2_ * c23;
  const double rho = l0_ + b;
  const double e = l2_ * s23, f = l2_ * c23;
  Mat3 J_L;
  J_L << -rho * s1, -a * c1, -e * c1,
          rho * c1, -a * s1, -e * s1,
          0.0,      -b,      -f;
  return J_L;
}

// Time derivative of each column above: adot = l1 c2 qd2 + l2 c23 qd23,
// bdot = rhodot = -(l1 s2 qd2 + l2 s23 qd23), edot = f qd23, fdot = -e qd23.
Mat3 HipYawLegKinematics::JacobianDotLimb(const Vec3& q, const Vec3& qd) const {
  const double c1 = std::cos(q[0]), s1 = std::sin(q[0]);
  const double s2 = std::sin(q[1]), c2 = std::cos(q[1]);
  const double s23 = std::sin(q[1] + q[2]), c23 = std::cos(q[1] + q[2]);
  const double qd1 = qd[0], qd2 = qd[1], qd23 = qd[1] + qd[2];
  const double a = l1_ * s2 + l2_ * s23;
  const double b = l1_ * c2 + l2_ * c23;
  const double rho = l0_ + b;
  const double e = l2_ * s23, f = l2_ * c23;
  const double adot = l1_ * c2 * qd2 + l2_ * c23 * qd23;
  const double bdot = -(l1_ * s2 * qd2 + l2_ * s23 * qd23);
  const double edot = f * qd23, fdot = -e * qd23;
  Mat3 Jd_L;
  Jd_L << -bdot * s1 - rho * c1 * qd1, -adot * c1 + a * s1 * qd1, -edot * c1 + e * s1 * qd1,
           bdot * c1 - rho * s1 * qd1, -adot * s1 - a * c1 * qd1, -edot * s1 - e * c1 * qd1,
           0.0,                        -bdot,                     -fdot;
  return Jd_L;
}

IkStatus HipYawLegKinematics::InverseKinematicsLimb(const Vec3& p_LF, Vec3* q_out) const {
  bool reachable = true;
  const double x = p_LF[0], y = p_LF[1];
  const double r_xy = std::hypot(x, y);
  double q1 = 0.0, rho = 0.0;
  if (r_xy < kDegenerateM) {
    // On the yaw axis every q1 reaches F: report it, and keep q1 = 0 so the caller can hold.
    reachable = false;
  } else {
    // |q1| <= pi/2: rho carries the sign of x_L.
    const double s = x >= 0.0 ? 1.0 : -1.0;
    q1 = std::atan2(s * y, s * x);
    rho = s * r_xy;
  }
  // Planar two-link problem in the leg plane: (u, w) = (rho - l0, -z) = (b, a).
  const double u = rho - l0_, w = -p_LF[2];
  const double r2 = u * u + w * w;
  double q2 = 0.0, q3 = 0.0;
  if (std::sqrt(r2) < kDegenerateM) {
    // Target on the hip-pitch axis: q2 is undetermined; fold the knee fully.
    reachable = false;
    q3 = M_PI;
  } else {
    double c3 = (r2 - l1_ * l1_ - l2_ * l2_) / (2.0 * l1_ * l2_);
    // Out of the annulus |l1 - l2| <= r <= l1 + l2: the nearest reachable point lies on the
    // same ray from the pitch axis, with the knee straight (c3 = 1) or folded (c3 = -1).
    if (c3 > 1.0) {
      c3 = 1.0;
      reachable = false;
    } else if (c3 < -1.0) {
      c3 = -1.0;
      reachable = false;
    }
    q3 = std::acos(c3);   // knee out: q3 in [0, pi]
    q2 = WrapPi(std::atan2(w, u) - std::atan2(l2_ * std::sin(q3), l1_ + l2_ * std::cos(q3)));
  }
  const Vec3 q(q1, q2, q3);
  const bool within = ClampToLimits(q, q_out);
  if (!reachable) return IkStatus::kUnreachable;
  return within ? IkStatus::kOk : IkStatus::kJointLimit;
}

}  // namespace alphred

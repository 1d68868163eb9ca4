#include "core/so3.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace alphred {
namespace {

// Below this angle the coefficients of Exp, Log and Jr use their Taylor series. The first
// dropped term is O(t^6) relative (about 1e-18 at t = 1e-3 with coefficients <= 1/5040), far
// below rounding; the closed forms are accurate to rounding above it.
constexpr double kSmallAngleRad = 1e-3;

// |cos pitch| below which RollPitchYaw takes the gimbal-lock branch (roll = 0). Above it the
// regular branch reproduces R to rounding; below it, setting roll = 0 changes R by up to
// |cos pitch|. So the threshold sits just above the rounding noise (a few eps) of the entries
// R(2,1), R(2,2) of a rotation at lock, and no higher.
constexpr double kGimbalLockCosPitch = 1e-14;

// sin(t)/t and (1 - cos t)/t^2, accurate for every t >= 0.
void ExpCoefficients(double t, double& a, double& b) {
  if (t < kSmallAngleRad) {
    const double t2 = t * t;
    a = 1.0 - t2 / 6.0 * (1.0 - t2 / 20.0);
    b = 0.5 - t2 / 24.0 * (1.0 - t2 / 30.0);
  } else {
    const double s_half = std::sin(0.5 * t);
    a = std::sin(t) / t;
    b = 2.0 * s_half * s_half / (t * t);
  }
}

}  // namespace

Mat3 Hat(const Vec3& w) noexcept {
  Mat3 W;
  W << 0.0, -w.z(), w.y(),
       w.z(), 0.0, -w.x(),
       -w.y(), w.x(), 0.0;
  return W;
}

Vec3 Vee(const Mat3& M) noexcept {
  return 0.5 * Vec3(M(2, 1) - M(1, 2), M(0, 2) - M(2, 0), M(1, 0) - M(0, 1));
}

Mat3 Exp(const Vec3& w) noexcept {
  double a = 0.0;
  double b = 0.0;
  ExpCoefficients(w.norm(), a, b);
  const Mat3 W = Hat(w);
  return Mat3::Identity() + a * W + b * W * W;
}

Vec3 Log(const Mat3& R) noexcept {
  const Vec3 v = Vee(R);              // sin(t) n
  const double s = v.norm();          // sin t >= 0
  const double c = 0.5 * (R.trace() - 1.0);
  const double t = std::atan2(s, c);  // in [0, pi]
  if (t < kSmallAngleRad) {
    const double t2 = t * t;
    return (1.0 + t2 / 6.0 * (1.0 + 7.0 * t2 / 60.0)) * v;   // t / sin t
  }
  if (c >= 0.0) return (t / s) * v;
  // Near pi: n n^T = ((R + R^T)/2 - c I) / (1 - c), with 1 - c >= 1 here.
  const Mat3 nnT = (0.5 * (R + R.transpose()) - c * Mat3::Identity()) / (1.0 - c);
  int k = 0;
  nnT.diagonal().maxCoeff(&k);
  Vec3 n = nnT.col(k) / std::sqrt(std::max(nnT(k, k), 0.0));
  n.normalize();
  if (n.dot(v) < 0.0) n = -n;
  return t * n;
}

Mat3 RightJacobian(const Vec3& w) noexcept {
  const double t = w.norm();
  double a = 0.0;
  double b = 0.0;
  ExpCoefficients(t, a, b);
  // (t - sin t)/t^3 = (1 - a)/t^2.
  const double t2 = t * t;
  const double c = t < kSmallAngleRad ? 1.0 / 6.0 - t2 / 120.0 * (1.0 - t2 / 42.0)
                                      : (1.0 - a) / t2;
  const Mat3 W = Hat(w);
  return Mat3::Identity() - b * W + c * W * W;
}

Mat3 RightJacobianInverse(const Vec3& w) noexcept {
  const double t = w.norm();
  const double t2 = t * t;
  // 1/t^2 - (1 + cos t)/(2 t sin t) = 1/t^2 - cot(t/2)/(2 t).
  const double d = t < kSmallAngleRad
                       ? 1.0 / 12.0 + t2 / 720.0 * (1.0 + t2 / 42.0)
                       : 1.0 / t2 - std::cos(0.5 * t) / (2.0 * t * std::sin(0.5 * t));
  const Mat3 W = Hat(w);
  return Mat3::Identity() + 0.5 * W + d * W * W;
}

Mat3 RotationFromRollPitchYaw(double roll, double pitch, double yaw) noexcept {
  const double cr = std::cos(roll), sr = std::sin(roll);
  const double cp = std::cos(pitch), sp = std::sin(pitch);
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  Mat3 R;
  R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
       sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
       -sp, cp * sr, cp * cr;
  return R;
}

Vec3 RollPitchYaw(const Mat3& R) noexcept {
  // Row 2 of Rz Ry Rx is (-sin p, cos p sin r, cos p cos r).
  const double cos_pitch = std::hypot(R(2, 1), R(2, 2));
  const double pitch = std::atan2(-R(2, 0), cos_pitch);
  const double roll = cos_pitch < kGimbalLockCosPitch ? 0.0 : std::atan2(R(2, 1), R(2, 2));
  // Column 1 of R Rx(roll)^T = Rz(yaw) Ry(pitch) is (-sin y, cos y, 0).
  const double cr = std::cos(roll), sr = std::sin(roll);
  const double yaw = std::atan2(R(0, 2) * sr - R(0, 1) * cr, R(1, 1) * cr - R(1, 2) * sr);
  return Vec3(roll, pitch, yaw);
}

double YawOf(const Mat3& R_WB) noexcept { return RollPitchYaw(R_WB).z(); }

Vec3 AttitudeError(const Mat3& R_WD, const Mat3& R_WB) noexcept {
  return Log(R_WD.transpose() * R_WB);
}

Vec3 So3PdTorque(const Mat3& R_WB, const Vec3& w_B, const Mat3& R_WD, const Vec3& w_D,
                 const Mat3& Kp, const Mat3& Kd) noexcept {
  const Mat3 R_DB = R_WD.transpose() * R_WB;
  const Vec3 psi_e = Log(R_DB);
  const Vec3 w_error_B = w_B - R_DB.transpose() * w_D;
  return -(Kp * psi_e + Kd * w_error_B);
}

}  // namespace alphred

// Fixed-size types and robot-wide sizes shared by every module.
#pragma once

#include <array>
#include <cstddef>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace alphred {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Mat2 = Eigen::Matrix2d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

inline constexpr int kNumLimbs = 4;
inline constexpr int kJointsPerLimb = 3;   // hip yaw, hip pitch, knee pitch
inline constexpr int kNumJoints = kNumLimbs * kJointsPerLimb;

using LimbArray3 = std::array<Vec3, kNumLimbs>;
// `LimbArray3 x{}` leaves every Vec3 uninitialised (Eigen's default constructor does not
// zero); members use this instead, so a read before the first write is 0, not whatever the
// heap held (a run's log then depends on the allocator: MALLOC_PERTURB_ shows it).
inline LimbArray3 ZeroLimbArray3() {
  LimbArray3 a;
  for (Vec3& v : a) v.setZero();
  return a;
}
using JointVector = Eigen::Matrix<double, kNumJoints, 1>;

inline constexpr double kGravity = 9.81;   // m/s^2, D Table 4.1

}  // namespace alphred

// HipYawClearance: how far a stance leg's body may travel before its foot comes too near its
// hip-yaw axis.
//
// The leg's inverse kinematics (model/leg_kinematics.h) takes the hip yaw from the foot's
// place in the limb frame, q1 = atan2(y_L, x_L), on the branch |q1| <= pi/2. Its sensitivity
// to a foot target across the leg's plane is dq1/dy_L = 1 / x_L: with the foot 1 cm out from
// the axis a 5 mm error across the plane (the estimate's drift between feet latched at
// different times, a push) asks for 0.46 rad of hip yaw, and a target that crosses the axis
// (x_L < 0) flips q1 by up to pi. A foot on its bar (the biped's wings, D 5.1) cannot turn
// on the ground without sliding, so a stance foot kept that near its hip is a twisted bar.
//
// A stance foot at p_BF (body frame, metres) while the body moves by s d_B (d_B its whole
// horizontal travel, metres, s in [0, 1]) is at p_BF - s d_B relative to the body, so its
// radial coordinate in the limb frame L (R_BL, origin h on the hip-yaw axis) is
//   x_L(s) = e_x . R_BL^T (p_BF - h) - s e_x . R_BL^T d_B,
// affine in s. MaxShiftFraction returns the largest s in [0, 1] with x_L(s) >= min_radial_m
// (1 when the travel moves the foot outward or keeps it beyond the bound, 0 when the foot
// starts inside the bound and the travel moves it further in). Allocates nothing.
#pragma once

#include "core/types.h"
#include "model/leg_kinematics.h"

namespace alphred {

// x_L of the foot point p_BF (body frame, m): its signed distance from the hip-yaw axis along
// the leg's zero-yaw direction.
double RadialFromHipYawAxisM(const LegKinematics& kin, int limb, const Vec3& p_BF_m);

// The largest fraction s in [0, 1] of the body's travel d_B_m (body frame, m; z ignored) that
// keeps the foot at p_BF_m at least min_radial_m out from its hip-yaw axis.
double MaxShiftFraction(const LegKinematics& kin, int limb, const Vec3& p_BF_m, const Vec3& d_B_m,
                        double min_radial_m);

}  // namespace alphred

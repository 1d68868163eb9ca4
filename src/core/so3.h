// Rotations: hat / vee, the exponential and logarithm of SO(3), the right Jacobian, ZYX Euler
// angles and the PD law on SO(3) of D 4.2.1.
//
// All functions are pure, take and return fixed-size Eigen types, never allocate and never
// throw, so they can run in the control cycle. A rotation `R_AB` takes vectors in B to A
// (docs/notation.md); angular velocities `w_B` are expressed in the moving frame B, so
// R_WB' = R_WB Hat(w_B).
#pragma once

#include "core/types.h"

namespace alphred {

// D (1.31): the skew-symmetric matrix of w, Hat(w) v = w x v.
Mat3 Hat(const Vec3& w) noexcept;

// The inverse of Hat. On a matrix that is not skew-symmetric it returns the vee of its
// skew-symmetric part (M - M^T) / 2, i.e. the w that minimises |M - Hat(w)|_F.
Vec3 Vee(const Mat3& M) noexcept;

// D (1.36), Rodrigues: Exp(w) = I + sin(t)/t Hat(w) + (1 - cos t)/t^2 Hat(w)^2 with t = |w|
// (rad), the rotation by |w| about w / |w|. (1 - cos t) is evaluated as 2 sin^2(t/2) and
// both coefficients by their Taylor series for t < 1e-3, so the result is accurate to
// rounding for every t, down to t = 0. Any w is accepted; |w| > pi wraps around.
Mat3 Exp(const Vec3& w) noexcept;

// D (4.14), the principal logarithm: the w with |w| in [0, pi] and Exp(w) = R, for R in SO(3)
// (orthonormal up to rounding; for a slightly non-orthonormal R the result is the log of a
// nearby rotation). The angle is t = atan2(|vee(R - R^T)| / 2, (tr R - 1) / 2), which keeps
// full precision at both ends where D's acos does not.
//  - t < 1e-3:     w = vee(R - R^T) / 2 * t / sin t with t / sin t as a Taylor series.
//  - t <= pi/2:    w = t / (2 sin t) vee(R - R^T), D (4.14).
//  - t > pi/2:     D's 1/(2 sin t) loses the axis as t -> pi (sin t -> 0), so the axis n comes
//                  from the symmetric part, (R + R^T)/2 = cos t I + (1 - cos t) n n^T: n is read
//                  from the column of n n^T with the largest diagonal, and its sign is chosen so
//                  that n . vee(R - R^T) >= 0 (sin t >= 0).
// At exactly t = pi both w and -w are logs of R; which one is returned depends on rounding.
Vec3 Log(const Mat3& R) noexcept;

// The right Jacobian of Exp: Exp(w + d) = Exp(w) Exp(Jr(w) d + O(|d|^2)), so that
// d/dt Exp(w(t)) = Exp(w) Hat(Jr(w) w'). With t = |w|:
//   Jr(w) = I - (1 - cos t)/t^2 Hat(w) + (t - sin t)/t^3 Hat(w)^2.
// Jr is invertible for |w| < 2 pi.
Mat3 RightJacobian(const Vec3& w) noexcept;

// Jr(w)^{-1} = I + Hat(w)/2 + (1/t^2 - (1 + cos t)/(2 t sin t)) Hat(w)^2, for |w| < 2 pi (finite
// at t = pi). It gives the rate of the log coordinates: for R = Exp(psi) with R' = R Hat(w_B),
// psi' = Jr(psi)^{-1} w_B; and psi^T Jr(psi)^{-1} = psi^T.
Mat3 RightJacobianInverse(const Vec3& w) noexcept;

// D (1.29), ZYX Euler angles: R_WB = Rz(yaw) Ry(pitch) Rx(roll), all in rad.
Mat3 RotationFromRollPitchYaw(double roll, double pitch, double yaw) noexcept;

// The inverse of RotationFromRollPitchYaw: returns (roll, pitch, yaw) with roll and yaw in
// [-pi, pi] and pitch in [-pi/2, pi/2], such that RotationFromRollPitchYaw reproduces R to
// rounding. Yaw is computed from R and the computed roll (yaw from the second column of
// R Rx(roll)^T), so an inaccurate roll near gimbal lock is compensated in yaw and R is still
// reproduced.
// Gimbal lock: when |cos pitch| = hypot(R(2,1), R(2,2)) < 1e-14 (rounding noise), R fixes only
// roll - yaw (pitch = pi/2) or roll + yaw (pitch = -pi/2). The convention then is roll = 0 and
// yaw = atan2(-R(0,1), R(1,1)): all of the turn about the vertical goes to yaw.
Vec3 RollPitchYaw(const Mat3& R_WB) noexcept;

// The yaw of RollPitchYaw(R_WB) (the same gimbal-lock convention), in [-pi, pi] rad.
double YawOf(const Mat3& R_WB) noexcept;

// D (4.13), (4.15): the attitude error psi_e = Log(R_WD^T R_WB) = Log(R_DB) (rad), the rotation
// that takes the desired frame D to the body frame B, as a rotation vector with |psi_e| <= pi.
// Its axis is the same in D and in B (R_DB psi_e = psi_e).
Vec3 AttitudeError(const Mat3& R_WD, const Mat3& R_WB) noexcept;

// D (4.16), the PD law on SO(3) (Bullo and Murray), returned as the torque on the body in B
// (N m):
//   tau_B = -( Kp psi_e + Kd (w_B - R_DB^T w_D) ),   psi_e = AttitudeError(R_WD, R_WB).
// Sign: D (4.16) writes u = Kp psi_e + Kd (w - w_d), the error term of the PD form (4.12);
// psi_e and w_B - R_DB^T w_D are errors of B relative to D, so the restoring torque is -u.
// With this sign, symmetric positive-definite Kp (N m / rad) and Kd (N m s / rad) drive R_WB to
// R_WD. For the rigid body J w_B' + w_B x J w_B = tau_B with w_D = 0 and Kp = kp I, the energy
// V = 1/2 w_B^T J w_B + kp/2 |psi_e|^2 has V' = w_B^T tau_B + kp psi_e^T Jr(psi_e)^{-1} w_B
// = -w_B^T Kd w_B <= 0 (as psi^T Jr(psi)^{-1} = psi^T), so every start with |psi_e| < pi
// converges to R_WB = R_WD (LaSalle); for a diagonal Kp the linearisation
// J psi'' + Kd psi' + Kp psi = 0 is exponentially stable.
// w_D is the angular velocity of the desired frame expressed in D (R_WD' = R_WD Hat(w_D));
// R_DB^T w_D is the same vector in B, so that Log's rate is psi_e' = Jr^{-1}(w_B - R_DB^T w_D).
// With w_D = 0, or to first order in psi_e, this is D (4.16) exactly. Tracking a time-varying
// w_D without error needs a feedforward (J w_D' and the gyroscopic term) that D (4.16) omits.
Vec3 So3PdTorque(const Mat3& R_WB, const Vec3& w_B, const Mat3& R_WD, const Vec3& w_D,
                 const Mat3& Kp, const Mat3& Kd) noexcept;

}  // namespace alphred

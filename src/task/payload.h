// The rigid body the MPC plans for once a package rides on the back (D 5.2.4: the learned mass
// and inertia "passed to the locomotion controller"; D 5.3 step 6): the robot's single rigid
// body plus a uniform box, combined about their common CoM by the parallel-axis theorem.
//
//   m   = m_R + m_K
//   c   = (m_R c_R + m_K p_K) / m                                        CoM in B (m)
//   I_c = I_R + m_R S(c_R - c) + R_BK I_K R_BK^T + m_K S(p_K - c),       S(d) = |d|^2 E - d d^T
// with R the robot (mpc::SrbBody: mass, inertia about its CoM c_R, body axes; the MPC's robot
// alone has c_R = 0), K the box (mass m_K, D (5.2) inertia I_K about its centre p_K, axes
// R_BK). The result's p_BC_m = c is what MpcStance::SetBody moves the MPC's state to.
// No allocation.
#pragma once

#include "core/types.h"
#include "mpc/srb_model.h"

namespace alphred::task {

// A uniform box rigidly on the body: on the back, held by the magnets (D 6.1).
struct PackageOnBody {
  double mass_kg = 0.0;
  Vec3 size_m = Vec3::Zero();           // full edge lengths along the box's axes
  Vec3 p_BK_m = Vec3::Zero();           // box centre in B
  Mat3 R_BK = Mat3::Identity();         // box axes in B
  // Where the drop-off sets it down (ManipScan::SetDownCentreB): the box's centre where the pick
  // clamped it on the ground, B as the body sat then (m). Zero: the body's own origin (unknown).
  Vec3 p_B_set_down_m = Vec3::Zero();
};

// The combined body (see above). `robot`'s gravity is kept.
mpc::SrbBody AddPackage(const mpc::SrbBody& robot, const PackageOnBody& box);

// S(d) = |d|^2 E - d d^T: the inertia of a unit point mass at d about the origin.
Mat3 ParallelAxisTerm(const Vec3& d);

}  // namespace alphred::task

// A rigid body carrying a box, built in MuJoCo from an MJCF string, and MuJoCo's own composite
// rigid-body inertia of the two (mjData::crb of the body, about the subtree's CoM, world axes;
// mjData::subtree_com): the independent reference of the payload the MPC is handed
// (task/payload.h AddPackage, behavior/manip_carry.h).
#pragma once

#include <string>

#include "core/types.h"

namespace alphred::testing {

// Numbers for MJCF attributes, at full precision (17 significant digits).
std::string MjcfNumber(double v);
std::string MjcfVec(const Vec3& v);
std::string MjcfQuat(const Mat3& R);   // "w x y z" of R

struct BoxOnBody {
  Vec3 p_WB_m = Vec3::Zero();              // the body's pose in the world
  Mat3 R_WB = Mat3::Identity();
  double body_mass_kg = 0.0;
  Vec3 p_BC_m = Vec3::Zero();              // the body's CoM in B
  Mat3 R_BP = Mat3::Identity();            // its principal axes P in B
  Vec3 inertia_P_kgm2 = Vec3::Zero();      // its principal moments (about its CoM)
  double box_mass_kg = 0.0;                // a uniform box: its full sizes along its axes K
  Vec3 box_size_m = Vec3::Zero();
  Vec3 p_BK_m = Vec3::Zero();              // its centre and axes in B
  Mat3 R_BK = Mat3::Identity();
};

// The MJCF: a free body "body" with that inertial, its child "box" with the box geom.
std::string BoxOnBodyMjcf(const BoxOnBody& scene);

struct MujocoComposite {
  bool ok = false;
  std::string error;           // MuJoCo's message unless ok
  double crb_mass_kg = 0.0;    // crb's mass of the body's subtree
  double subtree_mass_kg = 0.0;   // mjModel::body_subtreemass
  Vec3 com_W_m = Vec3::Zero();    // mjData::subtree_com
  Mat3 inertia_W_kgm2 = Mat3::Zero();   // crb's inertia about com_W_m, world axes
};

// MuJoCo's composite of the body and its box after mj_forward.
MujocoComposite CompositeOf(const BoxOnBody& scene);

}  // namespace alphred::testing

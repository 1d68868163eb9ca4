// LegClearance: how far one leg of ALPHRED-2 stands from the known terrain
// (behavior/known_terrain.h), the leg taken as the capsules of its links and the foot sphere.
// With the limb frame L of model/leg_kinematics.h (p_B = h_i + R_BL p_L) and joints q:
//   hip-yaw axis  p_L = 0
//   hip pitch     p_L = l0 (cos q1, sin q1, 0)
//   knee          p_L = rho_k (cos q1, sin q1, 0) - (0, 0, l1 sin q2),  rho_k = l0 + l1 cos q2
//   foot centre   the kinematics' FootPosition (D (4.7)'s forward map)
// clearance = min over the links of SegmentBoxDistance(link) - radius, and of
// PointBoxDistance(foot) - foot radius, over every box: negative when the leg's envelope
// enters a box. The radii are robots/generate.py's MJCF capsules (yaw link 0.045 m, femur
// 0.025 m, tibia 0.015 m; tests/behavior/leg_clearance_test.cc checks them against the model
// file). Allocates nothing.
#pragma once

#include "behavior/known_terrain.h"
#include "model/robot_model.h"

namespace alphred {

struct LegEnvelope {
  double yaw_link_radius_m = 0.045;
  double femur_radius_m = 0.025;
  double tibia_radius_m = 0.015;
};

// The leg's link points in the world: hip-yaw axis, hip pitch, knee, foot centre.
struct LegPoints {
  Vec3 hip_W_m, pitch_W_m, knee_W_m, foot_W_m;
};
LegPoints LegPointsInWorld(const RobotModel& model, int limb, const Vec3& q_rad, const Vec3& p_WB_m, const Mat3& R_WB);

// The leg's clearance from the boxes of `terrain` (metres; +inf without boxes).
double LegClearance(const RobotModel& model, const LegEnvelope& envelope, int limb, const Vec3& q_rad,
                    const Vec3& p_WB_m, const Mat3& R_WB, const KnownTerrain& terrain);

}  // namespace alphred

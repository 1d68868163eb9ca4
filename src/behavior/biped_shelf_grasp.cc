// The biped shelf pick's geometry, foot and balance check (behavior/biped_shelf_grasp.h).
#include "behavior/biped_shelf_grasp.h"

#include <cmath>

#include "behavior/support_polygon.h"
#include "behavior/whole_body_com.h"

namespace alphred {

const char* ToString(ShelfVerdict verdict) {
  switch (verdict) {
    case ShelfVerdict::kReachable: return "reachable";
    case ShelfVerdict::kOverFacedFoot: return "over_faced_foot";
    case ShelfVerdict::kOutOfReach: return "out_of_reach";
    case ShelfVerdict::kInvalidInput: return "invalid_input";
  }
  return "invalid_input";
}

namespace {

// Both pads at the faces' centres of the box centred at c_B: the better of the two pad poses.
task::PadPairSolution BestPair(const RobotModel& model, const Vec3& c_B, const Vec3& u, double width_m) {
  task::PadPairSolution best = task::SolvePadPair(model, c_B, u, width_m, task::PadPose{});
  if (best.reach == task::PadReach::kOk) return best;
  task::PadPose up;
  up.hinge_up = true;
  const task::PadPairSolution other = task::SolvePadPair(model, c_B, u, width_m, up);
  return task::ReachRank(other.reach) < task::ReachRank(best.reach) ? other : best;
}

}  // namespace

BipedShelfCheck CheckBipedShelfGrasp(const RobotModel& model, const Vec3& size_m, double support_z_m,
                                     const BipedShelfStudy& study) {
  BipedShelfCheck out;
  out.body_height_m = study.body_height_m;
  const ManipulationTools* tools = model.tools();
  const Wings* wings = model.wings();
  if (tools == nullptr || wings == nullptr || tools->faced_limb < 0 || !size_m.allFinite() ||
      (size_m.array() <= 0.0).any() || !std::isfinite(support_z_m) || !(study.body_height_m > 0.0) ||
      !(study.step_m > 0.0) || !(study.d_search_max_m > 0.0) || !(study.box_mass_kg >= 0.0)) {
    out.reason = "the robot has no manipulation tools or wings, or the box or the study is not valid";
    return out;
  }
  const int faced = tools->faced_limb;
  const double a = model.limbs[faced].limb_angle_rad;
  const Vec3 u(std::cos(a), std::sin(a), 0.0);
  const double h = study.body_height_m;
  out.face_centre_z_B_m = support_z_m + 0.5 * size_m.z() - h;

  // The stance legs at the biped pose, the feet on the ground h below the hip-yaw plane.
  const ModePose& biped = model.mode_pose(ModePoseId::kBiped);
  const LegKinematics& kin = model.kinematics();
  JointVector q = JointVector::Zero();
  std::array<double, kNumLimbs> wing_rad{};
  SupportPoints support;
  for (int i = 0; i < kNumLimbs; ++i) {
    if (!biped.stance[i]) continue;
    Vec3 p_BF = biped.foot_pos_B_m[i];
    p_BF.z() = -(h - model.foot_radius_m);
    Vec3 qi;
    kin.InverseKinematics(i, p_BF, &qi);   // clamped and finite when out of reach
    q.segment<3>(3 * i) = qi;
    if (wings->On(i)) {
      wing_rad[i] = wings->deployed_rad;
      // The bar lies along the hip-pitch axis (behavior/biped_mode.cc BuildContacts).
      const Vec3 axis = Eigen::AngleAxisd(model.limbs[i].limb_angle_rad + qi[0], Vec3::UnitZ()) * Vec3::UnitY();
      for (const double s : {-1.0, 1.0}) support.Add((p_BF + s * wings->ContactHalfSpan() * axis).head<2>());
    } else {
      support.Add(p_BF.head<2>());
    }
  }
  out.faced_foot_far_m = std::isfinite(study.faced_foot_far_m) ? study.faced_foot_far_m
                                                               : biped.foot_pos_B_m[faced].dot(u) + model.foot_radius_m;

  // The window of centres along u.
  task::PadPairSolution at_max;
  bool reach = false;
  const int n = static_cast<int>(std::floor(study.d_search_max_m / study.step_m)) + 1;
  for (int k = 0; k < n; ++k) {
    const double d = k * study.step_m;
    const Vec3 c = d * u + Vec3(0.0, 0.0, out.face_centre_z_B_m);
    const task::PadPairSolution r = BestPair(model, c, u, size_m.y());
    if (task::ReachRank(r.reach) < task::ReachRank(out.reach)) out.reach = r.reach;
    if (r.reach != task::PadReach::kOk) continue;
    if (!reach) out.d_min_m = d;
    out.d_max_m = d;
    at_max = r;
    reach = true;
  }
  if (!reach) {
    out.verdict = ShelfVerdict::kOutOfReach;
    out.reason = "refused before contact: from the biped at its highest body the pads reach no side face of the box at the shelf's height";
    return out;
  }
  out.near_face_max_m = out.d_max_m - 0.5 * size_m.x();
  out.overhang_needed_m = out.faced_foot_far_m - out.near_face_max_m;

  // The CoM with the box held at d_max.
  for (int k = 0; k < 2; ++k) q.segment<3>(3 * model.roles.manipulation[k]) = at_max.pads[k].q_rad;
  out.q_rad = q;
  out.pads = at_max.pads;
  const Vec3 c_robot = WholeBodyComB(model, q, wing_rad);
  const Vec3 c_box = out.d_max_m * u + Vec3(0.0, 0.0, out.face_centre_z_B_m);
  const double m = study.box_mass_kg, M = model.total_mass_kg;
  out.com_B_m = (M * c_robot + m * c_box) / (M + m);
  out.com_margin_m = SupportMargin(support, out.com_B_m.head<2>());

  if (out.overhang_needed_m > 0.0) {
    out.verdict = ShelfVerdict::kOverFacedFoot;
    out.reason = "refused before contact: from the biped at its highest body the pads reach the box's faces only with its near face nearer than the faced stance foot, inside a shelf that stands on the ground";
  } else {
    out.verdict = ShelfVerdict::kReachable;
  }
  return out;
}

}  // namespace alphred

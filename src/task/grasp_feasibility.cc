#include "task/grasp_feasibility.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace alphred::task {
namespace {

constexpr double kPi = std::numbers::pi;

double Wrap(double a) { return std::remainder(a, 2.0 * kPi); }

// The hip pitch and knee that put the foot at (rho, z) of the leg plane (FootPositionLimb's
// rho = l0 + l1 c2 + l2 c23, z = -(l1 s2 + l2 s23)); both knee branches, the first inside the
// limits taken. Returns the reach status.
PadReach PlanarLeg(const RobotModel& model, double rho, double z, Vec3* q, int knee_sign = 0, bool stretch = false) {
  const double l0 = model.link_lengths.yaw_to_pitch_m, l1 = model.link_lengths.femur_m, l2 = model.link_lengths.tibia_m;
  const double u = rho - l0, w = -z;
  const double r2 = u * u + w * w;
  double c3 = (r2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  if (stretch && c3 > 1.0) c3 = 1.0;   // straight, pointing at the point
  if (!(std::abs(c3) <= 1.0)) return PadReach::kOutOfReach;
  PadReach best = PadReach::kLegJointLimit;
  for (const double sign : {1.0, -1.0}) {
    if (knee_sign != 0 && sign * knee_sign < 0.0) continue;
    const double q3 = sign * std::acos(c3);
    const double q2 = std::atan2(w, u) - std::atan2(l2 * std::sin(q3), l1 + l2 * std::cos(q3));
    const Vec3 candidate((*q)[0], Wrap(q2), q3);
    if (model.joint_limits.hip_pitch.Contains(candidate[1]) && model.joint_limits.knee.Contains(candidate[2])) {
      *q = candidate;
      return PadReach::kOk;
    }
    if (sign > 0.0) *q = candidate;   // the closest branch for the caller's diagnosis
  }
  return best;
}

}  // namespace

int ReachRank(PadReach r) {
  switch (r) {
    case PadReach::kOk: return 0;
    case PadReach::kToolLimit: return 1;
    case PadReach::kLegJointLimit: return 2;
    case PadReach::kOutOfReach: return 3;
    case PadReach::kHipYawLimit: return 4;
    case PadReach::kPadAngleLimit: return 5;
    case PadReach::kInvalidInput: return 6;
  }
  return 6;
}

const char* ToString(PadReach reach) {
  switch (reach) {
    case PadReach::kOk: return "ok";
    case PadReach::kPadAngleLimit: return "pad_angle_limit";
    case PadReach::kHipYawLimit: return "hip_yaw_limit";
    case PadReach::kOutOfReach: return "out_of_reach";
    case PadReach::kLegJointLimit: return "leg_joint_limit";
    case PadReach::kToolLimit: return "tool_limit";
    case PadReach::kInvalidInput: return "invalid_input";
  }
  return "invalid_input";
}

const char* ToString(GraspVerdict verdict) {
  switch (verdict) {
    case GraspVerdict::kGraspable: return "graspable";
    case GraspVerdict::kNoFrontGrasp: return "no_front_grasp";
    case GraspVerdict::kNoBackPlacement: return "no_back_placement";
    case GraspVerdict::kBlockedByFacedLimb: return "blocked_by_faced_limb";
    case GraspVerdict::kInvalidInput: return "invalid_input";
  }
  return "invalid_input";
}

PadSolution SolvePadContact(const RobotModel& model, int limb, const Vec3& p_BC_m, const Vec3& n_B,
                            double yaw_limit_scale) {
  return SolvePadContact(model, limb, p_BC_m, n_B, PadPose{}, yaw_limit_scale);
}

PadSolution SolvePadContact(const RobotModel& model, int limb, const Vec3& p_BC_m, const Vec3& n_B,
                            const PadPose& pose, double yaw_limit_scale) {
  PadSolution out;
  const ManipulationTools* tools = model.tools();
  if (tools == nullptr || limb < 0 || limb >= kNumLimbs || !tools->On(limb) || !p_BC_m.allFinite() ||
      !n_B.allFinite() || std::abs(n_B.z()) > 1e-9 || std::abs(n_B.norm() - 1.0) > 1e-9 ||
      !std::isfinite(yaw_limit_scale) || yaw_limit_scale <= 0.0)
    return out;
  const double side = tools->pad_side[limb];
  const double a = tools->pad_face_m - tools->pad_thickness_m;   // hinge off the foot, along side e_perp
  const Vec3 hip = model.limbs[limb].hip_pos_B_m;
  const double limb_angle = model.limbs[limb].limb_angle_rad;
  const Vec3 H = p_BC_m - tools->pad_thickness_m * n_B;
  const Vec2 d = (H - hip).head<2>();
  const double rho_abs2 = d.squaredNorm() - a * a;
  if (!(rho_abs2 > 0.0)) {
    out.status = PadReach::kOutOfReach;
    return out;
  }
  const JointRange yaw{model.joint_limits.hip_yaw.lo_rad * yaw_limit_scale,
                       model.joint_limits.hip_yaw.hi_rad * yaw_limit_scale};
  PadReach best = PadReach::kInvalidInput;
  double best_yaw = std::numeric_limits<double>::infinity();
  for (const double rho : {std::sqrt(rho_abs2), -std::sqrt(rho_abs2)}) {
    const double psi = std::atan2(d.y(), d.x()) - std::atan2(side * a, rho);
    const Vec3 e(std::cos(psi), std::sin(psi), 0.0);
    const Vec3 e_perp(-std::sin(psi), std::cos(psi), 0.0);
    // n = side (cos phi e_perp + sin phi e)
    const double phi = std::atan2(side * n_B.dot(e), side * n_B.dot(e_perp));
    const double q1 = Wrap(psi - limb_angle);
    Vec3 q(q1, 0.0, 0.0);
    PadReach r = PadReach::kOk;
    double tool = 0.0;
    const double up = pose.hinge_up ? -1.0 : 1.0;   // the pad's centre above (+) or below the foot
    const double z_F = H.z() - up * tools->pad_up_m - hip.z();
    if (!tools->pad_range.Contains(phi)) {
      r = PadReach::kPadAngleLimit;
    } else if (!yaw.Contains(q1)) {
      r = PadReach::kHipYawLimit;
    } else {
      r = PlanarLeg(model, rho, z_F, &q, pose.knee_sign, pose.stretch);
      if (r == PadReach::kOk) {
        tool = Wrap(up * kPi / 2.0 - (q[1] + q[2]));
        if (!tools->range.Contains(tool)) r = PadReach::kToolLimit;
      }
    }
    // The yaw diagnosis counts only branches whose pad can turn flush.
    if (tools->pad_range.Contains(phi)) best_yaw = std::min(best_yaw, std::abs(q1));
    if (ReachRank(r) < ReachRank(best)) {
      best = r;
      out.q_rad = q;
      out.tool_rad = tool;
      out.pad_rad = pose.hinge_up ? -phi : phi;
      out.p_BF_m = hip + rho * e + Vec3(0.0, 0.0, z_F);
    }
  }
  out.status = best;
  out.hip_yaw_needed_rad = std::isfinite(best_yaw) ? best_yaw : kPi;
  return out;
}

PadPairSolution SolvePadPair(const RobotModel& model, const Vec3& c_B_m, const Vec3& u_B, double width_m,
                             const PadPose& pose, double yaw_limit_scale) {
  const Vec3 y = Vec3::UnitZ().cross(u_B);
  PadPairSolution out;
  out.reach = PadReach::kOk;
  for (int k = 0; k < 2; ++k) {
    const int limb = model.roles.manipulation[k];
    // The pad on the box's side that faces the limb's hip; the normal points into the box.
    const double s = (model.limbs[limb].hip_pos_B_m - c_B_m).dot(y) >= 0.0 ? 1.0 : -1.0;
    const Vec3 contact = c_B_m + s * 0.5 * width_m * y;
    out.pads[k] = SolvePadContact(model, limb, contact, -s * y, pose, yaw_limit_scale);
    if (ReachRank(out.pads[k].status) > ReachRank(out.reach)) out.reach = out.pads[k].status;
    out.yaw_needed_rad = std::max(out.yaw_needed_rad, out.pads[k].hip_yaw_needed_rad);
  }
  return out;
}

GraspStudy BellyGraspStudy(const RobotModel& model) {
  GraspStudy study;
  study.ground_z_B_m = -model.mode_pose(ModePoseId::kCaster).base_height_m;
  if (const Magnet* magnet = model.magnet()) {
    study.top_z_B_m = magnet->pos_B_m.z();
    study.magnet_radius_m = magnet->radius_m;
    if (const ManipulationTools* tools = model.tools()) {
      const double a = model.limbs[tools->faced_limb].limb_angle_rad;
      study.magnet_x_m = magnet->pos_B_m.x() * std::cos(a) + magnet->pos_B_m.y() * std::sin(a);
    }
  }
  return study;
}

GraspCheck CheckBellyGrasp(const RobotModel& model, const Vec3& size_m, const GraspStudy& study) {
  GraspCheck out;
  const ManipulationTools* tools = model.tools();
  if (tools == nullptr || tools->faced_limb < 0 || !size_m.allFinite() || (size_m.array() <= 0.0).any() ||
      !(study.step_m > 0.0) || !(study.front_max_m >= study.near_face_min_m + 0.5 * size_m.x())) {
    out.reason = "the robot has no manipulation tools, or the box's size is not positive";
    return out;
  }
  const double a = model.limbs[tools->faced_limb].limb_angle_rad;
  const Vec3 u(std::cos(a), std::sin(a), 0.0);
  // In front, on the support: centre at d along u, the pads at the faces' centres.
  out.front_yaw_needed_rad = std::numeric_limits<double>::infinity();
  out.front_reason = PadReach::kInvalidInput;
  bool front = false;
  const double front_min_m = study.near_face_min_m + 0.5 * size_m.x();
  const int n_front = static_cast<int>(std::floor((study.front_max_m - front_min_m) / study.step_m)) + 1;
  for (int k = 0; k < n_front; ++k) {
    const double d = front_min_m + k * study.step_m;
    const Vec3 c = d * u + Vec3(0.0, 0.0, study.ground_z_B_m + 0.5 * size_m.z());
    const PadPairSolution r = SolvePadPair(model, c, u, size_m.y(), PadPose{}, study.yaw_limit_scale);
    out.front_yaw_needed_rad = std::min(out.front_yaw_needed_rad, r.yaw_needed_rad);
    if (ReachRank(r.reach) < ReachRank(out.front_reason)) out.front_reason = r.reach;
    if (r.reach == PadReach::kOk) {
      if (!front) out.front_d_min_m = d;
      out.front_d_max_m = d;
      front = true;
    }
  }
  // On the back: bottom flush on the top face, centre within the magnet's radius along u.
  out.back_yaw_needed_rad = std::numeric_limits<double>::infinity();
  out.back_reason = PadReach::kInvalidInput;
  bool back = false;
  // From the site outward, alternating sides: the first feasible one is the nearest.
  const int n_back = 2 * static_cast<int>(std::floor(study.magnet_radius_m / study.step_m)) + 1;
  for (int k = 0; k < n_back && !back; ++k) {
    const double x = study.magnet_x_m + (k % 2 == 0 ? 1.0 : -1.0) * ((k + 1) / 2) * study.step_m;
    const Vec3 c = x * u + Vec3(0.0, 0.0, study.top_z_B_m + 0.5 * size_m.z());
    const PadPairSolution r = SolvePadPair(model, c, u, size_m.y(), PadPose{}, study.yaw_limit_scale);
    out.back_yaw_needed_rad = std::min(out.back_yaw_needed_rad, r.yaw_needed_rad);
    if (ReachRank(r.reach) < ReachRank(out.back_reason)) out.back_reason = r.reach;
    if (r.reach == PadReach::kOk) {
      out.back_x_m = x;
      back = true;
    }
  }
  if (!front) {
    out.verdict = GraspVerdict::kNoFrontGrasp;
    out.reason = out.front_reason == PadReach::kHipYawLimit
                     ? "refused before contact: the pads reach the box's side faces only past the hip-yaw range"
                 : out.front_reason == PadReach::kPadAngleLimit
                     ? "refused before contact: the faces are turned further than the passive pads turn"
                     : "refused before contact: the box's side faces are out of the manipulation legs' reach";
  } else if (!back) {
    out.verdict = GraspVerdict::kNoBackPlacement;
    out.reason = out.back_reason == PadReach::kHipYawLimit
                     ? "refused before contact: on the back the pads would need a hip yaw past its range"
                     : "refused before contact: the legs cannot hold the box centred on the back";
  } else {
    out.verdict = GraspVerdict::kGraspable;
  }
  return out;
}

GraspChoice ChooseBellyGrasp(const RobotModel& model, const Vec3& size_m, const GraspStudy& study) {
  return ChooseBellyGrasp(model, size_m, study, -std::numeric_limits<double>::infinity());
}

namespace {
bool ClearsFacedFoot(const GraspCheck& c, double extent_u_m, double faced_foot_far_u_m) {
  return c.verdict == GraspVerdict::kGraspable && c.front_d_max_m - 0.5 * extent_u_m >= faced_foot_far_u_m;
}
}  // namespace

GraspChoice ChooseBellyGrasp(const RobotModel& model, const Vec3& size_m, const GraspStudy& study,
                             double faced_foot_far_u_m) {
  GraspChoice out;
  out.check = CheckBellyGrasp(model, size_m, study);
  if (out.check.verdict == GraspVerdict::kInvalidInput || ClearsFacedFoot(out.check, size_m.x(), faced_foot_far_u_m))
    return out;
  const GraspCheck turned = CheckBellyGrasp(model, Vec3(size_m.y(), size_m.x(), size_m.z()), study);
  if (ClearsFacedFoot(turned, size_m.y(), faced_foot_far_u_m)) {
    out.check = turned;
    out.turned = true;
    return out;
  }
  if (out.check.verdict != GraspVerdict::kGraspable && turned.verdict == GraspVerdict::kGraspable) {
    out.check = turned;
    out.turned = true;
  }
  if (out.check.verdict == GraspVerdict::kGraspable) {
    out.check.verdict = GraspVerdict::kBlockedByFacedLimb;
    out.check.reason =
        "refused before contact: wherever the pads reach the box's faces, its near end would stand on the faced "
        "limb's parked foot (its extent along the heading does not fit between the foot and the pads' reach; the "
        "front leg tucked before the pick, D Fig. 5.5 (a), is not in this build)";
  }
  return out;
}

}  // namespace alphred::task

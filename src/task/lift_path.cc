#include "task/lift_path.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace alphred::task {

bool LiftPadJoints(const RobotModel& model, const LiftScene& scene, int side, double x_m, double z_m,
                   double y_face_m, int knee_sign, Vec3* q_rad, double* tool_rad, ClampGeometry* g) {
  const Vec3 c_B = scene.R_KB.transpose() * Vec3(x_m, y_face_m, z_m) + scene.p_BK_m;
  Vec3 n_B = scene.R_KB.transpose() * Vec3(0.0, side == 0 ? -1.0 : 1.0, 0.0);   // into the box
  n_B.z() = 0.0;
  n_B.normalize();
  const PadSolution p = SolvePadContact(model, scene.limbs[side], c_B, n_B, PadPose{true, knee_sign, false});
  if (p.status != PadReach::kOk) return false;
  *q_rad = p.q_rad;
  *tool_rad = p.tool_rad;
  *g = ComputeClampGeometry(model.kinematics(), scene.limbs[side], c_B, n_B);
  return g->status == ClampStatus::kOk;
}

TuckedLeg TuckedFacedLeg(const RobotModel& model, const LiftScene& scene, const LiftPathConfig& config) {
  const int limb = model.tools()->faced_limb;
  const Vec3& q = config.tuck_q_rad;
  const LegKinematics& kin = model.kinematics();
  const LinkLengths& l = model.link_lengths;
  const double psi = model.limbs[limb].limb_angle_rad + q[0];
  const Vec3 pitch_axis_B = model.limbs[limb].hip_pos_B_m + l.yaw_to_pitch_m * Vec3(std::cos(psi), std::sin(psi), 0.0);
  // The straight leg at the same hip pitch points along the femur: the knee is L1 along it.
  const Vec3 along = (kin.FootPosition(limb, Vec3(q[0], q[1], 0.0)) - pitch_axis_B).normalized();
  const Vec3 knee_B = pitch_axis_B + l.femur_m * along;
  const Vec3 foot_B = kin.FootPosition(limb, q);
  TuckedLeg out;
  out.x_min_m = 1e9;
  out.x_max_m = -1e9;
  out.top_z_m = -1e9;
  const std::array<std::pair<Vec3, double>, 3> points = {
      std::pair{pitch_axis_B, config.femur_radius_m}, std::pair{knee_B, config.femur_radius_m},
      std::pair{foot_B, config.foot_radius_m}};
  for (const auto& [p_B, r] : points) {
    const Vec3 p = scene.R_KB * (p_B - scene.p_BK_m);
    out.x_min_m = std::min(out.x_min_m, p.x() - r);
    out.x_max_m = std::max(out.x_max_m, p.x() + r);
    out.top_z_m = std::max(out.top_z_m, p.z() + r);
  }
  return out;
}

namespace {

bool PairAt(const RobotModel& model, const LiftScene& scene, const LiftPathConfig& config, const LiftPlan& plan,
            const LiftWaypoint& p) {
  for (int side = 0; side < 2; ++side) {
    Vec3 q;
    double tool;
    ClampGeometry g;
    if (!LiftPadJoints(model, scene, side, p.x_m, p.z_m, FaceY(scene, plan, side, p.shift, p.z_m), config.knee_sign, &q, &tool, &g))
      return false;
  }
  return true;
}

// Every sample of the straight leg a -> b (a excluded) inside the pads' reach; else the first
// one that is not in *fail.
bool LegOk(const RobotModel& model, const LiftScene& scene, const LiftPathConfig& config, const LiftPlan& plan,
           const LiftWaypoint& a, const LiftWaypoint& b, LiftWaypoint* fail) {
  const double len = std::hypot(b.x_m - a.x_m, b.z_m - a.z_m);
  const int n = std::max(1, static_cast<int>(std::ceil(len / config.sample_m)));
  for (int i = 1; i <= n; ++i) {
    const double r = static_cast<double>(i) / n;
    const LiftWaypoint p{a.x_m + r * (b.x_m - a.x_m), a.z_m + r * (b.z_m - a.z_m), a.shift + r * (b.shift - a.shift)};
    if (!PairAt(model, scene, config, plan, p)) {
      *fail = p;
      return false;
    }
  }
  return true;
}

}  // namespace

LiftPlan PlanLift(const RobotModel& model, const LiftScene& scene, const LiftPathConfig& config) {
  LiftPlan out;
  if (model.tools() == nullptr || model.tools()->faced_limb < 0) {
    out.reason = "the robot has no manipulation tools";
    return out;
  }
  const double half_x = 0.5 * scene.size_K_m.x(), half_z = 0.5 * scene.size_K_m.z();
  out.tucked = TuckedFacedLeg(model, scene, config);
  // B's centre line between the manipulation hips, in K.
  const Vec3 mid_K = scene.R_KB * (0.5 * (model.limbs[scene.limbs[0]].hip_pos_B_m + model.limbs[scene.limbs[1]].hip_pos_B_m) -
                                   scene.p_BK_m);
  const Vec3 z_B_K = scene.R_KB * Vec3::UnitZ();
  out.box_y_m = 0.5 * (scene.face_y_m[0] + scene.face_y_m[1]);
  out.centre_dy_dz = z_B_K.y() / z_B_K.z();
  out.centre_y0_m = mid_K.y() - out.centre_dy_dz * mid_K.z();
  std::array<LiftWaypoint, LiftPlan::kWaypoints>& w = out.w;
  w[0] = {scene.clamp_x_m, scene.clamp_z_m, 0.0};
  w[1] = {scene.clamp_x_m, scene.clamp_z_m + config.lift_off_m, 0.0};
  w[2] = {scene.clamp_x_m + config.away_dx_m, scene.clamp_z_m + config.away_dz_m, 1.0};
  // Over the folded leg: the box's near face past its front, its bottom over its top.
  const double z_over = out.tucked.top_z_m + config.over_clearance_m + half_z;
  w[3] = {out.tucked.x_max_m + config.clearance_m + half_x - scene.centre_dx_m, z_over, 1.0};
  // On the back: the box's far face short of the folded leg, its centre over the magnet; the
  // farthest such X first (the pads reach the back only from some X out, GraspFeasibilityLift).
  const double z_rest = scene.magnet_K_m.z() + half_z - config.back_press_m;
  const double x_hi = std::min(scene.magnet_K_m.x() + scene.magnet_radius_m - config.clearance_m,
                               out.tucked.x_min_m - config.clearance_m - half_x);
  const double x_lo = scene.magnet_K_m.x() - scene.magnet_radius_m + config.clearance_m;
  LiftWaypoint fail{};
  bool back = false;
  for (double xc = x_hi; xc >= x_lo && !back; xc -= config.sample_m) {
    const double x = xc - scene.centre_dx_m;
    w[4] = {x, z_over, 1.0};
    w[5] = {x, z_rest, 1.0};
    back = PairAt(model, scene, config, out, w[4]) && LegOk(model, scene, config, out, w[4], w[5], &fail);
  }
  if (!back) {
    out.reason = "on the back the pads cannot hold the box over the magnet clear of the folded faced limb";
    out.fail_x_m = x_lo;
    out.fail_z_m = z_rest;
    return out;
  }
  for (int k = 1; k < LiftPlan::kWaypoints; ++k) {
    if (!LegOk(model, scene, config, out, w[k - 1], w[k], &fail)) {
      out.reason = "the path onto the back leaves the pads' reach (the hip yaw's range with the box held)";
      out.fail_x_m = fail.x_m;
      out.fail_z_m = fail.z_m;
      return out;
    }
  }
  out.ok = true;
  return out;
}

bool ShiftSetDown(const RobotModel& model, const LiftScene& scene, const LiftPathConfig& config, double dx_m,
                  LiftPlan* plan) {
  LiftPlan moved = *plan;
  moved.w[0].x_m += dx_m;
  moved.w[1].x_m += dx_m;
  LiftWaypoint fail;
  if (!PairAt(model, scene, config, moved, moved.w[0]) || !LegOk(model, scene, config, moved, moved.w[0], moved.w[1], &fail) ||
      !LegOk(model, scene, config, moved, moved.w[1], moved.w[2], &fail))
    return false;
  *plan = moved;
  return true;
}

}  // namespace alphred::task

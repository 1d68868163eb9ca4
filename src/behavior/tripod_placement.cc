#include "behavior/tripod_placement.h"

#include <cmath>
#include <limits>

#include "behavior/hip_yaw_clearance.h"
#include "behavior/support_polygon.h"
#include "core/so3.h"

namespace alphred {

TripodPlacement::TripodPlacement(const RobotModel& model, const TripodPlacementConfig& config)
    : model_(model), config_(config), com_(model) {}

bool TripodPlacement::Reachable(const ModePose& pose) const {
  const LegKinematics& kin = model_.kinematics();
  JointVector q = JointVector::Zero();
  SupportPoints tri;
  for (int i = 0; i < kNumLimbs; ++i) {
    Vec3 qi;
    if (kin.InverseKinematics(i, pose.foot_pos_B_m[i], &qi) != IkStatus::kOk) return false;
    q.segment<3>(3 * i) = qi;
    if (pose.stance[i]) tri.Add(pose.foot_pos_B_m[i].head<2>());
  }
  return SupportMargin(tri, com_.InBody(q).head<2>()) > config_.min_com_margin_m;
}

TripodPlacement::EntryCheck TripodPlacement::CheckEntry(const RepositionFrame& frame, const FootReposition& reposition,
                                                        const KnownTerrain& terrain) const {
  EntryCheck c;
  std::array<RepositionStop, kMaxRepositionStops> stops;
  const int n = reposition.Preview(frame, &stops);
  c.clearance_m = -std::numeric_limits<double>::infinity();
  if (n == 0) return c;
  c.clearance_m = std::numeric_limits<double>::infinity();
  c.min_hip_radial_m = std::numeric_limits<double>::infinity();
  c.reachable = true;
  const LegKinematics& kin = model_.kinematics();
  const Mat3 R_WS = RotationFromRollPitchYaw(0.0, 0.0, frame.yaw_rad);
  for (int k = 0; k < n; ++k) {
    const RepositionStop& s = stops[k];
    const Vec3 body_S(s.c_S_m.x(), s.c_S_m.y(), s.h_S_m);
    const Vec3 p_WB = frame.o_W_m + R_WS * body_S;
    for (int i = 0; i < kNumLimbs; ++i) {
      const Vec3 p_BF = s.feet_S_m[i] - body_S;   // the body level with S's axes
      Vec3 q;
      const IkStatus ik = kin.InverseKinematics(i, p_BF, &q);   // clamped if out of reach
      if (s.stance[i]) {
        c.reachable = c.reachable && ik == IkStatus::kOk;
        c.min_hip_radial_m = std::fmin(c.min_hip_radial_m, RadialFromHipYawAxisM(kin, i, p_BF));
      }
      c.clearance_m = std::fmin(c.clearance_m, LegClearance(model_, config_.envelope, i, q, p_WB, R_WS, terrain));
    }
  }
  return c;
}

TripodPlacementResult TripodPlacement::Place(const ControlInput& in, const ModePose& pose,
                                             const FootReposition& reposition, const KnownTerrain& terrain,
                                             ModePose* placed) const {
  TripodPlacementResult r;
  placed->foot_pos_B_m = pose.foot_pos_B_m;
  r.pose_B_m = pose.foot_pos_B_m;
  // Only the boxes that stand above the ground under the feet (a box the robot stands on is ground).
  const RepositionFrame frame0 = reposition.Frame(in, pose);
  const double ground_z = frame0.o_W_m.z() - model_.foot_radius_m;
  KnownTerrain near;
  for (int k = 0; k < terrain.count; ++k)
    if (terrain.boxes[k].max_W_m.z() > ground_z + config_.ground_tolerance_m) near.Add(terrain.boxes[k]);
  if (near.empty()) {
    r.ok = true;
    r.clearance_m = std::numeric_limits<double>::infinity();
    return r;
  }
  // Backing off: away from the nearest box, horizontally, in S.
  const Mat3 R_WS = RotationFromRollPitchYaw(0.0, 0.0, frame0.yaw_rad);
  Vec2 away_S = Vec2::Zero();
  double nearest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < near.count; ++k) {
    const Vec3 body(frame0.o_W_m.x(), frame0.o_W_m.y(), 0.5 * (near.boxes[k].min_W_m.z() + near.boxes[k].max_W_m.z()));
    const Vec3 from = body - body.cwiseMax(near.boxes[k].min_W_m).cwiseMin(near.boxes[k].max_W_m);
    const Vec2 from_S = (R_WS.transpose() * Vec3(from.x(), from.y(), 0.0)).head<2>();
    if (from_S.norm() < nearest && from_S.norm() > 1e-9) {
      nearest = from_S.norm();
      away_S = from_S / from_S.norm();
    }
  }
  const int n_turns = static_cast<int>(std::floor(config_.max_turn_rad / config_.turn_step_rad + 1e-9));
  const int n_backs = away_S.squaredNorm() > 0.0 ? static_cast<int>(std::floor(config_.max_back_off_m / config_.back_off_step_m + 1e-9)) : 0;
  ModePose& turned = *placed;   // the body-frame pose first, then its S-frame targets
  for (int j = 0; j <= n_backs; ++j) {
    const Vec2 d_S = (j * config_.back_off_step_m) * away_S;
    for (int k = 0; k <= 2 * n_turns; ++k) {
      // 0, +step, -step, +2 step, -2 step, ...
      const double psi = k == 0 ? 0.0 : ((k + 1) / 2) * config_.turn_step_rad * (k % 2 == 1 ? 1.0 : -1.0);
      const double cos_psi = std::cos(psi), sin_psi = std::sin(psi);
      for (int i = 0; i < kNumLimbs; ++i) {
        const Vec3& p = pose.foot_pos_B_m[i];
        turned.foot_pos_B_m[i] = k == 0 ? p : Vec3(cos_psi * p.x() - sin_psi * p.y(), sin_psi * p.x() + cos_psi * p.y(), p.z());
      }
      ++r.candidates;
      const bool model_pose = j == 0 && k == 0;
      if (!model_pose && !Reachable(turned)) continue;
      r.pose_B_m = turned.foot_pos_B_m;
      if (j > 0)
        for (int i = 0; i < kNumLimbs; ++i) placed->foot_pos_B_m[i] += Vec3(d_S.x(), d_S.y(), 0.0);
      const EntryCheck c = CheckEntry(reposition.Frame(in, *placed), reposition, near);
      if (c.clearance_m >= config_.margin_m &&
          (model_pose || (c.reachable && c.min_hip_radial_m >= config_.min_hip_radial_m))) {
        r.ok = true;
        r.turn_rad = psi;
        r.back_off_S_m = d_S;
        r.clearance_m = c.clearance_m;
        return r;
      }
    }
  }
  r.pose_B_m = pose.foot_pos_B_m;
  placed->foot_pos_B_m = pose.foot_pos_B_m;
  return r;
}

}  // namespace alphred

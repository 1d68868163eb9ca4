// The biped's pick requests (behavior/biped_pick_desk.h).
#include "behavior/biped_pick_desk.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace alphred {

BipedPickDesk::BipedPickDesk(const RobotModel& model, const BipedPickConfig& config) : model_(model), config_(config) {}

void BipedPickDesk::Take(const ControlInput& in, double ground_z_m, double max_height_m) {
  const TaskRequest& r = in.command.task;
  if (r.kind != TaskKind::kPick || r.index == last_index_) return;
  last_index_ = r.index;
  if (count_ >= kMaxTaskRecords) return;   // the record is full: further tasks are not kept
  const int k = count_++;
  TaskRecord& rec = records_[k];
  rec = TaskRecord{};
  rec.index = r.index;
  rec.kind = r.kind;
  rec.t_request_s = rec.t_start_s = rec.t_end_s = in.t_s;
  rec.status = TaskStatus::kRefused;
  results_.checks[k] = BipedShelfCheck{};
  results_.placements[k] = Vec3::Zero();
  results_.turned[k] = false;
  const ManipulationTools* tools = model_.tools();
  if (tools == nullptr || tools->faced_limb < 0) {
    rec.reason = "the robot has no manipulation tools";
    return;
  }
  // Where the box is in the body's heading, and which pair of its side faces lies across it.
  const Mat3 R_WB = in.state->q_WB.toRotationMatrix();
  const Vec3 c_B = R_WB.transpose() * (r.point_W_m - in.state->p_WB_m);
  const double a = model_.limbs[tools->faced_limb].limb_angle_rad;
  const Vec3 u(std::cos(a), std::sin(a), 0.0), y = Vec3::UnitZ().cross(u);
  const double body_yaw = std::atan2(R_WB(1, 0), R_WB(0, 0));
  const double yaw_y = r.package_yaw_rad + 0.5 * std::numbers::pi - body_yaw;   // the package's y axis in B
  const Vec3 n_y(std::cos(yaw_y), std::sin(yaw_y), 0.0);
  const double cos_y = std::min(1.0, std::abs(n_y.dot(y)));
  const bool turned = cos_y < std::sqrt(0.5);   // the package's x faces lie across the heading
  const double yaw_off = turned ? std::acos(std::min(1.0, std::abs(n_y.dot(u)))) : std::acos(cos_y);
  const Vec3& size = r.package_size_m;
  const Vec3 size_K = turned ? Vec3(size.y(), size.x(), size.z()) : size;
  results_.turned[k] = turned;
  results_.placements[k] = Vec3(c_B.dot(u), c_B.dot(y), yaw_off);

  BipedShelfStudy study;
  study.body_height_m = max_height_m;
  study.box_mass_kg = config_.planning_mass_kg;
  // The faced stance foot as it stands: the body centres the CoM between the bars, so it sits
  // a few centimetres off the biped pose's feet (3.9 cm in biped_shelf_pick).
  const int faced = tools->faced_limb;
  study.faced_foot_far_m =
      model_.kinematics().FootPosition(faced, in.sensors->q_rad.segment<3>(3 * faced)).dot(u) + model_.foot_radius_m;
  const double support_z = r.point_W_m.z() - 0.5 * size.z() - ground_z_m;
  BipedShelfCheck& check = results_.checks[k];
  check = CheckBipedShelfGrasp(model_, size_K, support_z, study);
  const Vec3& p = results_.placements[k];
  if (check.verdict == ShelfVerdict::kInvalidInput || check.verdict == ShelfVerdict::kOutOfReach)
    rec.reason = check.reason;
  else if (std::abs(p.y()) > config_.lateral_tol_m)
    rec.reason = "refused before contact: the box is not on the faced limb's heading (more than 5 cm off): position the robot first";
  else if (p.z() > config_.yaw_tol_rad)
    rec.reason = "refused before contact: the box's clamped faces are turned more than 10 deg from the pads: position the robot first";
  else if (p.x() > check.d_max_m + config_.reach_tol_m)
    rec.reason = "refused before contact: the box lies beyond the free pair's reach from the biped at its highest body (tasks[i].grasp.window_m)";
  else if (p.x() < check.d_min_m - config_.reach_tol_m)
    rec.reason = "refused before contact: the box lies nearer than the free pair's reach from the biped (tasks[i].grasp.window_m)";
  else
    rec.reason = "refused before contact: the box is within the free pair's reach, but the biped pick's scan, clamp and lift are not in this build";
}

}  // namespace alphred

#include "behavior/manip_task_desk.h"

namespace alphred {

ManipTaskDesk::ManipTaskDesk(const RobotModel& params) : params_(params) {
  // The belly pose: the support (the ground) lies the caster pose's base height below B; the
  // box goes onto the body's top face at the magnet's site.
  study_.ground_z_B_m = -params.ModePoseByName("caster").base_height_m;
  if (const Magnet* magnet = params.magnet()) {
    study_.top_z_B_m = magnet->pos_B_m.z();
    study_.magnet_radius_m = magnet->radius_m;
  }
}

void ManipTaskDesk::Reset() { last_index_ = -1; }

void ManipTaskDesk::Take(const ControlInput& in, bool at_rest) {
  const TaskRequest& r = in.command.task;
  const bool manipulation = r.kind == TaskKind::kPick || r.kind == TaskKind::kCarryTo || r.kind == TaskKind::kDrop;
  if (!manipulation || r.index == last_index_) return;
  last_index_ = r.index;
  if (count_ >= kMaxTaskRecords) return;   // the record is full: further tasks are not kept
  TaskRecord& rec = records_[count_];
  task::GraspChoice& grasp = grasps_[count_];
  ++count_;
  rec = TaskRecord{};
  grasp = task::GraspChoice{};
  rec.index = r.index;
  rec.kind = r.kind;
  rec.t_request_s = in.t_s;
  rec.t_start_s = in.t_s;
  rec.t_end_s = in.t_s;
  rec.status = TaskStatus::kRefused;
  if (!at_rest) {
    rec.reason = "the robot is rolling: stop on the casters before a manipulation task";
  } else if (r.kind != TaskKind::kPick) {
    rec.reason = "no package is held (no pick-up has completed)";
  } else {
    grasp = task::ChooseBellyGrasp(params_, r.package_size_m, study_);
    rec.reason = grasp.check.verdict == task::GraspVerdict::kGraspable
                     ? "the box passes the geometry check, but the scan, clamp and lift behaviours are not in this build"
                     : grasp.check.reason;
  }
}

}  // namespace alphred

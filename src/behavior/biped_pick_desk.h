// The scenario's `pick` as the biped mode takes it (D 5.3: "box higher -> biped on the front
// limb and the one opposite; the two side limbs scan and clamp"): standing on the two bars, the
// free pair is the manipulation pair (robot.yaml limb_pairs), the box on a shelf in front of the
// faced limb. Each new pick request gets a TaskRecord at once, before any contact:
//   geometry   behavior/biped_shelf_grasp.h at the mode's highest body (BipedConfig::
//              max_height_m), the shelf's top taken under the box's a-priori pose (its centre
//              less half its height, above the ground under the bars), the faced stance foot
//              where it stands (the encoders): refused when no centre distance lets both pads
//              reach its faces at that height;
//   placement  where the box is (its scenario pose seen from the state estimate): its centre
//              on the faced limb's heading within lateral_tol_m, its clamped faces (the pair of
//              side faces nearest across the heading) within yaw_tol_rad, its centre inside the
//              geometry's window of distances widened by reach_tol_m; else refused with which
//              of them fails.
// A box that passes every check is refused too, with that reason: the biped pick's scan, clamp,
// lift and set-down are not in this build (docs/manipulation.md "The biped shelf pick").
// Other kinds of request are not the biped's: they are left for no mode to take, as before.
// Fixed storage, no allocation: Take() runs in the control cycle.
#pragma once

#include <array>

#include "behavior/biped_shelf_grasp.h"
#include "behavior/mode_task_state.h"
#include "behavior/task_activity.h"
#include "control/controller.h"
#include "model/robot_model.h"

namespace alphred {

struct BipedPickConfig {
  double lateral_tol_m = 0.05;    // the box's centre off the faced limb's heading
  double yaw_tol_rad = 0.1745;    // the clamped faces off the pads' (10 deg)
  double reach_tol_m = 0.02;      // the window widened by the estimate's drift
  // The CoM figure's box mass (the robot learns the mass only after lift-off, D 5.2.4): the
  // heaviest D 5.4 tested, 3 kg.
  double planning_mass_kg = 3.0;
};

class BipedPickDesk {
 public:
  // Keeps a reference to model.
  BipedPickDesk(const RobotModel& model, const BipedPickConfig& config = {});
  BipedPickDesk(RobotModel&&, const BipedPickConfig& = {}) = delete;

  // A new pick request in in.command (a new TaskRequest::index of kind pick) gets its record:
  // the robot stands in biped with the hip-yaw plane max_height_m at most above the ground
  // ground_z_m (world z under the bars).
  void Take(const ControlInput& in, double ground_z_m, double max_height_m);
  void Reset() { last_index_ = -1; }   // forgets the last request taken (the records stay)

  int count() const { return count_; }
  const TaskRecord& record(int k) const { return records_[k]; }
  const BipedShelfCheck& check(int k) const { return results_.checks[k]; }
  // Record k's box as the robot saw it: along the heading, across it (m), the clamped faces'
  // yaw off the pads' (rad); and whether the pads clamp the package's x faces (turned).
  const Vec3& placement(int k) const { return results_.placements[k]; }
  bool turned(int k) const { return results_.turned[k]; }
  void SaveResults(ModeTaskState* out) const;   // behavior/mode_task_state.cc
  void LoadResults(const ModeTaskState& in);

 private:
  const RobotModel& model_;
  BipedPickConfig config_;
  int last_index_ = -1;
  int count_ = 0;
  std::array<TaskRecord, kMaxTaskRecords> records_{};
  BipedPickResults results_;
};

}  // namespace alphred

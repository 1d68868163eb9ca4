// TripodPlacement: the tripod pose turned about the body so that the entry's legs keep clear
// of the terrain the robot knows (behavior/known_terrain.h). The entry (FootReposition) walks
// the feet into the robot model's "tripod" pose in the support frame S latched where the robot
// stands (origin at the body's x-y, x along its heading); a pose foot lands at
// p_S = Rz(psi) p_B + b u (x, y of the model pose's foot, psi = 0 and b = 0 the model pose
// itself): the pose turned by psi about the body and backed off by b along u, the horizontal
// direction from the nearest known box to the body. For b = 0, step, 2 step, ... up to
// max_back_off_m, and for each the turns psi = 0, +d, -d, +2d, -2d, ... up to +-max_turn_rad
// (a turn before a back-off: the body stays where the user walked it), the first that passes:
//   - every foot of the turned pose reachable (IK, model/leg_kinematics.h) and the pose's
//     whole-body CoM inside its triangle by more than min_com_margin_m (TripodMode::CanEnter's
//     test of the model pose);
//   - at every stop of the body on the entry's way (FootReposition::Preview: each shift before
//     a lift, each placed foot, the final centring), each leg, its joints from the IK of its
//     foot with the body level at S's heading, clears every known box that stands above the
//     ground the feet stand on by at least margin_m (LegClearance: the link capsules and the
//     foot sphere);
//   - for a turned pose (psi != 0), at every stop each standing foot within the legs' reach
//     and joint limits and at least min_hip_radial_m out from its hip-yaw axis
//     (behavior/hip_yaw_clearance.h: nearer, the hip yaw's IK is near-singular). A turn that
//     moves the stance's triangles can make the entry's shifts carry the body over a foot
//     (mode_tour seed 3 at psi = -17.5 deg: foot 4 crossed its hip axis and the robot fell);
//     the model pose's own entry is the primitive's, swept without terrain.
// The first candidate that passes is the pose; none: the entry is refused. Without a known
// box above the ground the model pose is taken untouched (psi = 0, no other test), so a
// scenario without terrain near the robot enters exactly as before. Allocates nothing.
#pragma once

#include "behavior/foot_reposition.h"
#include "behavior/known_terrain.h"
#include "behavior/leg_clearance.h"
#include "behavior/whole_body_com.h"
#include "model/robot_model.h"

namespace alphred {

struct TripodPlacementConfig {
  // A leg's least distance from a known box at the previewed stops. The preview is the plan,
  // the body sways about it: tripod_press's model-pose entry previews 1.4 cm from its wall
  // and passes 0.1 cm from it in MuJoCo's truth, without touching; mode_tour's model pose
  // previews -2.5 cm (limb 1's femur in the wall, which rocks the body off limb 3).
  double margin_m = 0.01;
  double max_turn_rad = 0.5236;      // 30 deg either way
  double turn_step_rad = 0.04363;    // 2.5 deg
  double max_back_off_m = 0.15;      // away from the nearest box
  double back_off_step_m = 0.025;
  double ground_tolerance_m = 0.02;  // a box whose top is this little above the feet's ground is ground
  double min_com_margin_m = 0.0;     // TripodConfig::min_margin_m
  double min_hip_radial_m = 0.08;    // a turned pose's standing feet out from their hip-yaw axes
  LegEnvelope envelope;
};

struct TripodPlacementResult {
  bool ok = false;
  double turn_rad = 0.0;        // psi
  Vec2 back_off_S_m = Vec2::Zero();   // b u, in S (x along the heading the entry started with)
  LimbArray3 pose_B_m = ZeroLimbArray3();   // the turned pose in the body frame (the free foot's held place)
  double clearance_m = 0.0;     // the least leg clearance over the entry's stops (+inf: no box near)
  int candidates = 0;           // how many psi were tried
};

class TripodPlacement {
 public:
  TripodPlacement(const RobotModel& model, const TripodPlacementConfig& config = {});
  TripodPlacement(RobotModel&&, const TripodPlacementConfig& = {}) = delete;   // keeps a reference

  // The pose to enter from the robot's state now: `placed` gets `pose` with its feet at the
  // targets p_S above, for FootReposition::Start (its other fields untouched; `placed` must be
  // a copy of `pose`).
  // `reposition` is the entry's primitive (its frame and preview).
  TripodPlacementResult Place(const ControlInput& in, const ModePose& pose, const FootReposition& reposition,
                              const KnownTerrain& terrain, ModePose* placed) const;

  // Over the entry's stops from `frame`: the legs' least clearance from `terrain` (+inf
  // without boxes; -inf when the preview finds no way), and the standing feet's least
  // distance out from their hip-yaw axes and whether each was within reach. Public for the tests.
  struct EntryCheck {
    double clearance_m = 0.0;
    double min_hip_radial_m = 0.0;
    bool reachable = false;
  };
  EntryCheck CheckEntry(const RepositionFrame& frame, const FootReposition& reposition,
                        const KnownTerrain& terrain) const;

 private:
  bool Reachable(const ModePose& pose) const;

  const RobotModel& model_;
  TripodPlacementConfig config_;
  WholeBodyCom com_;
};

}  // namespace alphred

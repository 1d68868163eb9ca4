// Can the biped's free pair take a box off a shelf? D 5.3: "box higher -> biped on the front
// limb and the one opposite; the two side limbs scan and clamp"; D 5.4 moved box 4 with 1.5 kg
// from a 1.02 m shelf. Before any contact the pick asks, for the robot standing in biped at a
// body height h (the hip-yaw plane above the ground, level):
//   reach    the box centred at d along the faced limb's heading u (B frame, from the body's
//            centre), on a support z_s above the ground: both pads flush on its side faces at
//            the faces' centres, z_B = z_s + H/2 - h (task::SolvePadPair, every joint inside
//            its range, either pad pose of task::PadPose: hinge down or up); the window
//            [d_min, d_max] of centres, searched from d = 0 out to d_search_max_m.
//   foot     the faced stance foot at the biped pose (robot.yaml modes.biped), or where it
//            stands (BipedShelfStudy::faced_foot_far_m), reaches faced_foot_far_m along u
//            (sphere centre plus radius; its bar of wings lies across u). A shelf that stands on the ground in front of the robot has its face
//            beyond that foot, so the box's near face (d - L/2, L its extent along u) must be
//            there too: the box is reachable off such a shelf when d_max - L/2 >= the foot's
//            far edge; otherwise the shelf must overhang the foot by overhang_needed_m.
//   balance  with the box held at d_max (its weight m g at its centre, a known load the pads
//            carry) the whole robot's CoM, c = (M c_robot + m c_box) / (M + m) (behavior/
//            whole_body_com.h at the stance legs' biped pose and the free legs' pad solution),
//            inside the two bars' support polygon (behavior/support_polygon.h): its margin.
// Pure functions, fixed size: no allocation, no throw (the control cycle runs it once per
// pick request).
#pragma once

#include <array>
#include <cstdint>
#include <limits>

#include "core/types.h"
#include "model/robot_model.h"
#include "task/grasp_feasibility.h"

namespace alphred {

struct BipedShelfStudy {
  double body_height_m = 0.56;    // the hip-yaw plane above the ground (BipedConfig::max_height_m)
  double box_mass_kg = 0.0;       // for the balance figure (the a-priori or a guessed mass)
  double d_search_max_m = 0.9;    // box centre along u: the search's end
  // The faced stance foot's far edge along u where it stands (the encoders through the
  // kinematics, plus the foot radius); NaN: at the biped pose of robot.yaml.
  double faced_foot_far_m = std::numeric_limits<double>::quiet_NaN();
  double step_m = 0.0025;
};

enum class ShelfVerdict : std::uint8_t {
  kReachable,       // both pads reach the faces with the near face beyond the faced foot
  kOverFacedFoot,   // reachable only with the box's near face nearer than the faced stance foot
  kOutOfReach,      // no centre distance where both pads reach the faces at the shelf's height
  kInvalidInput,    // no tools or wings, non-finite or non-positive sizes, a bad study
};
const char* ToString(ShelfVerdict verdict);

struct BipedShelfCheck {
  ShelfVerdict verdict = ShelfVerdict::kInvalidInput;
  task::PadReach reach = task::PadReach::kInvalidInput;   // the closest pad reach over d
  double body_height_m = 0.0;          // the study's
  double face_centre_z_B_m = 0.0;      // the faces' centres above the hip-yaw plane
  double d_min_m = 0.0, d_max_m = 0.0; // the window of centres along u (not kOutOfReach)
  double near_face_max_m = 0.0;        // d_max - L/2
  double faced_foot_far_m = 0.0;       // the faced stance foot's far edge along u
  double overhang_needed_m = 0.0;      // faced_foot_far - near_face_max (> 0: kOverFacedFoot)
  double com_margin_m = 0.0;           // the CoM with the box at d_max inside the bars (m)
  Vec3 com_B_m = Vec3::Zero();         // that CoM (B)
  // The configuration at d_max: every leg's joints (the stance legs at the biped pose, the free
  // pair's pad solutions, which also hold the servo and passive pad angles), wings down.
  JointVector q_rad = JointVector::Zero();
  std::array<task::PadSolution, 2> pads{};   // model.roles.manipulation's order
  // A literal for summary.json: why the pick is refused ("" when kReachable).
  const char* reason = "";
};

// size_m: the box's extent along u, its width across the clamped faces, its height (m);
// support_z_m: the shelf's top above the ground under the stance feet (m).
BipedShelfCheck CheckBipedShelfGrasp(const RobotModel& model, const Vec3& size_m, double support_z_m,
                                     const BipedShelfStudy& study = {});

}  // namespace alphred

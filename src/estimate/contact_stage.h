// ContactStage: foot contact as a stage of estimation (beside the state estimator, before
// the controllers), not of control. Each control cycle it turns the sensors, the body
// estimate and what the contact schedule and the plan expect of each foot into the contact
// decision the limb state machines run on and the probabilities the state estimator anchors
// feet with (estimate/contact_estimator.h: switch, schedule, foot height and leg force
// fused), or passes the raw foot switch (`contact_estimator: switch`, and the stand
// controller, which has no schedule).
//
// It reads three messages and writes one (all fixed size, for mailboxes):
//   ContactExpectation  the behaviour layer: scheduled stance / timing per foot and, with a
//                       trajectory plan, the terrain the plan puts under the foot;
//   SupportState        the controller's last cycle: legs it holds in stance, the ground
//                       plane it fitted under the body (expected ground without a plan);
//   ContactReport       its output.
// Update() allocates nothing and throws nothing.
#pragma once

#include <array>

#include "core/types.h"
#include "estimate/body_state.h"
#include "estimate/contact_estimator.h"
#include "hal/robot_io.h"
#include "model/leg_kinematics.h"
#include "model/robot_model.h"

namespace alphred {

// Where the measured contact comes from.
enum class ContactSource {
  kFused,    // ContactEstimator's decision (with hysteresis)
  kSwitch,   // the raw foot switch, for comparison
};
// The scenario's spelling (`contact_estimator:`): "fused", "switch".
const char* ToString(ContactSource source);

struct FootExpectation {
  bool scheduled_stance = true;   // C_i(t) of the contact schedule, D (3.2); true while standing
  double elapsed_s = 0.0;         // since the scheduled stance / swing began (+inf: standing)
  double remaining_s = 0.0;       // until it ends (+inf: standing)
  bool ground_from_plan = false;  // ground_z_W_m is the plan's terrain under the foot
  double ground_z_W_m = 0.0;      // foot-sphere-bottom ground height, world z
};

struct ContactExpectation {
  std::array<FootExpectation, kNumLimbs> feet{};
};

// The plane z = z_W_m + slope_W . (xy - anchor_xy_W_m) under the body (LocomotionController).
struct GroundPlaneEstimate {
  double z_W_m = 0.0;
  Vec2 slope_W = Vec2::Zero();
  Vec2 anchor_xy_W_m = Vec2::Zero();
  double At(const Vec2& xy_W_m) const { return z_W_m + slope_W.dot(xy_W_m - anchor_xy_W_m); }
};

struct SupportState {
  std::array<bool, kNumLimbs> stance_owned{true, true, true, true};
  GroundPlaneEstimate ground;
  // The mode holds the body still (lying stopped on its casters): it does not turn, and the
  // estimator may take that as a measurement (EstimatorInput::body_still).
  bool body_still = false;
  // The mode holds the body parked on its casters (lying, no roll commanded, also while the pads
  // move a box): it does not translate (EstimatorInput::body_parked).
  bool body_parked = false;
};

struct ContactReport {
  ContactSource source = ContactSource::kFused;
  std::array<bool, kNumLimbs> contact{true, true, true, true};   // the decision the limbs run on
  ContactEstimates estimates{};   // the fused estimate (kFused only)
  std::array<bool, kNumLimbs> switch_closed{};
};

struct ContactStageConfig {
  ContactSource source = ContactSource::kFused;
  ContactEstimatorConfig estimator;
};

class ContactStage {
 public:
  // Throws std::invalid_argument naming the field for an inconsistent estimator config.
  ContactStage(const RobotModel& params, const ContactStageConfig& config);

  // The next Update() starts every foot in stance (the limbs start there too).
  void Reset() { started_ = false; }
  void Update(double t_s, const hal::SensorFrame& sensors, const BodyState& state, const ContactExpectation& expect,
              const GroundPlaneEstimate& ground, ContactReport* out);

  ContactSource source() const { return config_.source; }
  const ContactEstimator& estimator() const { return estimator_; }

 private:
  ContactStageConfig config_;
  const LegKinematics& kinematics_;   // the model's
  ContactEstimator estimator_;
  bool started_ = false;
};

// The probability per foot the state estimator anchors with (EstimatorInput): fused, a foot
// counts only where the controller stands on it, the decision says contact and the limb
// holds the leg in stance (with the raw probability the heavy-feet amble drifted 7 %, NEES
// 32; this way 1.6 %, NEES 9); switch, the switch as 1 / 0. `support` nullptr: no controller
// report yet (every leg counts as held).
std::array<double, kNumLimbs> AnchorProbabilities(const ContactReport& report, const SupportState* support);

// Before any contact report: the switches speak.
std::array<double, kNumLimbs> SwitchProbabilities(const hal::SensorFrame& sensors);

}  // namespace alphred

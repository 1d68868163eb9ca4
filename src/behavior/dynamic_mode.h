// DynamicMode: D 2.1's dynamic stance, the narrow rectangular stance the trot of chapters 3-4
// runs in, as a mode of the machine (behavior/mode_machine.h). D 2.1 moves between the
// omni-directional and the dynamic stance through omni; we make the change quasi-static:
//   entering  FootReposition from the stance it stands in to the dynamic pose, one foot at
//             a time with the CoM inside the other three feet's triangle (D 2.1);
//   active    the scenario's legged controller (controller: mpc | pd | stand) in the dynamic
//             pose, on the behaviour's gait schedule, under the user's command;
//   exiting   the gait is stood down by the machine; once the body is at rest on four feet
//             for `rest_hold_s`, FootReposition back to omni's pose.
// Failures: a failed entry step puts the foot back down and walks the feet back to omni's
// pose (kFailed, in omni's stance); a failed exit step is retried once from the recovered
// stance; a second failure holds the recovered four-foot stand (kFailed, kSafeStand).
#pragma once

#include <memory>

#include "behavior/foot_reposition.h"
#include "behavior/mode_behavior.h"
#include "behavior/reposition_sequence.h"

namespace alphred {

struct DynamicModeConfig {
  FootRepositionConfig reposition;
  double rest_hold_s = 0.3;            // at rest on four feet this long before the exit steps
  double rest_speed_mps = 0.08;        // "at rest" (the machine's own thresholds)
  double rest_yaw_rate_radps = 0.25;
};

class DynamicMode final : public ModeBehavior {
 public:
  // `legged`: the scenario's legged controller built in the dynamic pose. Keeps `model`.
  DynamicMode(const RobotModel& model, std::unique_ptr<Controller> legged, const DynamicModeConfig& config = {});
  DynamicMode(RobotModel&&, std::unique_ptr<Controller>, const DynamicModeConfig& = {}) = delete;

  const char* name() const override { return legged_->name(); }   // summary.json's controller name
  LocomotionMode mode() const override { return LocomotionMode::kDynamic; }
  void Configure(const ControllerContext& context) override;
  bool CanEnter(const ControlInput& in, const char** why) const override;
  void Activate(const ControlInput& in) override;
  void ActivateInMode(const ControlInput& in) override;
  void RequestExit() override;
  void Deactivate() override;
  void Reset() override;
  ControlStatus Update(const ControlInput& in, hal::JointCommand& out) override;
  ModeProgress progress() const override;
  void Expect(double t_s, ContactExpectation* out) const override;
  const BodyReference& reference() const override;
  ControllerStats stats() const override { return legged_->stats(); }

  const FootReposition& reposition() const { return sequence_.reposition(); }
  // The controller commanding the limbs now: the legged controller while it runs (active, or
  // standing down before the exit steps), this mode while it repositions the feet.
  const Controller& commanding() const { return Repositioning() ? static_cast<const Controller&>(*this) : *legged_; }
  // The legged controller it runs, to reconfigure between cycles (e.g. the MPC's payload).
  Controller& legged() { return *legged_; }

 private:
  enum class Stage : std::uint8_t { kEnter, kReturn, kActive, kWaitRest, kExit, kExitRetry, kDone, kFailed, kSafe };
  void ReportSupport(double t_s);
  bool Repositioning() const { return stage_ != Stage::kActive && stage_ != Stage::kWaitRest; }

  const RobotModel& model_;
  DynamicModeConfig config_;
  std::unique_ptr<Controller> legged_;
  RepositionSequence sequence_;   // the entry, the return after a failed entry, the exit and its retry
  const ModePose& omni_;
  const ModePose& dynamic_;
  bool feasible_;   // both stances admit the support margin on every triangle
  Stage stage_ = Stage::kDone;
  bool exit_requested_ = false;
  const char* reason_ = "";
  double rest_since_s_ = -1.0;
  GroundPlaneEstimate ground_;   // held while repositioning
};

}  // namespace alphred

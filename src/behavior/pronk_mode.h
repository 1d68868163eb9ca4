// PronkMode: pronking, D Fig. 2.4e ("jumping / pronking mode"), as a ModeBehavior
// (behavior/mode_behavior.h). D shows the mode and gives no numbers; the design is ours and
// docs/modes.md "Pronk" describes it.
//
// All four feet push together and leave the ground together (the pronk gait: every phase
// offset 0, gait/gait_schedule.h), so each hop is a stance of T_s and a flight of T_f with no
// foot down. The stance forces come from the convex MPC (D 4.3) whose horizon holds the
// flight stages as stages with no force variable (the ballistic body, mpc/mpc_problem.h),
// about the hop reference of control/hop_reference.h; the landing is the limb state
// machines' (D 4.1): a foot that lands before its touchdown time goes TD -> ETD -> ST, one
// that finds no ground on time reaches down (LTD), a bounce reaches down again.
//
// Stages (each with its own end condition):
//   entering  kEnter      FootReposition (behavior/foot_reposition.h) from omni's stance to
//                         the dynamic stance, one foot at a time, the CoM inside the other
//                         three feet (D 2.1: every mode through omni);
//             kSettleIn   four feet down, the MPC holding the dynamic stance at its height
//                         for settle_s; the pronk's schedule starts then;
//   active    kHopping    the pronk under in.command.velocity, ramped at max_accel_mps2
//                         (a hop changes speed only through its stance impulse);
//   exiting   kStopping   the command ramps to zero; at the first mid-stance with all four
//                         feet landed (ST / ETD) the schedule becomes the stand gait;
//             kSettleOut  standing until the body is at rest (rest_speed_mps,
//                         rest_yaw_rate_radps) and settle_s has passed;
//             kExit       FootReposition back to omni's stance (once more from the recovered
//                         stance if a step fails: kExitRetry); then kDone.
// Failures: an entry step that fails puts its foot back and walks back to omni's stance
// (kReturn, then kFailed with the reason); a safe stand of the MPC (too many failures) holds
// the MPC's damping stand (kSafe: ControlStatus::kSafeStand, "pronk: the MPC gave up (safe
// stand)"); a reposition that cannot recover holds its four-foot stand (kSafe).
// ActivateInMode (a scenario that starts in pronk, in the dynamic stance): kSettleIn at once.
//
// Update() allocates nothing and throws nothing.
#pragma once

#include <cstdint>
#include <memory>

#include "behavior/foot_reposition.h"
#include "behavior/reposition_sequence.h"
#include "behavior/mode_behavior.h"
#include "gait/gait_schedule.h"
#include "model/robot_model.h"

namespace alphred {

struct PronkConfig {
  // The hop: stance T_s and flight T_f (the gait's swing), s. T_f sets the take-off speed
  // g T_f / 2 and the apex g T_f^2 / 8 (0.15 s: 0.74 m/s, 2.8 cm); the stance dips by
  // (g T_f / 2) T_s / pi (5.9 cm). Longer flights need more knee travel at landing.
  double stance_s = 0.25;
  double flight_s = 0.15;
  double settle_s = 0.5;             // standing before the first hop and after the last
  double max_accel_mps2 = 0.5;       // ramp of the velocity command, m/s^2 (and rad/s^2 for yaw)
  double rest_speed_mps = 0.05;      // kSettleOut: at rest below this body speed ...
  double rest_yaw_rate_radps = 0.1;  // ... and this yaw rate
  double max_stop_wait_s = 2.0;      // kStopping gives up waiting for a clean landing after this
                                     // and stands at the next mid-stance whatever the feet say
  FootRepositionConfig reposition;
};

// Throws ConfigError(file "pronk", key) on a bad value.
void Validate(const PronkConfig& config);

class PronkMode final : public ModeBehavior {
 public:
  // `legged`: the scenario's legged controller built in the dynamic pose (the MPC locomotion
  // controller; CanEnter refuses another). Keeps `model`.
  PronkMode(const RobotModel& model, std::unique_ptr<Controller> legged, const PronkConfig& config = {});
  PronkMode(RobotModel&&, std::unique_ptr<Controller>, const PronkConfig& = {}) = delete;

  const char* name() const override { return legged_->name(); }   // summary.json's controller name
  LocomotionMode mode() const override { return LocomotionMode::kPronk; }

  // The machine's context, with the mode's own schedule (the pronk's, restarted at each
  // entry, the one Expect() reports) in place of the behaviour's, and no plan.
  void Configure(const ControllerContext& context) override;
  // The MPC as the legged controller, both stances quasi-statically reachable, a level body
  // (|roll|, |pitch| <= kMaxEntryTilt_rad) and all four feet in contact.
  bool CanEnter(const ControlInput& in, const char** why) const override;
  void Activate(const ControlInput& in) override;
  void ActivateInMode(const ControlInput& in) override;
  void Deactivate() override;
  void Reset() override;
  ControlStatus Update(const ControlInput& in, hal::JointCommand& out) override;
  void RequestExit() override;
  ModeProgress progress() const override;
  void Expect(double t_s, ContactExpectation* out) const override;

  const BodyReference& reference() const override;
  ControllerStats stats() const override { return legged_->stats(); }

  enum class Stage : std::uint8_t {
    kEnter, kReturn, kSettleIn, kHopping, kStopping, kSettleOut, kExit, kExitRetry, kDone, kFailed, kSafe
  };
  Stage stage() const { return stage_; }
  const GaitSchedule& schedule() const { return schedule_; }
  // The ramped command the legged controller runs on now.
  const VelocityCommand& ramped_command() const { return ramped_; }
  const FootReposition& reposition() const { return sequence_.reposition(); }

  static constexpr double kMaxEntryTilt_rad = 0.1;

 private:
  void StartHopping(const ControlInput& in);
  void Ramp(const VelocityCommand& target, double dt_s);
  bool AllLanded() const;
  bool Repositioning() const;
  void ReportSupport(double t_s);
  ControlStatus UpdateReposition(const ControlInput& in, hal::JointCommand& out);

  const RobotModel& model_;
  PronkConfig config_;
  std::unique_ptr<Controller> legged_;
  RepositionSequence sequence_;   // the entry, the return after a failed entry, the exit and its retry
  const ModePose& omni_;
  const ModePose& dynamic_;
  bool feasible_;              // both stances admit the support margin on every triangle
  GaitSchedule schedule_;
  Stage stage_ = Stage::kDone;
  const char* reason_ = "";
  double t_stage_s_ = 0.0;     // when the current stage began
  double t_last_s_ = 0.0;
  bool exit_requested_ = false;
  VelocityCommand ramped_;
  GroundPlaneEstimate ground_;   // held while repositioning
};

const char* ToString(PronkMode::Stage stage);

}  // namespace alphred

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
// Sequence (every phase a stage below, each with its own end condition):
//   entering  kSettleIn   the dynamic stance, four feet down, the MPC standing the body at
//                         the stance's height for settle_s (the first hop's reference
//                         starts from rest);
//   active    kHopping    the pronk under in.command.velocity, ramped at max_accel_mps2
//                         (a hop changes speed only through its stance impulse);
//   exiting   kStopping   the command ramps to zero; at the first mid-stance with all four
//                         feet landed (ST / ETD) the schedule becomes the stand gait;
//             kSettleOut  standing until the body is at rest (rest_speed_mps,
//                         rest_yaw_rate_radps) and settle_s has passed: then kDone.
// A safe stand of the MPC (too many failures) ends the mode as kFailed, robot in the MPC's
// damping stand (ControlStatus::kSafeStand), reason "pronk: the MPC gave up (safe stand)".
// The way between omni's stance and the dynamic stance is the mode machine's quasi-static
// foot repositioning (mode_machine.h); this mode starts and ends in the dynamic stance.
//
// Update() allocates nothing and throws nothing.
#pragma once

#include <memory>

#include "behavior/mode_behavior.h"
#include "control/locomotion_controller.h"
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
};

// Throws ConfigError(file "pronk", key) on a bad value.
void Validate(const PronkConfig& config);

class PronkMode final : public ModeBehavior {
 public:
  // `stance` is the MPC stance strategy (control/mpc_stance.h) the mode's locomotion
  // controller runs; the pose is the model's "dynamic" one.
  PronkMode(const RobotModel& model, const PronkConfig& config, std::unique_ptr<StanceStrategy> stance);
  PronkMode(RobotModel&&, const PronkConfig&, std::unique_ptr<StanceStrategy>) = delete;

  const char* name() const override { return "pronk"; }
  LocomotionMode mode() const override { return LocomotionMode::kPronk; }

  // The machine's context: its support mailbox; the schedule is the mode's own (the pronk's,
  // restarted at each entry), the one Expect() reports.
  void Configure(const ControllerContext& context) override;
  // Level body (|roll|, |pitch| <= kMaxEntryTilt_rad) and all four feet in contact.
  bool CanEnter(const ControlInput& in, const char** why) const override;
  // Both start in the dynamic stance (the machine has repositioned the feet, or the scenario
  // started there): kSettleIn from now.
  void Activate(const ControlInput& in) override;
  void ActivateInMode(const ControlInput& in) override { Activate(in); }
  void Deactivate() override;
  void Reset() override;
  ControlStatus Update(const ControlInput& in, hal::JointCommand& out) override;
  void RequestExit() override;
  ModeProgress progress() const override;
  void Expect(double t_s, ContactExpectation* out) const override;

  const BodyReference& reference() const override { return locomotion_.reference(); }
  ControllerStats stats() const override { return locomotion_.stats(); }

  enum class Stage { kSettleIn, kHopping, kStopping, kSettleOut, kDone, kFailed };
  Stage stage() const { return stage_; }
  const GaitSchedule& schedule() const { return schedule_; }
  // The ramped command the locomotion controller runs on now.
  const VelocityCommand& ramped_command() const { return ramped_; }

  static constexpr double kMaxEntryTilt_rad = 0.1;

 private:
  void Ramp(const VelocityCommand& target, double dt_s);
  bool AllLanded() const;

  const RobotModel& model_;
  PronkConfig config_;
  GaitSchedule schedule_;
  LocomotionController locomotion_;
  Stage stage_ = Stage::kDone;
  const char* reason_ = "";
  double t_stage_s_ = 0.0;     // when the current stage began
  double t_last_s_ = 0.0;
  bool exit_requested_ = false;
  VelocityCommand ramped_;
};

const char* ToString(PronkMode::Stage stage);

}  // namespace alphred

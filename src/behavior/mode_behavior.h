// A mode of D 2.1 as the mode machine (behavior/mode_machine.h) drives it: entered from
// omni's stance, performed under the user's command, left back to omni's stance. Omni is
// the hub (D 2.1): every mode starts from and returns to omni's standing pose (the robot
// model's "omni" ModePose, four feet down, at rest), so the machine can chain any two
// modes through it (caster -> omni -> biped).
//
// A ModeBehavior is a Controller (control/controller.h) with the mode's phases inside it:
//   CanEnter(in, &why)  the mode's own precondition, checked in omni's stance before
//                       Activate(): e.g. the CoM inside the target support polygon. The
//                       machine checks the common ones first (estimator settled, four feet
//                       in contact, body near rest).
//   Activate(in)        begins the entry transition from the robot's state now.
//   ActivateInMode(in)  the scenario starts in this mode (its pose is the start pose): skip
//                       the entry, perform from the first cycle.
//   Update(in, out)     every control cycle: entering, then the mode under in.command, then
//                       exiting; writes every limb it claims; never allocates, never throws,
//                       never writes a non-finite value.
//   RequestExit()       begin the way back to omni's stance (no-op when already leaving).
//   progress()          where it is. kDone: back in omni's stance at rest, the machine
//                       deactivates it and hands the limbs to omni. kFailed: a transition
//                       could not complete; the mode has brought the robot to a safe state
//                       (omni's stance if it could, else its own damping sit or stand, then
//                       ControlStatus::kSafeStand) and `reason` says why.
//   Expect(t, out)      what the mode expects of each foot now (the contact stage's prior,
//                       estimate/contact_stage.h), in place of the gait schedule's.
// Quasi-static transitions (one foot at a time, the CoM kept inside the support polygon,
// behavior/support_polygon.h) report the margin each cycle; the machine keeps its minimum
// per transition for summary.json's `transitions[].min_support_margin_m`.
#pragma once

#include <limits>

#include <cstdint>

#include "behavior/task_activity.h"
#include "control/control_command.h"
#include "control/controller.h"
#include "estimate/contact_stage.h"

namespace alphred {

struct ModeTaskState;   // behavior/mode_task_state.h

enum class ModePhase : std::uint8_t { kEntering, kActive, kExiting, kDone, kFailed };

struct ModeProgress {
  ModePhase phase = ModePhase::kDone;
  // kFailed: why (a string literal, stable for the run); otherwise "".
  const char* reason = "";
  // The CoM's margin inside the support polygon now (SupportMargin); NaN when the mode does
  // not hold a quasi-static support now (rolling, trotting, pronking).
  double support_margin_m = std::numeric_limits<double>::quiet_NaN();
  // The legs hold the body on the ground again after a phase in which no foot anchored the
  // estimator (the caster mode's rise, after rolling), their sphere centres at world height
  // anchor_feet_z_W_m (where they stood before it): on the rising edge the machine asks the
  // estimator to re-anchor its height on them (StateEstimator::ReanchorHeight).
  bool legs_anchor_height = false;
  double anchor_feet_z_W_m = std::numeric_limits<double>::quiet_NaN();
};

class ModeBehavior : public Controller {
 public:
  virtual LocomotionMode mode() const = 0;
  // true when the mode can be entered from the robot's state now; otherwise *why says why
  // (a string literal).
  virtual bool CanEnter(const ControlInput& in, const char** why) const = 0;
  virtual void ActivateInMode(const ControlInput& in) = 0;
  virtual void RequestExit() = 0;
  virtual ModeProgress progress() const = 0;
  virtual void Expect(double t_s, ContactExpectation* out) const = 0;
  // Tasks (the scenario's `tasks:`), for the modes that perform them (tripod: press, strike):
  // what the running one does now, and the record of every task the mode took, in order.
  // A mode without tasks has none.
  virtual TaskActivity task_activity() const { return {}; }
  virtual int task_count() const { return 0; }
  virtual const TaskRecord& task(int /*k*/) const {   // 0 <= k < task_count()
    static const TaskRecord none;
    return none;
  }
  // The records above as one fixed-size value, and back (the controller's process sends them
  // to the HAL's copy of the mode, which reports them; behavior/mode_task_state.h). LoadTasks
  // replaces only what task_count / task and the mode's own result accessors report.
  virtual void SaveTasks(ModeTaskState* /*out*/) const {}
  virtual void LoadTasks(const ModeTaskState& /*in*/) {}
};

}  // namespace alphred

// RepositionSequence: the legs of a stance change that a mode runs around FootReposition
// (behavior/foot_reposition.h), written once for every mode that changes stance through omni
// (dynamic, pronk, tripod; docs/modes.md "The quasi-static stance change"):
//
//   Enter(target, home)  kEnter     FootReposition to the mode's pose;
//                        -> kEntered    reached: the mode takes the robot over;
//                        -> kReturn     a step failed and recovered (the foot back down, the
//                                       body over four feet): back to `home`, "returns to the
//                                       state it came from" (issue 12);
//                           -> kReturned  in the home stance: the mode fails, saying why;
//   Exit(home)           kExit      FootReposition back to `home`;
//                        -> kExited     reached;
//                        -> kExitRetry  a step failed and recovered: once more from the
//                                       recovered stance, -> kExited when it completes;
//   any leg              -> kSafe       a failure the primitive could not undo, or a second
//                                       failure: it holds the stand it recovered to.
//
// Update() drives the primitive every cycle the mode gives it, in the end legs too (they
// hold the stance the primitive finished in). reason() is the first failed step's.
// Allocates nothing after construction.
#pragma once

#include <cstdint>

#include "behavior/foot_reposition.h"
#include "behavior/mode_behavior.h"

namespace alphred {

enum class RepositionLeg : std::uint8_t {
  kIdle, kEnter, kReturn, kExit, kExitRetry, kEntered, kReturned, kExited, kSafe
};
const char* ToString(RepositionLeg leg);   // "idle", "enter", ...

// The machine's view of a leg (behavior/mode_behavior.h): entering, exiting (a return is on
// the way out), done, failed (returned, or safe). kEntered is the mode's own: kActive here.
ModePhase PhaseOf(RepositionLeg leg);

class RepositionSequence {
 public:
  RepositionSequence(const RobotModel& model, const FootRepositionConfig& config = {});
  RepositionSequence(RobotModel&&, const FootRepositionConfig& = {}) = delete;   // keeps a reference

  // Begins the entry to `target`; a failed entry step returns to `home`. Keeps both poses
  // (the robot model's, which outlive the mode).
  void Enter(const ControlInput& in, const ModePose& target, const ModePose& home);
  // Begins the exit to `home`.
  void Exit(const ControlInput& in, const ModePose& home);
  // One control cycle: the primitive's joint commands, then the next leg, returned.
  RepositionLeg Update(const ControlInput& in, hal::JointCommand& out);

  RepositionLeg leg() const { return leg_; }
  // The primitive moves the limbs: every leg after Enter() or Exit() but kEntered.
  bool repositioning() const { return leg_ != RepositionLeg::kIdle && leg_ != RepositionLeg::kEntered; }
  // The first failed step's reason (a string literal), "" while none failed.
  const char* reason() const { return reason_; }
  const FootReposition& reposition() const { return reposition_; }

 private:
  FootReposition reposition_;
  const ModePose* home_ = nullptr;
  RepositionLeg leg_ = RepositionLeg::kIdle;
  const char* reason_ = "";
};

}  // namespace alphred

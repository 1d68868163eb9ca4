#include "behavior/reposition_sequence.h"

namespace alphred {

const char* ToString(RepositionLeg leg) {
  switch (leg) {
    case RepositionLeg::kIdle: return "idle";
    case RepositionLeg::kEnter: return "enter";
    case RepositionLeg::kReturn: return "return";
    case RepositionLeg::kExit: return "exit";
    case RepositionLeg::kExitRetry: return "exit_retry";
    case RepositionLeg::kEntered: return "entered";
    case RepositionLeg::kReturned: return "returned";
    case RepositionLeg::kExited: return "exited";
    case RepositionLeg::kSafe: return "safe";
  }
  return "?";
}

ModePhase PhaseOf(RepositionLeg leg) {
  switch (leg) {
    case RepositionLeg::kEnter: return ModePhase::kEntering;
    case RepositionLeg::kEntered: return ModePhase::kActive;
    case RepositionLeg::kReturn:
    case RepositionLeg::kExit:
    case RepositionLeg::kExitRetry: return ModePhase::kExiting;
    case RepositionLeg::kIdle:
    case RepositionLeg::kExited: return ModePhase::kDone;
    case RepositionLeg::kReturned:
    case RepositionLeg::kSafe: return ModePhase::kFailed;
  }
  return ModePhase::kFailed;
}

RepositionSequence::RepositionSequence(const RobotModel& model, const FootRepositionConfig& config)
    : reposition_(model, config) {}

void RepositionSequence::Enter(const ControlInput& in, const ModePose& target, const ModePose& home) {
  home_ = &home;
  reason_ = "";
  reposition_.Start(in, target);
  leg_ = RepositionLeg::kEnter;
}

void RepositionSequence::Exit(const ControlInput& in, const ModePose& home) {
  home_ = &home;
  reason_ = "";
  reposition_.Start(in, home);
  leg_ = RepositionLeg::kExit;
}

RepositionLeg RepositionSequence::Update(const ControlInput& in, hal::JointCommand& out) {
  const RepositionStatus st = reposition_.Update(in, out);
  const bool done = st == RepositionStatus::kDone;
  const bool failed = st == RepositionStatus::kFailed;
  // A failed step that the primitive undid (recovered) is tried again the leg's way; one it
  // could not undo (finished without recovering) holds where it is.
  auto on_failure = [&](RepositionLeg retry) {
    if (failed && reposition_.recovered()) {
      reason_ = reposition_.reason();
      reposition_.Start(in, *home_);
      leg_ = retry;
    } else if (failed && reposition_.finished()) {
      reason_ = reposition_.reason();
      leg_ = RepositionLeg::kSafe;
    }
  };
  switch (leg_) {
    case RepositionLeg::kEnter:
      if (done) leg_ = RepositionLeg::kEntered;
      else on_failure(RepositionLeg::kReturn);   // back to where it came from
      break;
    case RepositionLeg::kExit:
      if (done) leg_ = RepositionLeg::kExited;
      else on_failure(RepositionLeg::kExitRetry);   // once more, from the recovered stance
      break;
    case RepositionLeg::kReturn:
    case RepositionLeg::kExitRetry:   // a second failure: no third try
      if (done) leg_ = leg_ == RepositionLeg::kReturn ? RepositionLeg::kReturned : RepositionLeg::kExited;
      else if (failed && reposition_.finished()) leg_ = RepositionLeg::kSafe;
      break;
    case RepositionLeg::kIdle:
    case RepositionLeg::kEntered:
    case RepositionLeg::kReturned:
    case RepositionLeg::kExited:
    case RepositionLeg::kSafe: break;
  }
  return leg_;
}

}  // namespace alphred

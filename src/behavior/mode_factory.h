// The one place that builds the modes of this build (behavior/mode_machine.h's ModeSet) from
// what a scenario asks for and the robot model. Each mode's helper adds ONE case to
// MakeModeBehavior() (mode_factory.cc); a mode without a case is not in this build, and a
// scenario that asks for it is a load error ("mode 'X' is not available in this build",
// runtime/stack.cc names the key).
//
// The factory lives in behavior/ and knows no Scenario (runtime is above behavior): what a
// mode needs from the scenario comes in ModeFactoryInput, which the Stack fills (add a field
// there when a mode needs one).
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>

#include "behavior/known_terrain.h"
#include "behavior/mode_machine.h"
#include "model/robot_model.h"

namespace alphred {

// Builds the scenario's legged controller (controller: mpc | pd | stand) in the nominal
// stance `pose`, unconfigured. The Stack's: it owns the MPC link they share.
using LeggedControllerBuilder = std::function<std::unique_ptr<Controller>(ModePoseId pose)>;

struct ModeFactoryInput {
  const RobotModel* model = nullptr;
  LeggedControllerBuilder legged;
  bool stand_controller = false;   // controller: stand (the hub rises from lying itself)
  bool lying_start = false;        // start: lying
  // The modes the scenario uses (its `mode:` and every `commands[].mode`), by LocomotionMode.
  std::array<bool, kNumLocomotionModes> wanted{};
  // The terrain the modes know before they meet it (the scenario's boxes and steps): the
  // tripod's entry keeps its legs clear of it (behavior/tripod_placement.h).
  KnownTerrain terrain;
};

// The ModeBehavior of `mode` in this build, nullptr when this build has none (omni is the
// hub, never a ModeBehavior). Construction may allocate and throw ConfigError.
std::unique_ptr<ModeBehavior> MakeModeBehavior(LocomotionMode mode, const ModeFactoryInput& in);
// Whether the mode's schedule-driven phase (the contact stage's prior) is the behaviour's.
bool ModeRunsOnSchedule(LocomotionMode mode);

// The hub, the rise and every wanted mode this build has (a wanted mode without a case stays
// nullptr: the caller reports it).
ModeSet MakeModes(const ModeFactoryInput& in);

}  // namespace alphred

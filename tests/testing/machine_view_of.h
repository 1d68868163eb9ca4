// The mode machine's state as ManipCarry reads it (behavior/manip_approach.h MachineView), told
// as: on the casters, or trotting in the dynamic mode (neither: standing in omni). For tests that
// drive ManipCarry without a mode machine.
#pragma once

#include "behavior/manip_approach.h"

namespace alphred::testing {

inline MachineView MachineViewOf(bool in_caster, bool trotting) {
  MachineView m;
  m.state = in_caster ? MachineState::kCaster : (trotting ? MachineState::kDynamic : MachineState::kOmni);
  m.gait = trotting ? GaitType::kTrot : GaitType::kStand;
  return m;
}

}  // namespace alphred::testing

// A gait as a scenario gives it (`gait:`, `commands[].gait`): the pattern and its stance and
// swing durations (D 3.1), with its reader.
#pragma once

#include <string>

#include "core/yaml_reader.h"
#include "gait/gait_schedule.h"

namespace alphred {

struct GaitConfig {
  GaitType name = GaitType::kStand;
  double stance_s = 0.25;
  double swing_s = 0.25;
};

// `key` as a gait's name (stand | walk | trot | ...), `fallback` when absent.
GaitType ReadGaitType(const YamlMap& m, const std::string& key, GaitType fallback);
// A {name, stance_s, swing_s} block; absent keys keep `fallback`'s. Phases of a gait other
// than stand last 0.01 .. 10 s: shorter than 10 ticks cannot be tracked, longer is a typo.
GaitConfig ReadGaitConfig(const YamlMap& m, const GaitConfig& fallback = {});

}  // namespace alphred

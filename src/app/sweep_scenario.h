// The generated scenarios of a sweep: the base scenario's YAML with the run's values and seed
// written at their key paths, and the check that every one of them loads.
#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "app/sweep_spec.h"

namespace alphred::app {

class SweepScenarios {
 public:
  // Loads the base scenario with the scenario loader (its ConfigError, naming the base file,
  // propagates) and keeps its YAML. Without `seeds:` the sweep runs the base scenario's seed.
  // The generated files name the robot by its resolved folder, so they load from any folder.
  explicit SweepScenarios(SweepSpec* spec);

  // The scenario file of `run`. Throws ConfigError (naming the sweep file and the parameter)
  // when a key path cannot be written into the base scenario: a list item it does not have,
  // or a name under a scalar.
  std::string Text(const SweepRun& run) const;

  // Loads the scenario of every parameter combination with LoadScenario, in memory, before any
  // run starts. Throws ConfigError naming the sweep file and the parameter: a key path the
  // loader does not know ("names no scenario key"), or a value it rejects.
  void Validate(const std::vector<SweepRun>& runs) const;

 private:
  const SweepSpec& spec_;
  YAML::Node base_;
};

}  // namespace alphred::app

// Values of sweep parameters: YAML as written in the sweep file, their labels for tables and
// their JSON for the manifest and the results.
#pragma once

#include <string>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "app/sweep_spec.h"

namespace alphred::app {

// A value written in the sweep file's values: list (a scalar, list or mapping).
SweepValue ValueFromYaml(const YAML::Node& node);
// A number made by a range or a random draw, written in its shortest exact form.
SweepValue ValueFromNumber(double v);
// YAML's core schema to JSON: integers and floats as numbers, true/false, null, else strings;
// lists and mappings recursively.
nlohmann::ordered_json YamlToJson(const YAML::Node& node);
// The value for the manifest and the results: generated numbers as JSON floats, written
// values by YamlToJson.
nlohmann::ordered_json ValueJson(const SweepValue& v);
// A node in YAML flow style on one line, e.g. "[0, 0.7, 0]" or "{a: 1}".
std::string FlowText(const YAML::Node& node);

}  // namespace alphred::app

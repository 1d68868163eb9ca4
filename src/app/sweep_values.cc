#include "app/sweep_values.h"

#include <cmath>
#include <cstdlib>

namespace alphred::app {
namespace {

// A plain scalar that YAML's core schema reads as a number.
bool ScalarNumber(const YAML::Node& n, double* v) {
  if (!n.IsScalar() || n.Tag() == "!") return false;   // "!" marks a quoted scalar
  const std::string& s = n.Scalar();
  if (s.empty()) return false;
  char* end = nullptr;
  const double d = std::strtod(s.c_str(), &end);
  if (*end != '\0' || !std::isfinite(d)) return false;
  // strtod also reads hex floats and "infinity"; YAML's numbers start with a digit, sign or '.'.
  const char c = s[0];
  if (!(c == '-' || c == '+' || c == '.' || (c >= '0' && c <= '9'))) return false;
  if (s.find_first_of("xXpP") != std::string::npos) return false;
  *v = d;
  return true;
}

bool ScalarInteger(const std::string& s, long long* v) {
  if (s.empty()) return false;
  char* end = nullptr;
  *v = std::strtoll(s.c_str(), &end, 10);
  return *end == '\0' && s.find_first_not_of("+-0123456789") == std::string::npos;
}

}  // namespace

std::string FlowText(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << node;
  return e.c_str();
}

SweepValue ValueFromYaml(const YAML::Node& node) {
  SweepValue v;
  v.node = YAML::Clone(node);
  v.label = FlowText(node);
  v.numeric = ScalarNumber(node, &v.number);
  return v;
}

SweepValue ValueFromNumber(double d) {
  SweepValue v;
  v.label = NumberText(d);
  v.node = YAML::Node(v.label);
  v.numeric = true;
  v.number = d;
  v.generated = true;
  return v;
}

nlohmann::ordered_json ValueJson(const SweepValue& v) {
  return v.generated ? nlohmann::ordered_json(v.number) : YamlToJson(v.node);
}

nlohmann::ordered_json YamlToJson(const YAML::Node& node) {
  if (!node || node.IsNull()) return nullptr;
  if (node.IsSequence()) {
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    for (const YAML::Node& item : node) a.push_back(YamlToJson(item));
    return a;
  }
  if (node.IsMap()) {
    nlohmann::ordered_json o = nlohmann::ordered_json::object();
    for (auto it = node.begin(); it != node.end(); ++it) o[it->first.as<std::string>()] = YamlToJson(it->second);
    return o;
  }
  const std::string& s = node.Scalar();
  if (node.Tag() != "!") {
    if (s == "true") return true;
    if (s == "false") return false;
    long long i = 0;
    if (ScalarInteger(s, &i)) return i;
    double d = 0.0;
    if (ScalarNumber(node, &d)) return d;
  }
  return s;
}

}  // namespace alphred::app

#include "core/yaml_reader.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace alphred {
namespace {

std::string Describe(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

}  // namespace

YamlMap YamlMap::LoadFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path, "", "cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(buffer.str());
  } catch (const YAML::Exception& e) {
    throw ConfigError(path, "", "not valid YAML (line " + std::to_string(e.mark.line + 1) +
                                    "): " + e.msg);
  }
  if (!root.IsMap()) throw ConfigError(path, "", "expected a mapping at the top level");
  return YamlMap(root, path, "");
}

YamlMap::YamlMap(YAML::Node node, std::string file, std::string key_path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(key_path)) {
  if (!node_.IsMap()) throw ConfigError(file_, path_, "expected a mapping, got " + Describe(node_));
  // yaml-cpp keeps both entries of a repeated key and lookups see the first: reject it.
  std::set<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    if (!seen.insert(key).second) throw ConfigError(file_, KeyPath(key), "duplicate key");
  }
}

std::string YamlMap::KeyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void YamlMap::Fail(const std::string& key, const std::string& problem) const {
  throw ConfigError(file_, KeyPath(key), problem);
}

bool YamlMap::Has(const std::string& key) const {
  used_.insert(key);
  return static_cast<bool>(node_[key]);
}

YAML::Node YamlMap::Get(const std::string& key) const {
  used_.insert(key);
  YAML::Node n = node_[key];
  if (!n) Fail(key, "missing required key");
  // A key written with no value is a mistake, not a request for the default.
  if (n.IsNull()) Fail(key, "no value given (write a value or remove the key)");
  return n;
}

double YamlMap::AsDouble(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) Fail(key, "expected a number, got " + Describe(n));
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    Fail(key, "expected a number, got " + Describe(n));
  }
  if (!std::isfinite(v)) Fail(key, "expected a finite number, got " + Describe(n));
  return v;
}

double YamlMap::RequiredDouble(const std::string& key) const { return AsDouble(Get(key), key); }

double YamlMap::Double(const std::string& key, double fallback) const {
  return Has(key) ? AsDouble(Get(key), key) : fallback;
}

int YamlMap::RequiredInt(const std::string& key) const {
  YAML::Node n = Get(key);
  if (n.IsScalar()) {
    try {
      long long v = n.as<long long>();
      if (v >= -2147483647LL && v <= 2147483647LL) return static_cast<int>(v);
    } catch (const YAML::Exception&) {
    }
  }
  Fail(key, "expected an integer, got " + Describe(n));
}

int YamlMap::Int(const std::string& key, int fallback) const {
  return Has(key) ? RequiredInt(key) : fallback;
}

bool YamlMap::Bool(const std::string& key, bool fallback) const {
  if (!Has(key)) return fallback;
  YAML::Node n = Get(key);
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
  }
  Fail(key, "expected true or false, got " + Describe(n));
}

std::string YamlMap::RequiredString(const std::string& key) const {
  YAML::Node n = Get(key);
  if (!n.IsScalar()) Fail(key, "expected a string, got " + Describe(n));
  return n.Scalar();
}

std::string YamlMap::String(const std::string& key, const std::string& fallback) const {
  return Has(key) ? RequiredString(key) : fallback;
}

std::string YamlMap::Choice(const std::string& key, const std::vector<std::string>& allowed,
                            const std::string& fallback) const {
  std::string v = String(key, fallback);
  for (const auto& a : allowed)
    if (a == v) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : " | ") + a;
  Fail(key, "unknown value '" + v + "' (expected " + list + ")");
}

std::vector<double> YamlMap::DoubleList(const std::string& key, std::size_t length) const {
  YAML::Node n = Get(key);
  if (!n.IsSequence()) Fail(key, "expected a list of numbers, got " + Describe(n));
  if (length != 0 && n.size() != length)
    Fail(key, "expected " + std::to_string(length) + " numbers, got " + std::to_string(n.size()));
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(AsDouble(n[i], key));
  return out;
}

std::vector<std::vector<double>> YamlMap::DoubleMatrix(const std::string& key, std::size_t cols) const {
  YAML::Node n = Get(key);
  if (!n.IsSequence()) Fail(key, "expected a list, got " + Describe(n));
  std::vector<std::vector<double>> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string item = key + "[" + std::to_string(i) + "]";
    if (!n[i].IsSequence() || n[i].size() != cols)
      Fail(item, "expected a list of " + std::to_string(cols) + " numbers");
    std::vector<double> row;
    for (std::size_t j = 0; j < cols; ++j) row.push_back(AsDouble(n[i][j], item));
    out.push_back(row);
  }
  return out;
}

YAML::Node YamlMap::RequiredNode(const std::string& key) const { return Get(key); }

std::optional<YamlMap> YamlMap::Map(const std::string& key) const {
  if (!Has(key)) return std::nullopt;
  YAML::Node n = Get(key);
  if (!n.IsMap()) Fail(key, "expected a mapping, got " + Describe(n));
  return YamlMap(n, file_, KeyPath(key));
}

std::vector<YamlMap> YamlMap::MapList(const std::string& key) const {
  std::vector<YamlMap> out;
  if (!Has(key)) return out;
  YAML::Node n = Get(key);
  if (!n.IsSequence()) Fail(key, "expected a list, got " + Describe(n));
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string item = KeyPath(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) throw ConfigError(file_, item, "expected a mapping, got " + Describe(n[i]));
    out.emplace_back(n[i], file_, item);
  }
  return out;
}

void YamlMap::CheckRange(const std::string& key, double value, double lo, double hi) const {
  if (!(value >= lo && value <= hi)) {
    std::ostringstream s;
    s << "value " << value << " out of range [" << lo << ", " << hi << "]";
    Fail(key, s.str());
  }
}

void YamlMap::CheckPositive(const std::string& key, double value) const {
  if (!(value > 0.0)) {
    std::ostringstream s;
    s << "must be positive, got " << value;
    Fail(key, s.str());
  }
}

void YamlMap::Finish() const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    if (!used_.count(key)) Fail(key, "unknown key");
  }
}

}  // namespace alphred

#include "core/yaml_reader.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>

namespace alphred {
namespace {

// A quoted or tagged scalar is a string (or whatever its tag says), never a number or a
// boolean: `duration_s: "1"`, `!!str 1` and `!foo 1` are mistakes to report, not to guess.
// yaml-cpp gives plain untagged scalars the tag "?" and quoted ones "!".
bool IsPlain(const YAML::Node& n) { return n.IsScalar() && n.Tag() == "?"; }

// A string is a plain or quoted scalar, or one tagged !!str; any other tag (`!foo dynamic`,
// `!!int 3`) asks for a type no key here has, a mistake as much as `!foo 1` for a number.
bool IsString(const YAML::Node& n) {
  return n.IsScalar() && (n.Tag() == "?" || n.Tag() == "!" || n.Tag() == "tag:yaml.org,2002:str");
}

std::string Describe(const YAML::Node& n) {
  if (n.IsScalar()) {
    if (n.Tag() == "!") return "the quoted string '" + n.Scalar() + "'";
    if (n.Tag() != "?") return "'" + n.Scalar() + "' tagged " + n.Tag();
    return "'" + n.Scalar() + "'";
  }
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

std::string Where(const YAML::Mark& m) {
  return "line " + std::to_string(m.line + 1) + ", column " + std::to_string(m.column + 1);
}

}  // namespace

bool IsValidUtf8(const std::string& s) {
  std::size_t i = 0;
  const std::size_t n = s.size();
  while (i < n) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    int extra = 0;
    unsigned min = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      extra = 1, min = 0x80;
    } else if ((c & 0xF0) == 0xE0) {
      extra = 2, min = 0x800;
    } else if ((c & 0xF8) == 0xF0) {
      extra = 3, min = 0x10000;
    } else {
      return false;
    }
    if (i + static_cast<std::size_t>(extra) >= n) return false;
    unsigned cp = c & (0x3F >> extra);
    for (int k = 1; k <= extra; ++k) {
      const unsigned char cc = static_cast<unsigned char>(s[i + k]);
      if ((cc & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (cc & 0x3F);
    }
    // Overlong forms, UTF-16 surrogates and code points past U+10FFFF are not UTF-8.
    if (cp < min || (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF) return false;
    i += extra + 1;
  }
  return true;
}

YamlMap YamlMap::LoadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "", std::string("cannot open file: ") + std::strerror(errno));
  // Read at most one byte past the limit, so /dev/zero or a 5 GB file is refused at once.
  std::string text(kMaxConfigFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw ConfigError(path, "", "cannot read file");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxConfigFileBytes)
    throw ConfigError(path, "", "larger than " + std::to_string(kMaxConfigFileBytes / (1024 * 1024)) +
                                    " MiB: not a configuration file");
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path, "", "not valid YAML (line " + std::to_string(e.mark.line + 1) +
                                    "): " + e.msg);
  }
  if (docs.size() > 1)
    throw ConfigError(path, "", "holds " + std::to_string(docs.size()) +
                                    " YAML documents (separated by ---): a configuration file is one");
  if (docs.empty() || !docs[0].IsMap()) throw ConfigError(path, "", "expected a mapping at the top level");
  return YamlMap(docs[0], path, "");
}

YamlMap::YamlMap(YAML::Node node, std::string file, std::string key_path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(key_path)) {
  if (!node_.IsMap()) throw ConfigError(file_, path_, "expected a mapping, got " + Describe(node_));
  // yaml-cpp keeps both entries of a repeated key and lookups see the first: reject it.
  std::set<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!it->first.IsScalar())
      throw ConfigError(file_, path_, Describe(it->first) + " used as a key (" + Where(it->first.Mark()) +
                                          "): keys are names");
    const std::string key = it->first.Scalar();
    if (!IsValidUtf8(key)) throw ConfigError(file_, path_, "a key that is not UTF-8 text (" + Where(it->first.Mark()) + ")");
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
  if (!IsPlain(n)) Fail(key, "expected a number, got " + Describe(n));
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
  // Decimal digits only: yaml-cpp would also read 0x10 and 0o10, which no other key accepts.
  static const std::regex kDecimal("[-+]?[0-9]{1,10}");
  if (IsPlain(n) && std::regex_match(n.Scalar(), kDecimal)) {
    const long long v = std::stoll(n.Scalar());
    if (v >= -2147483647LL && v <= 2147483647LL) return static_cast<int>(v);
  }
  Fail(key, "expected an integer, got " + Describe(n));
}

int YamlMap::Int(const std::string& key, int fallback) const {
  return Has(key) ? RequiredInt(key) : fallback;
}

bool YamlMap::Bool(const std::string& key, bool fallback) const {
  if (!Has(key)) return fallback;
  YAML::Node n = Get(key);
  if (IsPlain(n)) {
    const std::string& s = n.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
  }
  Fail(key, "expected true or false, got " + Describe(n));
}

std::string YamlMap::RequiredString(const std::string& key) const {
  YAML::Node n = Get(key);
  if (!IsString(n)) Fail(key, "expected a string, got " + Describe(n));
  if (!IsValidUtf8(n.Scalar())) Fail(key, "not UTF-8 text");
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

std::vector<std::string> YamlMap::StringList(const std::string& key, std::size_t length) const {
  YAML::Node n = Get(key);
  if (!n.IsSequence()) Fail(key, "expected a list of strings, got " + Describe(n));
  if (length != 0 && n.size() != length)
    Fail(key, "expected " + std::to_string(length) + " strings, got " + std::to_string(n.size()));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!IsString(n[i])) Fail(key, "expected a list of strings, got " + Describe(n[i]) + " in it");
    if (!IsValidUtf8(n[i].Scalar())) Fail(key, "not UTF-8 text");
    out.push_back(n[i].Scalar());
  }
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
    const std::string key = it->first.Scalar();
    if (!used_.count(key)) Fail(key, "unknown key");
  }
}

}  // namespace alphred

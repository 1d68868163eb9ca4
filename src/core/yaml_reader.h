// Strict, typed reading of YAML mappings for configuration files: a thin layer on yaml-cpp,
// which alone would keep a default for a misspelled key.
//
// A YamlMap wraps one mapping and remembers which keys were read; Finish() rejects every key
// that was not (a misspelled key is an error, never a silently kept default, STYLE 8). Every
// error is a ConfigError naming the file and the dotted key path, e.g.
//   "scenarios/x.yaml: mpc.horizon: expected an integer, got 'ten'".
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/config_error.h"

namespace alphred {

// Configuration files are small: a larger file (or /dev/zero) is refused before parsing.
inline constexpr std::size_t kMaxConfigFileBytes = 4u * 1024 * 1024;

// True when `s` is well-formed UTF-8 (no overlong forms, surrogates or bytes past U+10FFFF).
bool IsValidUtf8(const std::string& s);

class YamlMap {
 public:
  // Parses `path`; throws ConfigError if it cannot be read, is larger than
  // kMaxConfigFileBytes, is not YAML, holds more than one document or is not a mapping.
  // Numbers, integers (decimal only) and booleans must be plain scalars: quoted or tagged
  // values are strings. Keys must be scalars; strings must be UTF-8.
  static YamlMap LoadFile(const std::string& path);
  // Wraps `node` (must be a mapping) found at `key_path` inside `file`.
  YamlMap(YAML::Node node, std::string file, std::string key_path);

  bool Has(const std::string& key) const;

  // Scalars. Optional* return nullopt when the key is absent; Required* throw.
  double RequiredDouble(const std::string& key) const;
  double Double(const std::string& key, double fallback) const;
  int Int(const std::string& key, int fallback) const;
  int RequiredInt(const std::string& key) const;
  bool Bool(const std::string& key, bool fallback) const;
  std::string String(const std::string& key, const std::string& fallback) const;
  std::string RequiredString(const std::string& key) const;
  // A string that must be one of `allowed` (error lists the allowed values).
  std::string Choice(const std::string& key, const std::vector<std::string>& allowed,
                     const std::string& fallback) const;
  // Fixed-length list of numbers, e.g. [x, y, z].
  template <std::size_t N>
  std::array<double, N> Doubles(const std::string& key, const std::array<double, N>& fallback) const {
    if (!Has(key)) return fallback;
    std::vector<double> v = DoubleList(key, N);
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = v[i];
    return out;
  }
  // A list of numbers of length `length` (any length when length == 0).
  std::vector<double> DoubleList(const std::string& key, std::size_t length) const;
  // A list of strings of length `length` (any length when length == 0).
  std::vector<std::string> StringList(const std::string& key, std::size_t length) const;

  // Nested mapping, or a list of mappings.
  std::optional<YamlMap> Map(const std::string& key) const;
  std::vector<YamlMap> MapList(const std::string& key) const;
  // Entries of a sequence that are themselves sequences (e.g. a list of [x, y, z]).
  std::vector<std::vector<double>> DoubleMatrix(const std::string& key, std::size_t cols) const;
  // The value of `key` as it is (a scalar, list or mapping), for readers whose values are
  // themselves YAML, such as the sweep's `values:`. Required, and not null.
  YAML::Node RequiredNode(const std::string& key) const;

  // Range checks on values already read; throw ConfigError naming the key.
  void CheckRange(const std::string& key, double value, double lo, double hi) const;
  void CheckPositive(const std::string& key, double value) const;
  [[noreturn]] void Fail(const std::string& key, const std::string& problem) const;

  // Throws ConfigError for the first key that no accessor read.
  void Finish() const;

  const std::string& file() const { return file_; }
  std::string KeyPath(const std::string& key) const;

 private:
  YAML::Node Get(const std::string& key) const;
  double AsDouble(const YAML::Node& n, const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  mutable std::set<std::string> used_;
};

}  // namespace alphred

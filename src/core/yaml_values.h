// Range-checked reading of configuration values on top of YamlMap: the vocabulary every
// config struct's reader uses (STYLE 18: a reader beside its struct, the scenario loader only
// composing them). Every numeric key has a documented range, so that nothing a reader accepts
// can overflow the physics or exhaust memory; every error is YamlMap's ConfigError naming the
// file and the dotted key.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include "core/types.h"
#include "core/yaml_reader.h"

namespace alphred::yaml {

// Gains and weights above this only overflow the solvers' conditioning, never help.
inline constexpr double kMaxWeight = 1e6;

// `v` as the messages print it (std::ostream's default: 0.25, 1e-06).
std::string Num(double v);

// A number within [lo, hi].
double Bounded(const YamlMap& m, const std::string& key, double fallback, double lo, double hi);
double RequiredBounded(const YamlMap& m, const std::string& key, double lo, double hi);
// A number in (0, hi].
double PositiveAtMost(const YamlMap& m, const std::string& key, double fallback, double hi);
double RequiredPositive(const YamlMap& m, const std::string& key);
// A number in [0, hi].
double NonNegative(const YamlMap& m, const std::string& key, double fallback, double hi = kMaxWeight);

// A list of numbers each within [-bound, bound].
template <std::size_t N>
void CheckEach(const YamlMap& m, const std::string& key, const std::array<double, N>& v, double bound) {
  for (double x : v) m.CheckRange(key, x, -bound, bound);
}

// Exactly N numbers.
template <std::size_t N>
std::array<double, N> RequiredDoubles(const YamlMap& m, const std::string& key) {
  const std::vector<double> v = m.DoubleList(key, N);
  std::array<double, N> out{};
  std::copy(v.begin(), v.end(), out.begin());
  return out;
}

// [roll, pitch] / [x, y] gain pairs and per-axis weight triples, each in [0, hi].
template <int N>
Eigen::Matrix<double, N, 1> NonNegativeN(const YamlMap& m, const std::string& key,
                                         const Eigen::Matrix<double, N, 1>& fallback, double hi = kMaxWeight) {
  std::array<double, N> d;
  for (int k = 0; k < N; ++k) d[k] = fallback[k];
  const std::array<double, N> v = m.Doubles<N>(key, d);
  Eigen::Matrix<double, N, 1> out;
  for (int k = 0; k < N; ++k) {
    if (!(v[k] >= 0.0)) m.Fail(key, "must not be negative, got " + Num(v[k]));
    m.CheckRange(key, v[k], 0.0, hi);
    out[k] = v[k];
  }
  return out;
}

// Seeds are non-negative so that one written seed means one random stream on every machine.
std::uint32_t Seed(const YamlMap& m, const std::string& key, std::uint32_t fallback);

// For items whose keys depend on their `type`: marks the type's keys as read and rejects the
// rest first, so `{type: box, sise: ...}` is reported as the unknown key `sise`, not as a
// missing `size`.
void OnlyKeys(const YamlMap& m, std::initializer_list<const char*> keys);

// Reads `key` as one of `values`, spelled by `name(value)`; an unknown word is an error
// listing the allowed ones.
template <class E, class NameOf>
E Enum(const YamlMap& m, const std::string& key, std::initializer_list<E> values, E fallback, NameOf name) {
  std::vector<std::string> names;
  for (E v : values) names.emplace_back(name(v));
  const std::string word = m.Choice(key, names, std::string(name(fallback)));
  // Choice() has thrown unless `word` is one of `names`.
  const auto index = std::find(names.begin(), names.end(), word) - names.begin();
  return *(values.begin() + index);
}

// Same, for keys without a sensible default (a terrain item's or disturbance's type).
template <class E, class NameOf>
E RequiredEnum(const YamlMap& m, const std::string& key, std::initializer_list<E> values, NameOf name) {
  if (!m.Has(key)) {
    std::string list;
    for (E v : values) list += (list.empty() ? "" : " | ") + std::string(name(v));
    m.Fail(key, "missing required key (" + list + ")");
  }
  return Enum(m, key, values, *values.begin(), name);
}

}  // namespace alphred::yaml

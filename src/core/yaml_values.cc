#include "core/yaml_values.h"

#include <sstream>

namespace alphred::yaml {

std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

double Bounded(const YamlMap& m, const std::string& key, double fallback, double lo, double hi) {
  const double v = m.Double(key, fallback);
  m.CheckRange(key, v, lo, hi);
  return v;
}

double RequiredBounded(const YamlMap& m, const std::string& key, double lo, double hi) {
  const double v = m.RequiredDouble(key);
  m.CheckRange(key, v, lo, hi);
  return v;
}

double PositiveAtMost(const YamlMap& m, const std::string& key, double fallback, double hi) {
  const double v = m.Double(key, fallback);
  m.CheckPositive(key, v);
  m.CheckRange(key, v, 0.0, hi);
  return v;
}

double RequiredPositive(const YamlMap& m, const std::string& key) {
  const double v = m.RequiredDouble(key);
  m.CheckPositive(key, v);
  return v;
}

double NonNegative(const YamlMap& m, const std::string& key, double fallback, double hi) {
  const double v = m.Double(key, fallback);
  if (!(v >= 0.0)) m.Fail(key, "must not be negative, got " + Num(v));
  m.CheckRange(key, v, 0.0, hi);
  return v;
}

std::uint32_t Seed(const YamlMap& m, const std::string& key, std::uint32_t fallback) {
  if (!m.Has(key)) return fallback;
  const int v = m.RequiredInt(key);
  if (v < 0) m.Fail(key, "expected a non-negative integer, got " + std::to_string(v));
  return static_cast<std::uint32_t>(v);
}

void OnlyKeys(const YamlMap& m, std::initializer_list<const char*> keys) {
  for (const char* k : keys) m.Has(k);
  m.Finish();
}

}  // namespace alphred::yaml

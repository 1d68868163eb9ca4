#include "runtime/scenario_packages.h"

#include <cctype>
#include <cmath>
#include <sstream>
#include <string>

namespace alphred {
namespace {

constexpr double kMaxArenaM = 100.0;   // as the terrain's (scenario_loader.cc)
constexpr double kMaxHeightM = 10.0;

std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

sim::PackageConfig ReadPackage(const YamlMap& m, double dt_s) {
  sim::PackageConfig p;
  p.name = m.RequiredString("name");
  if (p.name.empty() || p.name.size() > 64) m.Fail("name", "expected 1 to 64 characters");
  for (const char c : p.name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
      m.Fail("name", "'" + p.name + "' may hold only letters, digits and '_' (it names MuJoCo bodies)");
  if (!m.Has("size")) m.Fail("size", "missing required key");
  p.size_m = m.Doubles<3>("size", p.size_m);
  for (double e : p.size_m)
    if (!(e >= kMinPackageEdgeM && e <= kMaxPackageEdgeM))
      m.Fail("size", "each edge must lie in [" + Num(kMinPackageEdgeM) + ", " + Num(kMaxPackageEdgeM) + "] m, got " +
                         Num(e));
  p.mass_kg = m.RequiredDouble("mass_kg");
  m.CheckRange("mass_kg", p.mass_kg, kMinPackageMassKg, kMaxPackageMassKg);
  if (!m.Has("pos")) m.Fail("pos", "missing required key");
  p.pos_W_m = m.Doubles<3>("pos", p.pos_W_m);
  for (int k = 0; k < 2; ++k)
    if (!(std::abs(p.pos_W_m[k]) <= kMaxArenaM)) m.Fail("pos", "x and y must lie within " + Num(kMaxArenaM) + " m");
  // Its bottom on or above the ground plane (a shelf under it is the terrain's business).
  if (!(p.pos_W_m[2] >= p.size_m[2] / 2 - 1e-6 && p.pos_W_m[2] <= kMaxHeightM))
    m.Fail("pos", "z (the centre) must lie between half the height (" + Num(p.size_m[2] / 2) + " m, resting on the ground) and " +
                      Num(kMaxHeightM) + " m, got " + Num(p.pos_W_m[2]));
  p.yaw_deg = m.Double("yaw_deg", p.yaw_deg);
  m.CheckRange("yaw_deg", p.yaw_deg, -360.0, 360.0);
  p.friction = m.Double("friction", p.friction);
  m.CheckRange("friction", p.friction, 0.01, 5.0);
  if (const auto c = m.Map("compliance")) {
    p.face_stiffness_npm = c->Double("stiffness_npm", p.face_stiffness_npm);
    c->CheckRange("stiffness_npm", p.face_stiffness_npm, 10.0, 1e6);
    p.face_yield_n = c->Double("yield_n", p.face_yield_n);
    c->CheckRange("yield_n", p.face_yield_n, 0.0, 1000.0);
    const std::string problem = sim::PackageProblem(p, dt_s);
    if (!problem.empty()) c->Fail("stiffness_npm", problem.substr(problem.find(':') + 2));
    c->Finish();
  } else {
    const std::string problem = sim::PackageProblem(p, dt_s);
    if (!problem.empty()) m.Fail("mass_kg", "too light for the default face compliance: " + problem);
  }
  m.Finish();
  return p;
}

}  // namespace

std::vector<sim::PackageConfig> ReadPackages(const YamlMap& top, double dt_s) {
  const std::vector<YamlMap> items = top.MapList("packages");
  if (items.size() > static_cast<std::size_t>(kMaxPackages))
    top.Fail("packages", std::to_string(items.size()) + " entries; at most " + std::to_string(kMaxPackages));
  std::vector<sim::PackageConfig> out;
  for (const YamlMap& item : items) {
    out.push_back(ReadPackage(item, dt_s));
    for (std::size_t k = 0; k + 1 < out.size(); ++k)
      if (out[k].name == out.back().name) item.Fail("name", "'" + out.back().name + "' names two packages");
  }
  return out;
}

}  // namespace alphred

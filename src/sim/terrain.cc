#include "sim/terrain.h"

#include <cmath>

#include "core/check.h"
#include "core/yaml_values.h"

namespace alphred::sim {

using yaml::Bounded, yaml::CheckEach, yaml::NonNegative, yaml::Num, yaml::OnlyKeys, yaml::PositiveAtMost,
    yaml::RequiredBounded, yaml::RequiredDoubles, yaml::RequiredEnum, yaml::RequiredPositive, yaml::Seed;

const char* ToString(TerrainType t) {
  switch (t) {
    case TerrainType::kBox: return "box";
    case TerrainType::kStep: return "step";
    case TerrainType::kSlope: return "slope";
    case TerrainType::kRandomBlocks: return "random_blocks";
  }
  FailCheck("valid TerrainType", __FILE__, __LINE__, std::to_string(static_cast<int>(t)));
}

TerrainItem ReadTerrainItem(const YamlMap& m) {
  TerrainItem item;
  item.type = RequiredEnum(m, "type", {TerrainType::kBox, TerrainType::kStep, TerrainType::kSlope, TerrainType::kRandomBlocks},
                           ToString);
  switch (item.type) {
    case TerrainType::kBox: {
      OnlyKeys(m, {"type", "pos", "size"});
      item.pos_W_m = RequiredDoubles<3>(m, "pos");
      CheckEach(m, "pos", item.pos_W_m, kMaxArenaM);
      item.size_m = RequiredDoubles<3>(m, "size");
      for (double s : item.size_m)
        if (!(s > 0.0)) m.Fail("size", "every size must be positive, got " + Num(s));
      CheckEach(m, "size", item.size_m, kMaxTerrainSizeM);
      break;
    }
    case TerrainType::kStep: {
      OnlyKeys(m, {"type", "x", "height"});
      item.x_m = RequiredBounded(m, "x", -kMaxArenaM, kMaxArenaM);
      item.height_m = RequiredPositive(m, "height");
      m.CheckRange("height", item.height_m, 0.0, kMaxTerrainHeightM);
      break;
    }
    case TerrainType::kSlope: {
      OnlyKeys(m, {"type", "x", "angle_deg", "length_m", "top_m"});
      item.x_m = RequiredBounded(m, "x", -kMaxArenaM, kMaxArenaM);
      item.angle_deg = m.RequiredDouble("angle_deg");
      // A vertical face is a step; beyond it the incline would fold back on itself.
      // The plane z = 0 is everywhere: an incline going down from it would lie under it.
      if (!(item.angle_deg > 0.0 && item.angle_deg < 90.0))
        m.Fail("angle_deg", "must be strictly between 0 and 90 degrees (a slope rises from the ground; "
                            "top_m brings it down again), got " + Num(item.angle_deg));
      item.length_m = PositiveAtMost(m, "length_m", item.length_m, kMaxArenaM);
      item.top_m = NonNegative(m, "top_m", item.top_m);
      m.CheckRange("top_m", item.top_m, 0.0, kMaxTerrainHeightM);
      break;
    }
    case TerrainType::kRandomBlocks: {
      OnlyKeys(m, {"type", "min", "max", "size", "height", "seed"});
      item.min_xy_m = RequiredDoubles<2>(m, "min");
      CheckEach(m, "min", item.min_xy_m, kMaxArenaM);
      item.max_xy_m = RequiredDoubles<2>(m, "max");
      CheckEach(m, "max", item.max_xy_m, kMaxArenaM);
      for (int i = 0; i < 2; ++i)
        if (!(item.max_xy_m[i] > item.min_xy_m[i]))
          m.Fail("max", "must exceed min in x and y, got max " + Num(item.max_xy_m[i]) +
                            " <= min " + Num(item.min_xy_m[i]));
      const double edge = RequiredPositive(m, "size");
      m.CheckRange("size", edge, 0.0, kMaxTerrainSizeM);
      // Blocks stand on a grid of pitch 2 * size (sim/arena.cc): bound their count up front.
      const double nx = std::floor((item.max_xy_m[0] - item.min_xy_m[0]) / (2 * edge)) + 1;
      const double ny = std::floor((item.max_xy_m[1] - item.min_xy_m[1]) / (2 * edge)) + 1;
      if (nx * ny > static_cast<double>(kMaxRandomBlocks))
        m.Fail("size", "places about " + Num(nx * ny) + " blocks over [min, max]; at most " +
                           std::to_string(kMaxRandomBlocks) + " (larger blocks or a smaller area)");
      item.height_range_m = RequiredDoubles<2>(m, "height");
      const auto [lo, hi] = item.height_range_m;
      if (!(lo > 0.0 && hi >= lo && hi <= kMaxTerrainHeightM))
        m.Fail("height", "expected [lo, hi] with 0 < lo <= hi <= " + Num(kMaxTerrainHeightM) + ", got [" + Num(lo) +
                             ", " + Num(hi) + "]");
      // The simulator reads the edge from size_m[0]; the rest bounds each block for others.
      item.size_m = {edge, edge, hi};
      item.seed = Seed(m, "seed", item.seed);
      break;
    }
  }
  return item;
}

GroundConfig ReadGroundConfig(const YamlMap& m, double tick_s) {
  GroundConfig g;
  // MuJoCo's contact is stable for time constants of at least two 1 ms steps.
  g.friction = Bounded(m, "friction", g.friction, 0.01, 10.0);
  g.contact_time_constant_s = Bounded(m, "contact_time_constant_s", g.contact_time_constant_s, 2 * tick_s, 1.0);
  g.contact_damping_ratio = Bounded(m, "contact_damping_ratio", g.contact_damping_ratio, 0.1, 10.0);
  g.elliptic_cone = m.Choice("friction_cone", {"pyramidal", "elliptic"}, "pyramidal") == "elliptic";
  g.impratio = Bounded(m, "impratio", g.impratio, 1.0, 100.0);
  if (g.impratio != 1.0 && !g.elliptic_cone)
    m.Fail("impratio", "above 1 only with friction_cone: elliptic (MuJoCo's advice for pyramidal cones)");
  m.Finish();
  return g;
}

}  // namespace alphred::sim

#include "gait/gait_config.h"

#include "core/yaml_values.h"

namespace alphred {

GaitType ReadGaitType(const YamlMap& m, const std::string& key, GaitType fallback) {
  return yaml::Enum(m, key,
                    {GaitType::kStand, GaitType::kWalk, GaitType::kTrot, GaitType::kPace, GaitType::kBound,
                     GaitType::kAmble, GaitType::kPronk, GaitType::kFlyingTrot},
                    fallback, [](GaitType g) { return ToString(g); });
}

GaitConfig ReadGaitConfig(const YamlMap& m, const GaitConfig& fallback) {
  GaitConfig g = fallback;
  g.name = ReadGaitType(m, "name", g.name);
  g.stance_s = m.Double("stance_s", g.stance_s);
  g.swing_s = m.Double("swing_s", g.swing_s);
  // Standing has no phases, so its times are ignored rather than judged.
  if (g.name != GaitType::kStand) {
    m.CheckRange("stance_s", g.stance_s, 0.01, 10.0);
    m.CheckRange("swing_s", g.swing_s, 0.01, 10.0);
  }
  m.Finish();
  return g;
}

}  // namespace alphred

#include "sim/disturbance.h"

#include "core/yaml_values.h"

namespace alphred::sim {

using yaml::CheckEach, yaml::OnlyKeys, yaml::RequiredDoubles, yaml::RequiredEnum, yaml::RequiredPositive;

const char* ToString(DisturbanceType t) { return t == DisturbanceType::kImpulse ? "impulse" : "push"; }

Disturbance ReadDisturbance(const YamlMap& m, double max_duration_s) {
  Disturbance d;
  d.type = RequiredEnum(m, "type", {DisturbanceType::kImpulse, DisturbanceType::kPush}, ToString);
  if (d.type == DisturbanceType::kImpulse) {
    OnlyKeys(m, {"t", "type", "delta_v"});
    d.t_s = m.RequiredDouble("t");
    d.delta_v_W_mps = RequiredDoubles<3>(m, "delta_v");
    CheckEach(m, "delta_v", d.delta_v_W_mps, kMaxImpulseMps);
  } else {
    OnlyKeys(m, {"t", "type", "force", "duration_s"});
    d.t_s = m.RequiredDouble("t");
    d.force_W_n = RequiredDoubles<3>(m, "force");
    CheckEach(m, "force", d.force_W_n, kMaxPushN);
    d.duration_s = RequiredPositive(m, "duration_s");
    m.CheckRange("duration_s", d.duration_s, 0.0, max_duration_s);
  }
  return d;
}

}  // namespace alphred::sim

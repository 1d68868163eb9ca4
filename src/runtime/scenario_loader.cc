// LoadScenario: the scenario file of DESIGN.md "Public contracts" into a validated Scenario.
//
// Order matters for the messages: every map's keys are read (types checked) and the map is
// Finish()ed before checks that combine keys of different maps (times against duration_s) and
// before the robot is looked up, so a misspelled `durration_s` is reported as the unknown key
// it is, not as a command "after the end" of the 5 s default duration.
#include <algorithm>
#include <cmath>
#include <array>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <numbers>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "core/check.h"
#include "core/config_error.h"
#include "core/yaml_reader.h"
#include "runtime/scenario.h"
#include "runtime/scenario_packages.h"

namespace alphred {
namespace {

namespace fs = std::filesystem;

// A scenario longer than an hour of simulated time is a typo (ms for s), not an experiment.
constexpr double kMaxDurationS = 3600.0;
// One HAL tick (sim/mujoco_robot.h): a shorter run would run no tick at all.
constexpr double kTickS = 0.001;
// Every loop runs at most once per 1 kHz HAL tick (DESIGN.md "Rates").
constexpr double kMaxLoopRateHz = 1000.0;
// The arena: terrain, disturbances and commands within what the physics represents well in
// double precision at 1 ms steps (docs/scenarios.md "Ranges and limits").
constexpr double kMaxArenaM = 100.0;         // |x|, |y| of any terrain item
constexpr double kMaxTerrainSizeM = 50.0;    // a box's or block's edge
constexpr double kMaxTerrainHeightM = 5.0;   // a step's height, a slope's top, a block
constexpr int kMaxTerrainItems = 1000;
constexpr long kMaxRandomBlocks = 10000;     // blocks one random_blocks item may place
constexpr int kMaxCommands = 100000;
constexpr int kMaxDisturbances = 10000;
constexpr double kMaxCommandSpeedMps = 10.0;
constexpr double kMaxCommandYawRateRadps = 10.0;
constexpr double kMaxImpulseMps = 20.0;      // per axis; the robot's top speed is ~2 m/s
constexpr double kMaxPushN = 5000.0;         // per axis; ~30 times the robot's weight
constexpr double kMaxPayloadKg = 50.0;       // ~3 times the robot's mass
constexpr double kMaxPayloadOffsetM = 1.0;   // per axis, from the body frame's origin
constexpr double kMinActuatorStrength = 0.5;   // the sweep's range is ±15 %
constexpr double kMaxActuatorStrength = 1.5;
// The robot every scenario of this project drives, when the file does not say.
constexpr const char* kDefaultRobot = "alphred2";

std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Spellings of the enums scenario.h gives no ToString for; they only ever appear in files.
const char* Name(PdOutput p) { return p == PdOutput::kPosition ? "position" : "torque"; }
const char* Name(MpcForm f) { return ToString(f); }
const char* Name(MpcBackend b) { return ToString(b); }
const char* Name(StartPose s) { return s == StartPose::kStanding ? "standing" : "lying"; }
const char* Name(sim::TerrainType t) {
  switch (t) {
    case sim::TerrainType::kBox: return "box";
    case sim::TerrainType::kStep: return "step";
    case sim::TerrainType::kSlope: return "slope";
    case sim::TerrainType::kRandomBlocks: return "random_blocks";
  }
  FailCheck("valid TerrainType", __FILE__, __LINE__, std::to_string(static_cast<int>(t)));
}
const char* Name(sim::DisturbanceType t) {
  return t == sim::DisturbanceType::kImpulse ? "impulse" : "push";
}
// The rest are spelled by scenario_names.cc, the one place logs and summaries also use.
const char* Name(Mode m) { return ToString(m); }
const char* Name(GaitName g) { return ToString(g); }
const char* Name(ControllerKind c) { return ToString(c); }
const char* Name(PlannerKind p) { return ToString(p); }
const char* Name(EstimatorKind e) { return ToString(e); }
const char* Name(PlanTiming t) { return ToString(t); }
const char* Name(ContactEstimatorKind c) { return ToString(c); }

// Reads `key` as one of `values`; an unknown word is an error listing the allowed ones.
template <class E>
E ReadEnum(const YamlMap& m, const std::string& key, std::initializer_list<E> values, E fallback) {
  std::vector<std::string> names;
  for (E v : values) names.emplace_back(Name(v));
  const std::string word = m.Choice(key, names, Name(fallback));
  // Choice() has thrown unless `word` is one of `names`.
  const auto index = std::find(names.begin(), names.end(), word) - names.begin();
  return *(values.begin() + index);
}

// Same, for keys without a sensible default (a terrain item's or disturbance's type).
template <class E>
E ReadRequiredEnum(const YamlMap& m, const std::string& key, std::initializer_list<E> values) {
  if (!m.Has(key)) {
    std::string list;
    for (E v : values) list += (list.empty() ? "" : " | ") + std::string(Name(v));
    m.Fail(key, "missing required key (" + list + ")");
  }
  return ReadEnum(m, key, values, *values.begin());
}

// A number within [lo, hi]: every numeric key has a documented range, so that nothing the
// loader accepts can overflow the physics or exhaust memory.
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

// A number in (0, hi].
double PositiveAtMost(const YamlMap& m, const std::string& key, double fallback, double hi) {
  const double v = m.Double(key, fallback);
  m.CheckPositive(key, v);
  m.CheckRange(key, v, 0.0, hi);
  return v;
}

// A list of numbers each within [-bound, bound].
template <std::size_t N>
void CheckEach(const YamlMap& m, const std::string& key, const std::array<double, N>& v, double bound) {
  for (double x : v) m.CheckRange(key, x, -bound, bound);
}

double RequiredPositive(const YamlMap& m, const std::string& key) {
  const double v = m.RequiredDouble(key);
  m.CheckPositive(key, v);
  return v;
}

// A number in [0, hi] (hi: gains and weights by default).
double NonNegative(const YamlMap& m, const std::string& key, double fallback, double hi = 1e6) {
  const double v = m.Double(key, fallback);
  if (!(v >= 0.0)) m.Fail(key, "must not be negative, got " + Num(v));
  m.CheckRange(key, v, 0.0, hi);
  return v;
}

// [roll, pitch] / [x, y] gain pairs and per-axis weight triples.
// Gains and weights above this only overflow the solvers' conditioning, never help.
constexpr double kMaxWeight = 1e6;

template <int N>
Eigen::Matrix<double, N, 1> NonNegativeN(const YamlMap& m, const std::string& key, const Eigen::Matrix<double, N, 1>& fallback,
                                         double hi = kMaxWeight) {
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
std::uint32_t Seed(const YamlMap& m, const std::string& key, std::uint32_t fallback) {
  if (!m.Has(key)) return fallback;
  const int v = m.RequiredInt(key);
  if (v < 0) m.Fail(key, "expected a non-negative integer, got " + std::to_string(v));
  return static_cast<std::uint32_t>(v);
}

template <std::size_t N>
std::array<double, N> RequiredDoubles(const YamlMap& m, const std::string& key) {
  const std::vector<double> v = m.DoubleList(key, N);
  std::array<double, N> out{};
  std::copy(v.begin(), v.end(), out.begin());
  return out;
}

// For items whose keys depend on their `type`: marks the type's keys as read and rejects the
// rest first, so `{type: box, sise: ...}` is reported as the unknown key `sise`, not as a
// missing `size`.
void OnlyKeys(const YamlMap& m, std::initializer_list<const char*> keys) {
  for (const char* k : keys) m.Has(k);
  m.Finish();
}

sim::TerrainItem ReadTerrainItem(const YamlMap& m) {
  sim::TerrainItem item;
  item.type = ReadRequiredEnum(m, "type",
                               {sim::TerrainType::kBox, sim::TerrainType::kStep,
                                sim::TerrainType::kSlope, sim::TerrainType::kRandomBlocks});
  switch (item.type) {
    case sim::TerrainType::kBox: {
      OnlyKeys(m, {"type", "pos", "size"});
      item.pos_W_m = RequiredDoubles<3>(m, "pos");
      CheckEach(m, "pos", item.pos_W_m, kMaxArenaM);
      item.size_m = RequiredDoubles<3>(m, "size");
      for (double s : item.size_m)
        if (!(s > 0.0)) m.Fail("size", "every size must be positive, got " + Num(s));
      CheckEach(m, "size", item.size_m, kMaxTerrainSizeM);
      break;
    }
    case sim::TerrainType::kStep: {
      OnlyKeys(m, {"type", "x", "height"});
      item.x_m = RequiredBounded(m, "x", -kMaxArenaM, kMaxArenaM);
      item.height_m = RequiredPositive(m, "height");
      m.CheckRange("height", item.height_m, 0.0, kMaxTerrainHeightM);
      break;
    }
    case sim::TerrainType::kSlope: {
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
    case sim::TerrainType::kRandomBlocks: {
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

GaitConfig ReadGait(const YamlMap& m, const GaitConfig& fallback = {}) {
  GaitConfig g = fallback;
  g.name = ReadEnum(m, "name",
                    {GaitName::kStand, GaitName::kWalk, GaitName::kTrot, GaitName::kPace,
                     GaitName::kBound, GaitName::kAmble, GaitName::kPronk, GaitName::kFlyingTrot},
                    g.name);
  g.stance_s = m.Double("stance_s", g.stance_s);
  g.swing_s = m.Double("swing_s", g.swing_s);
  // Standing has no phases, so its times are ignored rather than judged. A phase shorter
  // than 10 ticks cannot be tracked; one longer than 10 s is a typo.
  if (g.name != GaitName::kStand) {
    m.CheckRange("stance_s", g.stance_s, 0.01, 10.0);
    m.CheckRange("swing_s", g.swing_s, 0.01, 10.0);
  }
  m.Finish();
  return g;
}

MpcConfig ReadMpc(const YamlMap& m) {
  MpcConfig c;
  c.horizon = m.Int("horizon", c.horizon);
  // The MPC's matrices are sized for at most 20 stages at compile time (STYLE 10).
  m.CheckRange("horizon", c.horizon, 1, 20);
  c.dt_s = Bounded(m, "dt_s", c.dt_s, kTickS, 0.5);
  c.form = ReadEnum(m, "form", {MpcForm::kDirect, MpcForm::kIndirect}, c.form);
  c.swing_dynamics = m.Bool("swing_dynamics", c.swing_dynamics);
  c.rate_hz = PositiveAtMost(m, "rate_hz", c.rate_hz, kMaxLoopRateHz);
  c.backend = ReadEnum(m, "backend", {MpcBackend::kRiccati, MpcBackend::kDense, MpcBackend::kIpopt, MpcBackend::kActiveSet}, c.backend);
  if (const auto w = m.Map("weights")) {   // the diagonal L and alpha of D (4.57)
    MpcWeightOverrides& q = c.weights;   // over the robot's own (robot.yaml mpc_weights)
    for (auto [key, entry] : {std::pair{"theta", &q.theta}, std::pair{"position", &q.position},
                              std::pair{"omega", &q.omega}, std::pair{"velocity", &q.velocity}}) {
      if (w->Has(key)) *entry = NonNegativeN<3>(*w, key, Vec3::Zero(), kMaxWeight);
    }
    if (w->Has("force")) q.force = PositiveAtMost(*w, "force", 0.0, kMaxWeight);
    w->Finish();
  }
  m.Finish();
  return c;
}

PdConfig ReadPd(const YamlMap& m) {
  PdConfig c;
  c.mode = ReadEnum(m, "mode", {PdOutput::kPosition, PdOutput::kTorque}, c.mode);
  c.rate_hz = PositiveAtMost(m, "rate_hz", c.rate_hz, kMaxLoopRateHz);
  PdStanceConfig& g = c.gains;
  g.kp_height_npm = NonNegative(m, "kp_height", g.kp_height_npm);
  g.kd_height_nspm = NonNegative(m, "kd_height", g.kd_height_nspm);
  g.kp_attitude_nprad = NonNegativeN<2>(m, "kp_attitude", g.kp_attitude_nprad);
  g.kd_attitude_nsprad = NonNegativeN<2>(m, "kd_attitude", g.kd_attitude_nsprad);
  g.kp_xy = NonNegativeN<2>(m, "kp_xy", g.kp_xy);
  g.kd_xy_nspm = NonNegativeN<2>(m, "kd_xy", g.kd_xy_nspm);
  g.kd_yaw_rate_nmsprad = NonNegative(m, "kd_yaw_rate", g.kd_yaw_rate_nmsprad);
  g.max_yaw_moment_nm = NonNegative(m, "max_yaw_moment", g.max_yaw_moment_nm);
  g.yaw_friction_use = NonNegative(m, "yaw_friction_use", g.yaw_friction_use);
  g.kp_height_position_ps = NonNegative(m, "kp_height_position", g.kp_height_position_ps);
  g.kd_height_position = NonNegative(m, "kd_height_position", g.kd_height_position);
  g.kp_attitude_position_mpsprad = NonNegativeN<2>(m, "kp_attitude_position", g.kp_attitude_position_mpsprad);
  g.kd_attitude_position_mprad = NonNegativeN<2>(m, "kd_attitude_position", g.kd_attitude_position_mprad);
  const std::array<double, 3> jkp = m.Doubles<3>("joint_kp", {g.joint_kp_nm_per_rad.x(), g.joint_kp_nm_per_rad.y(), g.joint_kp_nm_per_rad.z()});
  const std::array<double, 3> jkd = m.Doubles<3>("joint_kd", {g.joint_kd_nms_per_rad.x(), g.joint_kd_nms_per_rad.y(), g.joint_kd_nms_per_rad.z()});
  for (int k = 0; k < 3; ++k) {
    if (!(jkp[k] >= 0.0)) m.Fail("joint_kp", "must not be negative, got " + Num(jkp[k]));
    if (!(jkd[k] >= 0.0)) m.Fail("joint_kd", "must not be negative, got " + Num(jkd[k]));
    m.CheckRange("joint_kp", jkp[k], 0.0, kMaxWeight);
    m.CheckRange("joint_kd", jkd[k], 0.0, kMaxWeight);
  }
  g.joint_kp_nm_per_rad = Vec3(jkp[0], jkp[1], jkp[2]);
  g.joint_kd_nms_per_rad = Vec3(jkd[0], jkd[1], jkd[2]);
  m.Finish();
  return c;
}

hal::SensorConfig ReadSensors(const YamlMap& m) {
  hal::SensorConfig c;
  c.latency_s = m.Double("latency_s", c.latency_s);
  m.CheckRange("latency_s", c.latency_s, 0.0, kMaxSensorDelayS);
  c.imu_noise = m.Bool("imu_noise", c.imu_noise);
  // Noise far beyond any IMU's datasheet (x100 and more) only tests the filter's arithmetic.
  c.gyro_noise_radps = NonNegative(m, "gyro_noise_radps", c.gyro_noise_radps, 1.0);
  c.accel_noise_mps2 = NonNegative(m, "accel_noise_mps2", c.accel_noise_mps2, 10.0);
  c.gyro_bias_walk_radps = NonNegative(m, "gyro_bias_walk_radps", c.gyro_bias_walk_radps, 0.1);
  c.accel_bias_walk_mps2 = NonNegative(m, "accel_bias_walk_mps2", c.accel_bias_walk_mps2, 1.0);
  c.gyro_bias_init_radps = NonNegative(m, "gyro_bias_init_radps", c.gyro_bias_init_radps, 0.5);
  c.accel_bias_init_mps2 = NonNegative(m, "accel_bias_init_mps2", c.accel_bias_init_mps2, 5.0);
  c.encoder_quantization = m.Bool("encoder_quantization", c.encoder_quantization);
  c.encoder_resolution_rad = PositiveAtMost(m, "encoder_resolution_rad", c.encoder_resolution_rad, 0.1);
  c.contact_threshold_n = PositiveAtMost(m, "contact_threshold_n", c.contact_threshold_n, 1000.0);
  c.contact_delay_s = NonNegative(m, "contact_delay_s", c.contact_delay_s);
  // The switch's delay line holds 199 ticks of 1 ms (sim/contact_switch.h).
  m.CheckRange("contact_delay_s", c.contact_delay_s, 0.0, 0.199);
  c.contact_touchdown_delay_s = NonNegative(m, "contact_touchdown_delay_s", c.contact_touchdown_delay_s);
  m.CheckRange("contact_touchdown_delay_s", c.contact_touchdown_delay_s, 0.0, 1.0);
  c.contact_false_swing_fraction = m.Double("contact_false_swing_fraction", c.contact_false_swing_fraction);
  m.CheckRange("contact_false_swing_fraction", c.contact_false_swing_fraction, 0.0, 1.0);
  c.contact_false_pulse_s = NonNegative(m, "contact_false_pulse_s", c.contact_false_pulse_s);
  m.CheckRange("contact_false_pulse_s", c.contact_false_pulse_s, 0.0, 1.0);
  c.contact_false_pulse_start_s = m.Doubles<2>("contact_false_pulse_start_s", c.contact_false_pulse_start_s);
  const auto [lo, hi] = c.contact_false_pulse_start_s;
  if (!(lo >= 0.0 && hi >= lo && hi <= 10.0))
    m.Fail("contact_false_pulse_start_s",
           "expected [lo, hi] seconds with 0 <= lo <= hi <= 10, got [" + Num(lo) + ", " + Num(hi) + "]");
  // IR range sensors (manipulation, docs/manipulation.md): voltage noise up to 0.5 V.
  c.ir_noise = m.Bool("ir_noise", c.ir_noise);
  c.ir_noise_v = NonNegative(m, "ir_noise_v", c.ir_noise_v, 0.5);
  m.Finish();
  return c;
}

// The `camera:` block: its presence switches the depth camera on unless `enabled: false`.
hal::DepthCameraConfig ReadCamera(const YamlMap& m) {
  hal::DepthCameraConfig c;
  c.enabled = m.Bool("enabled", true);
  c.width_px = m.Int("width_px", c.width_px);
  m.CheckRange("width_px", c.width_px, 1, hal::kMaxDepthWidthPx);
  c.height_px = m.Int("height_px", c.height_px);
  m.CheckRange("height_px", c.height_px, 1, hal::kMaxDepthHeightPx);
  c.hfov_deg = m.Double("hfov_deg", c.hfov_deg);
  m.CheckRange("hfov_deg", c.hfov_deg, 1.0, 170.0);
  c.vfov_deg = m.Double("vfov_deg", c.vfov_deg);
  m.CheckRange("vfov_deg", c.vfov_deg, 1.0, 170.0);
  c.rate_hz = PositiveAtMost(m, "rate_hz", c.rate_hz, kMaxLoopRateHz);
  c.min_depth_m = NonNegative(m, "min_depth_m", c.min_depth_m, 100.0);
  c.max_depth_m = PositiveAtMost(m, "max_depth_m", c.max_depth_m, 100.0);
  if (!(c.max_depth_m > c.min_depth_m))
    m.Fail("max_depth_m", "must exceed min_depth_m = " + Num(c.min_depth_m) + ", got " + Num(c.max_depth_m));
  c.noise = m.Bool("noise", c.noise);
  c.noise_frac_at_2m = NonNegative(m, "noise_frac_at_2m", c.noise_frac_at_2m, 1.0);
  c.quantization_m = NonNegative(m, "quantization_m", c.quantization_m, 1.0);
  const auto p = m.Doubles<3>("pos_B_m", {c.p_BC_m.x(), c.p_BC_m.y(), c.p_BC_m.z()});
  CheckEach(m, "pos_B_m", p, 2.0);   // on the robot
  c.p_BC_m = Vec3(p[0], p[1], p[2]);
  c.pitch_deg = m.Double("pitch_deg", c.pitch_deg);
  m.CheckRange("pitch_deg", c.pitch_deg, -90.0, 90.0);
  m.Finish();
  return c;
}

// Each entry holds the previous entry's values for the keys it leaves out: the file says only
// what changes, as "piecewise constant, held until the next entry" reads.
// `commands[i].gait`: a gait name, or {name, stance_s, swing_s} whose times default to the
// scenario's `gait:`.
GaitConfig ReadCommandGait(const YamlMap& m, const GaitConfig& scenario_gait) {
  const YAML::Node node = m.RequiredNode("gait");
  if (node.IsMap()) {
    const GaitConfig g = ReadGait(*m.Map("gait"), scenario_gait);
    return g;
  }
  GaitConfig g = scenario_gait;
  g.name = ReadEnum(m, "gait",
                    {GaitName::kStand, GaitName::kWalk, GaitName::kTrot, GaitName::kPace, GaitName::kBound,
                     GaitName::kAmble, GaitName::kPronk, GaitName::kFlyingTrot},
                    g.name);
  return g;
}

std::vector<Command> ReadCommands(const YamlMap& top, const GaitConfig& scenario_gait) {
  const std::vector<YamlMap> items = top.MapList("commands");
  // No timeline (or an empty one) means standing still for the whole run.
  if (items.empty()) return {Command{}};
  if (items.size() > static_cast<std::size_t>(kMaxCommands))
    top.Fail("commands", std::to_string(items.size()) + " entries; at most " + std::to_string(kMaxCommands));
  std::vector<Command> out;
  Command held;
  for (const YamlMap& m : items) {
    Command c = held;
    c.t_s = m.RequiredDouble("t");
    c.vx_mps = Bounded(m, "vx", held.vx_mps, -kMaxCommandSpeedMps, kMaxCommandSpeedMps);
    c.vy_mps = Bounded(m, "vy", held.vy_mps, -kMaxCommandSpeedMps, kMaxCommandSpeedMps);
    c.yaw_rate_radps = Bounded(m, "yaw_rate", held.yaw_rate_radps, -kMaxCommandYawRateRadps, kMaxCommandYawRateRadps);
    // Requests are not held: each entry makes its own (or none).
    c.has_mode = m.Has("mode");
    if (c.has_mode)
      c.mode = ReadEnum(m, "mode",
                        {Mode::kOmni, Mode::kDynamic, Mode::kCaster, Mode::kTripod, Mode::kBiped, Mode::kPronk},
                        Mode::kOmni);
    c.has_gait = m.Has("gait");
    if (c.has_gait) c.gait = ReadCommandGait(m, scenario_gait);
    m.Finish();
    out.push_back(c);
    held = c;
    held.has_mode = held.has_gait = false;
  }
  return out;
}

sim::Disturbance ReadDisturbance(const YamlMap& m) {
  sim::Disturbance d;
  d.type = ReadRequiredEnum(m, "type", {sim::DisturbanceType::kImpulse, sim::DisturbanceType::kPush});
  if (d.type == sim::DisturbanceType::kImpulse) {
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
    m.CheckRange("duration_s", d.duration_s, 0.0, kMaxDurationS);
  }
  return d;
}

// Task limits: a press beyond the actuators' reach of force (4 x 32 N m at ~0.3 m) or a
// strike faster than the legs move is a typo, not a task.
constexpr double kMaxTaskForceN = 500.0;
constexpr double kMaxStrikeSpeedMps = 5.0;
constexpr int kMaxTasks = 1000;

// The manipulation tasks of issue 13 (D 5.3): pick a named package, carry_to a point on the
// ground, drop the package held. `package` names an entry of `packages:`; the request carries
// its scenario size as the a-priori package information D 5.2.3 allows the robot to know.
void ReadManipulationTask(const YamlMap& m, const std::string& type,
                          const std::vector<sim::PackageConfig>& packages, TaskRequest* r) {
  if (type == "pick") {
    OnlyKeys(m, {"t", "type", "package"});
    r->kind = TaskKind::kPick;
    const std::string name = m.RequiredString("package");
    for (std::size_t k = 0; k < packages.size(); ++k)
      if (packages[k].name == name) {
        r->package = static_cast<int>(k);
        const auto& size = packages[k].size_m;
        r->package_size_m = Vec3(size[0], size[1], size[2]);
        r->point_W_m = Vec3(packages[k].pos_W_m[0], packages[k].pos_W_m[1], packages[k].pos_W_m[2]);
        r->package_yaw_rad = packages[k].yaw_deg * std::numbers::pi / 180.0;
      }
    if (r->package < 0) m.Fail("package", "'" + name + "' is not the name of an entry of packages:");
  } else if (type == "carry_to") {
    OnlyKeys(m, {"t", "type", "pos"});
    r->kind = TaskKind::kCarryTo;
    const auto pos = RequiredDoubles<2>(m, "pos");
    CheckEach(m, "pos", pos, kMaxArenaM);
    r->point_W_m = Vec3(pos[0], pos[1], 0.0);
  } else {
    OnlyKeys(m, {"t", "type"});
    r->kind = TaskKind::kDrop;
  }
}

// One `tasks:` entry. t defaults to the previous entry's (tasks run in order).
ScenarioTask ReadTask(const YamlMap& m, double previous_t_s, int index, const std::vector<sim::PackageConfig>& packages) {
  ScenarioTask task;
  TaskRequest& r = task.request;
  r.index = index;
  if (!m.Has("type")) m.Fail("type", "missing required key (press | strike | pick | carry_to | drop)");
  const std::string type = m.Choice("type", {"press", "strike", "pick", "carry_to", "drop"}, "");
  if (type == "pick" || type == "carry_to" || type == "drop") {
    task.t_s = m.Has("t") ? m.RequiredDouble("t") : previous_t_s;
    ReadManipulationTask(m, type, packages, &r);
    return task;
  }
  const bool press = type == "press";
  if (press)
    OnlyKeys(m, {"t", "type", "limb", "point", "force_n", "duration_s", "direction"});
  else
    OnlyKeys(m, {"t", "type", "limb", "point", "speed_mps", "direction"});
  r.kind = press ? TaskKind::kPress : TaskKind::kStrike;
  task.t_s = m.Has("t") ? m.RequiredDouble("t") : previous_t_s;
  const int limb = m.RequiredInt("limb");
  m.CheckRange("limb", limb, 1, kNumLimbs);
  r.limb = limb - 1;   // files count limbs from 1 (limb1..limb4), code from 0
  const auto point = RequiredDoubles<3>(m, "point");
  CheckEach(m, "point", point, kMaxArenaM);
  r.point_W_m = Vec3(point[0], point[1], point[2]);
  if (m.Has("direction")) {
    const auto d = RequiredDoubles<3>(m, "direction");
    const Vec3 dir(d[0], d[1], d[2]);
    if (!(dir.allFinite() && dir.norm() > 1e-6))
      m.Fail("direction", "must be a non-zero vector (the direction the foot pushes or strikes along)");
    r.direction_W = dir.normalized();
  }
  if (press) {
    r.force_n = RequiredPositive(m, "force_n");
    m.CheckRange("force_n", r.force_n, 0.0, kMaxTaskForceN);
    r.duration_s = RequiredPositive(m, "duration_s");
    m.CheckRange("duration_s", r.duration_s, 0.0, kMaxDurationS);
  } else {
    r.speed_mps = RequiredPositive(m, "speed_mps");
    m.CheckRange("speed_mps", r.speed_mps, 0.0, kMaxStrikeSpeedMps);
  }
  return task;
}

std::vector<ScenarioTask> ReadTasks(const YamlMap& top, const std::vector<sim::PackageConfig>& packages) {
  const std::vector<YamlMap> items = top.MapList("tasks");
  if (items.size() > static_cast<std::size_t>(kMaxTasks))
    top.Fail("tasks", std::to_string(items.size()) + " entries; at most " + std::to_string(kMaxTasks));
  std::vector<ScenarioTask> out;
  double t = 0.0;
  for (const YamlMap& m : items) {
    out.push_back(ReadTask(m, t, static_cast<int>(out.size()), packages));
    t = out.back().t_s;
  }
  return out;
}

// Times are checked once the whole file has been read (see the top of this file).
void CheckTimeline(const Scenario& s) {
  for (std::size_t i = 0; i < s.commands.size(); ++i) {
    const std::string key = "commands[" + std::to_string(i) + "].t";
    const double t = s.commands[i].t_s;
    if (i == 0 && t != 0.0)
      throw ConfigError(s.file, key, "the first command must be at t = 0, got " + Num(t));
    if (i > 0 && !(t > s.commands[i - 1].t_s))
      throw ConfigError(s.file, key,
                        Num(t) + " is not after commands[" + std::to_string(i - 1) +
                            "].t = " + Num(s.commands[i - 1].t_s));
    if (t > s.duration_s)
      throw ConfigError(s.file, key,
                        Num(t) + " is after the end of the scenario (duration_s = " +
                            Num(s.duration_s) + ")");
  }
  for (std::size_t i = 0; i < s.tasks.size(); ++i) {
    const std::string key = "tasks[" + std::to_string(i) + "].t";
    const double t = s.tasks[i].t_s;
    if (!(t >= 0.0 && t <= s.duration_s))
      throw ConfigError(s.file, key, Num(t) + " is outside the scenario's [0, " + Num(s.duration_s) + "] s");
    if (i > 0 && t < s.tasks[i - 1].t_s)
      throw ConfigError(s.file, key,
                        Num(t) + " is before tasks[" + std::to_string(i - 1) + "].t = " + Num(s.tasks[i - 1].t_s) +
                            " (tasks run in order)");
  }
  for (std::size_t i = 0; i < s.disturbances.size(); ++i) {
    const double t = s.disturbances[i].t_s;
    if (!(t >= 0.0 && t <= s.duration_s))
      throw ConfigError(s.file, "disturbances[" + std::to_string(i) + "].t",
                        Num(t) + " is outside the scenario's [0, " + Num(s.duration_s) + "] s");
  }
}

// The default output folder is out/<name>: a name is one plain file name, never a path.
// `payload:` (sim/plant_variation.h): a point mass the controller is not told of.
sim::PayloadConfig ReadPayload(const YamlMap& m) {
  sim::PayloadConfig p;
  p.mass_kg = NonNegative(m, "mass_kg", p.mass_kg, kMaxPayloadKg);
  if (m.Has("offset")) {
    const std::array<double, 3> o = RequiredDoubles<3>(m, "offset");
    CheckEach(m, "offset", o, kMaxPayloadOffsetM);
    p.offset_B_m = Vec3(o[0], o[1], o[2]);
  }
  m.Finish();
  return p;
}

void CheckPlainName(const YamlMap& top, const std::string& name) {
  if (name.empty()) top.Fail("name", "must not be empty");
  if (name == "." || name == ".." || name.find('/') != std::string::npos || name.find('\\') != std::string::npos)
    top.Fail("name", "'" + name + "' is not a plain file name (no '/', '.' or '..': it names out/<name>)");
  if (name.size() > 128) top.Fail("name", "longer than 128 characters");
  for (const unsigned char c : name)
    if (c < 0x20 || c == 0x7F) top.Fail("name", "holds a control character");
}

bool HasRobotYaml(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "robot.yaml", ec);
}

// The robots/ folder of the checkout the scenario lives in: the nearest one above its folder.
fs::path RobotsAbove(fs::path dir) {
  std::error_code ec;
  for (; !dir.empty(); dir = dir.parent_path()) {
    if (fs::is_directory(dir / "robots", ec)) return dir / "robots";
    if (dir == dir.root_path()) break;
  }
  return {};
}

// The robots installed with the running binary (`cmake --install`): <binary's folder>/
// ALPHRED_INSTALL_ROBOTS_REL (../share/alphred/robots under the usual layout). Empty when the
// binary's path is unknown.
fs::path InstalledRobots() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return {};
  return (exe.parent_path() / ALPHRED_INSTALL_ROBOTS_REL).lexically_normal();
}

// `robot` is a folder name under robots/ (of the scenario's checkout, else of the working
// directory, else the robots installed with the binary, else beside the scenario) or, when it
// has a '/', a path relative to the scenario's folder or absolute. Returns the folder,
// absolute and canonical.
std::string ResolveRobot(const YamlMap& top, const std::string& robot) {
  const fs::path scenario_dir = fs::absolute(top.file()).parent_path();
  std::vector<fs::path> candidates;
  std::vector<fs::path> robots_dirs;
  if (robot.find('/') != std::string::npos) {
    const fs::path p(robot);
    candidates.push_back(p.is_absolute() ? p : scenario_dir / p);
  } else {
    std::error_code ec;
    const fs::path cwd = fs::current_path(ec);
    for (const fs::path& r : {RobotsAbove(scenario_dir), cwd.empty() ? cwd : cwd / "robots", InstalledRobots()}) {
      if (!r.empty() && fs::is_directory(r, ec) &&
          std::find(robots_dirs.begin(), robots_dirs.end(), r) == robots_dirs.end()) {
        robots_dirs.push_back(r);
        candidates.push_back(r / robot);
      }
    }
    candidates.push_back(scenario_dir / robot);
  }
  for (const fs::path& c : candidates)
    if (HasRobotYaml(c)) return fs::canonical(c).string();

  std::string tried;
  for (const fs::path& c : candidates)
    tried += (tried.empty() ? "" : " or ") + c.lexically_normal().string();
  // Naming what does exist turns a typo into a one-look fix.
  std::vector<std::string> known;
  for (const fs::path& r : robots_dirs) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(r, ec))
      if (HasRobotYaml(e.path())) known.push_back(e.path().filename().string());
  }
  std::sort(known.begin(), known.end());
  known.erase(std::unique(known.begin(), known.end()), known.end());
  std::string known_list;
  for (const std::string& k : known) known_list += (known_list.empty() ? "" : ", ") + k;
  top.Fail("robot", "unknown robot '" + robot + "' (no robot.yaml in " + tried + ")" +
                        (known.empty() ? "" : "; known robots: " + known_list));
}

}  // namespace

Scenario LoadScenario(const std::string& path) {
  {
    // LoadFile would report a folder as "not a mapping"; say what is really wrong.
    std::error_code ec;
    if (!fs::exists(path, ec)) throw ConfigError(path, "", "no such file");
    if (fs::is_directory(path, ec)) throw ConfigError(path, "", "is a folder, not a scenario file");
  }
  const YamlMap top = YamlMap::LoadFile(path);

  Scenario s;
  s.file = path;
  s.name = top.String("name", fs::path(path).stem().string());
  CheckPlainName(top, s.name);
  s.robot = top.String("robot", kDefaultRobot);
  if (s.robot.empty()) top.Fail("robot", "must not be empty");
  s.duration_s = top.Double("duration_s", s.duration_s);
  top.CheckPositive("duration_s", s.duration_s);
  if (s.duration_s < kTickS)
    top.Fail("duration_s", "shorter than one " + Num(kTickS * 1000) + " ms tick, got " + Num(s.duration_s));
  if (s.duration_s > kMaxDurationS)
    top.Fail("duration_s", "at most " + Num(kMaxDurationS) + " s, got " + Num(s.duration_s));
  s.seed = Seed(top, "seed", s.seed);
  s.start = ReadEnum(top, "start", {StartPose::kStanding, StartPose::kLying}, s.start);

  if (const auto ground = top.Map("ground")) {
    // MuJoCo's contact is stable for time constants of at least two 1 ms steps.
    s.ground.friction = Bounded(*ground, "friction", s.ground.friction, 0.01, 10.0);
    s.ground.contact_time_constant_s =
        Bounded(*ground, "contact_time_constant_s", s.ground.contact_time_constant_s, 2 * kTickS, 1.0);
    s.ground.contact_damping_ratio = Bounded(*ground, "contact_damping_ratio", s.ground.contact_damping_ratio, 0.1, 10.0);
    s.ground.elliptic_cone = ground->Choice("friction_cone", {"pyramidal", "elliptic"}, "pyramidal") == "elliptic";
    s.ground.impratio = Bounded(*ground, "impratio", s.ground.impratio, 1.0, 100.0);
    if (s.ground.impratio != 1.0 && !s.ground.elliptic_cone)
      ground->Fail("impratio", "above 1 only with friction_cone: elliptic (MuJoCo's advice for pyramidal cones)");
    ground->Finish();
  }
  {
    const std::vector<YamlMap> items = top.MapList("terrain");
    if (items.size() > static_cast<std::size_t>(kMaxTerrainItems))
      top.Fail("terrain", std::to_string(items.size()) + " items; at most " + std::to_string(kMaxTerrainItems));
    for (const YamlMap& item : items) s.terrain.push_back(ReadTerrainItem(item));
  }

  s.mode = ReadEnum(top, "mode",
                    {Mode::kOmni, Mode::kDynamic, Mode::kCaster, Mode::kTripod, Mode::kBiped,
                     Mode::kPronk},
                    s.mode);
  if (const auto gait = top.Map("gait")) s.gait = ReadGait(*gait);
  s.controller = ReadEnum(top, "controller",
                          {ControllerKind::kStand, ControllerKind::kMpc, ControllerKind::kPd},
                          s.controller);
  if (const auto mpc = top.Map("mpc")) s.mpc = ReadMpc(*mpc);
  if (const auto pd = top.Map("pd")) s.pd = ReadPd(*pd);
  s.planner = ReadEnum(top, "planner",
                       {PlannerKind::kStraightLine, PlannerKind::kZmpQp, PlannerKind::kNlp},
                       s.planner);
  if (const auto planning = top.Map("planning")) {
    s.planning.timing = ReadEnum(*planning, "timing", {PlanTiming::kFixed, PlanTiming::kMeasured}, s.planning.timing);
    s.planning.latency_s = NonNegative(*planning, "latency_s", s.planning.latency_s, 10.0);
    s.planning.fail_plan = planning->Int("fail_plan", s.planning.fail_plan);
    if (s.planning.fail_plan < -1) planning->Fail("fail_plan", "must be -1 (none) or a plan index >= 0");
    s.planning.restart_after_stop = planning->Bool("restart_after_stop", s.planning.restart_after_stop);
    planning->Finish();
  }
  s.estimator = ReadEnum(top, "estimator",
                         {EstimatorKind::kGroundTruth, EstimatorKind::kEkf, EstimatorKind::kUkf},
                         s.estimator);
  s.contact_estimator = ReadEnum(top, "contact_estimator",
                                 {ContactEstimatorKind::kFused, ContactEstimatorKind::kSwitch},
                                 s.contact_estimator);
  if (const auto sensors = top.Map("sensors")) s.sensors = ReadSensors(*sensors);
  if (const auto camera = top.Map("camera")) s.camera = ReadCamera(*camera);

  s.commands = ReadCommands(top, s.gait);
  {
    const std::vector<YamlMap> items = top.MapList("disturbances");
    if (items.size() > static_cast<std::size_t>(kMaxDisturbances))
      top.Fail("disturbances", std::to_string(items.size()) + " entries; at most " + std::to_string(kMaxDisturbances));
    for (const YamlMap& item : items) s.disturbances.push_back(ReadDisturbance(item));
  }

  s.packages = ReadPackages(top, kTickS);   // packages: (scenario_packages.h)
  s.tasks = ReadTasks(top, s.packages);
  if (const auto payload = top.Map("payload")) s.payload = ReadPayload(*payload);
  s.actuator_strength = Bounded(top, "actuator_strength", s.actuator_strength, kMinActuatorStrength, kMaxActuatorStrength);

  s.estimator_rate_hz = PositiveAtMost(top, "estimator_rate_hz", s.estimator_rate_hz, kMaxLoopRateHz);
  s.planner_rate_hz = PositiveAtMost(top, "planner_rate_hz", s.planner_rate_hz, kMaxLoopRateHz);
  s.log_rate_hz = PositiveAtMost(top, "log_rate_hz", s.log_rate_hz, kMaxLoopRateHz);
  if (const auto runtime = top.Map("runtime")) {
    s.runtime.processes = runtime->Bool("processes", s.runtime.processes);
    runtime->Finish();
  }
  s.faults = ReadFaults(top, s.duration_s);   // runtime/faults.h
  top.Finish();

  CheckTimeline(s);
  // The simulator applies disturbances with a cursor, so hand them over in time order
  // (stable, so equal times keep the file's order); messages above used the file's indices.
  std::stable_sort(s.disturbances.begin(), s.disturbances.end(),
                   [](const sim::Disturbance& a, const sim::Disturbance& b) { return a.t_s < b.t_s; });
  s.robot_dir = ResolveRobot(top, s.robot);
  return s;
}

}  // namespace alphred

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
#include "core/yaml_values.h"
#include "qp/ipopt_solver.h"
#include "runtime/control_cycle.h"
#include "runtime/scenario.h"
#include "runtime/scenario_packages.h"

namespace alphred {
namespace {

namespace fs = std::filesystem;

using yaml::Bounded, yaml::CheckEach, yaml::NonNegative, yaml::NonNegativeN, yaml::Num, yaml::OnlyKeys,
    yaml::PositiveAtMost, yaml::RequiredDoubles, yaml::RequiredPositive, yaml::Seed, yaml::kMaxWeight;

// A scenario longer than an hour of simulated time is a typo (ms for s), not an experiment.
constexpr double kMaxDurationS = 3600.0;
// One HAL tick (sim/mujoco_robot.h): a shorter run would run no tick at all.
constexpr double kTickS = 0.001;
// Every loop runs at most once per 1 kHz HAL tick (DESIGN.md "Rates").
constexpr double kMaxLoopRateHz = 1000.0;
// The arena's limits (docs/scenarios.md "Ranges and limits") are the simulator's
// (sim/terrain.h); each block's reader sits beside its struct and checks its own keys.
constexpr double kMaxArenaM = sim::kMaxArenaM;   // |x|, |y| of terrain, commands' and tasks' points
constexpr int kMaxTerrainItems = 1000;
constexpr int kMaxCommands = 100000;
constexpr int kMaxDisturbances = 10000;
constexpr double kMaxCommandSpeedMps = 10.0;
constexpr double kMaxCommandYawRateRadps = 10.0;
constexpr double kMinActuatorStrength = 0.5;   // the sweep's range is ±15 %
constexpr double kMaxActuatorStrength = 1.5;
// The robot every scenario of this project drives, when the file does not say.
constexpr const char* kDefaultRobot = "alphred2";

// Spellings of the enums scenario.h gives no ToString for; they only ever appear in files.
const char* Name(PdOutput p) { return p == PdOutput::kPosition ? "position" : "torque"; }
const char* Name(StartPose s) { return s == StartPose::kStanding ? "standing" : "lying"; }
// The rest are spelled by the modules that own them (scenario_names.cc for the runtime's
// own), the one place logs and summaries also use.
std::string Name(mpc::MpcForm f) { return std::string(mpc::ToString(f)); }
std::string Name(mpc::SwingReaction r) { return std::string(mpc::ToString(r)); }
std::string Name(qp::QpBackendKind b) { return std::string(qp::ToString(b)); }
const char* Name(ContactSource c) { return ToString(c); }
const char* Name(Mode m) { return ToString(m); }
const char* Name(ControllerKind c) { return ToString(c); }
const char* Name(PlannerKind p) { return ToString(p); }
const char* Name(EstimatorKind e) { return ToString(e); }

// Reads `key` as one of `values`, spelled by Name() above.
template <class E>
E ReadEnum(const YamlMap& m, const std::string& key, std::initializer_list<E> values, E fallback) {
  return yaml::Enum(m, key, values, fallback, [](E v) { return Name(v); });
}

MpcConfig ReadMpc(const YamlMap& m) {
  MpcConfig c;
  c.horizon = m.Int("horizon", c.horizon);
  // The MPC's matrices are sized for at most 20 stages at compile time (STYLE 10).
  m.CheckRange("horizon", c.horizon, 1, qp::kMaxHorizon);
  c.dt_s = Bounded(m, "dt_s", c.dt_s, kTickS, 0.5);
  c.form = ReadEnum(m, "form", {mpc::MpcForm::kDirect, mpc::MpcForm::kIndirect}, c.form);
  c.swing_dynamics = m.Bool("swing_dynamics", c.swing_dynamics);
  c.swing_reaction = ReadEnum(m, "swing_reaction", {mpc::SwingReaction::kFootForce, mpc::SwingReaction::kHipWrench},
                              c.swing_reaction);
  c.swing_prediction_delay_s = Bounded(m, "swing_prediction_delay_s", c.swing_prediction_delay_s, 0.0, 0.1);
  c.swing_force_reference = m.Bool("swing_force_reference", c.swing_force_reference);
  c.payload_model = m.Bool("payload_model", c.payload_model);
  c.rate_hz = PositiveAtMost(m, "rate_hz", c.rate_hz, kMaxLoopRateHz);
  c.backend = ReadEnum(m, "backend",
                       {qp::QpBackendKind::kRiccati, qp::QpBackendKind::kDense, qp::QpBackendKind::kIpopt,
                        qp::QpBackendKind::kActiveSet},
                       c.backend);
  if (c.backend == qp::QpBackendKind::kIpopt && !qp::IpoptAvailable())
    m.Fail("backend", std::string("'ipopt' ") + qp::kNoIpoptMessage);
  if (const auto w = m.Map("weights")) {   // the diagonal L and alpha of D (4.57)
    MpcWeightOverrides& q = c.weight_overrides;   // over the robot's own (robot.yaml mpc_weights)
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
  ReadPdStanceGains(m, &c.gains);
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
    return ReadGaitConfig(*m.Map("gait"), scenario_gait);
  }
  GaitConfig g = scenario_gait;
  g.name = ReadGaitType(m, "gait", g.name);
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
  const auto mode_requests = std::count_if(out.begin(), out.end(), [](const Command& c) { return c.has_mode; });
  if (mode_requests > kMaxModeRequests)
    top.Fail("commands", std::to_string(mode_requests) + " mode requests (entries with mode:); at most " +
                             std::to_string(kMaxModeRequests) + " (the mode machine's record capacity)");
  return out;
}

// Task limits: a press beyond the actuators' reach of force (4 x 32 N m at ~0.3 m) or a
// strike faster than the legs move is a typo, not a task.
constexpr double kMaxTaskForceN = 500.0;
constexpr double kMaxStrikeSpeedMps = 5.0;
constexpr int kMaxTasks = 1000;

// The manipulation tasks of issue 13 (D 5.3): approach a named package (face it and lie down),
// pick it, carry_to a point on the ground, drop the package held. `package` names an entry of
// `packages:`; the request carries its scenario size and pose as the a-priori package
// information D 5.2.3 allows the robot to know.
void ReadManipulationTask(const YamlMap& m, const std::string& type,
                          const std::vector<sim::PackageConfig>& packages, TaskRequest* r) {
  if (type == "pick" || type == "approach") {
    OnlyKeys(m, {"t", "type", "package"});
    r->kind = type == "pick" ? TaskKind::kPick : TaskKind::kApproach;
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
  if (!m.Has("type")) m.Fail("type", "missing required key (press | strike | approach | pick | carry_to | drop)");
  const std::string type = m.Choice("type", {"press", "strike", "approach", "pick", "carry_to", "drop"}, "");
  if (type == "approach" || type == "pick" || type == "carry_to" || type == "drop") {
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
    TaskRequest& r = out.back().request;
    if (r.kind != TaskKind::kDrop) continue;
    // A drop sets down the package of the last pick before it, at the last carry_to's point
    // before it (none: where the robot stands); summary.json scores where it comes to rest.
    bool have_point = false;
    for (auto it = out.rbegin() + 1; it != out.rend(); ++it) {
      if (it->request.kind == TaskKind::kCarryTo && !have_point) {
        r.point_W_m = it->request.point_W_m;
        r.has_point = have_point = true;
      }
      if (it->request.kind == TaskKind::kPick) {
        r.package = it->request.package;
        break;
      }
    }
    if (r.package < 0) m.Fail("type", "drop needs a pick before it in tasks: (the package it sets down)");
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
    s.ground = sim::ReadGroundConfig(*ground, kTickS);
  }
  {
    const std::vector<YamlMap> items = top.MapList("terrain");
    if (items.size() > static_cast<std::size_t>(kMaxTerrainItems))
      top.Fail("terrain", std::to_string(items.size()) + " items; at most " + std::to_string(kMaxTerrainItems));
    for (const YamlMap& item : items) s.terrain.push_back(sim::ReadTerrainItem(item));
  }

  s.mode = ReadEnum(top, "mode",
                    {Mode::kOmni, Mode::kDynamic, Mode::kCaster, Mode::kTripod, Mode::kBiped,
                     Mode::kPronk},
                    s.mode);
  if (const auto gait = top.Map("gait")) s.gait = ReadGaitConfig(*gait);
  s.controller = ReadEnum(top, "controller",
                          {ControllerKind::kStand, ControllerKind::kMpc, ControllerKind::kPd},
                          s.controller);
  if (const auto mpc = top.Map("mpc")) s.mpc = ReadMpc(*mpc);
  if (const auto pd = top.Map("pd")) s.pd = ReadPd(*pd);
  s.planner = ReadEnum(top, "planner",
                       {PlannerKind::kStraightLine, PlannerKind::kZmpQp, PlannerKind::kNlp},
                       s.planner);
  if (s.planner == PlannerKind::kNlp && !qp::IpoptAvailable())
    top.Fail("planner", std::string("'nlp' ") + qp::kNoIpoptMessage);
  if (const auto planning = top.Map("planning")) s.planning = ReadPlanningConfig(*planning);
  s.estimator = ReadEnum(top, "estimator",
                         {EstimatorKind::kGroundTruth, EstimatorKind::kEkf, EstimatorKind::kUkf},
                         s.estimator);
  s.contact_estimator = ReadEnum(top, "contact_estimator",
                                 {ContactSource::kFused, ContactSource::kSwitch},
                                 s.contact_estimator);
  if (const auto sensors = top.Map("sensors")) s.sensors = hal::ReadSensorConfig(*sensors, kMaxSensorDelayS);
  if (const auto camera = top.Map("camera")) s.camera = hal::ReadDepthCameraConfig(*camera, kMaxLoopRateHz);

  s.commands = ReadCommands(top, s.gait);
  {
    const std::vector<YamlMap> items = top.MapList("disturbances");
    if (items.size() > static_cast<std::size_t>(kMaxDisturbances))
      top.Fail("disturbances", std::to_string(items.size()) + " entries; at most " + std::to_string(kMaxDisturbances));
    for (const YamlMap& item : items) s.disturbances.push_back(sim::ReadDisturbance(item, kMaxDurationS));
  }

  s.packages = ReadPackages(top, kTickS);   // packages: (scenario_packages.h)
  s.tasks = ReadTasks(top, s.packages);
  if (const auto payload = top.Map("payload")) s.payload = sim::ReadPayloadConfig(*payload);
  s.actuator_strength = Bounded(top, "actuator_strength", s.actuator_strength, kMinActuatorStrength, kMaxActuatorStrength);

  s.estimator_rate_hz = PositiveAtMost(top, "estimator_rate_hz", s.estimator_rate_hz, kMaxLoopRateHz);
  s.estimator_still_update = top.Bool("estimator_still_update", s.estimator_still_update);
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

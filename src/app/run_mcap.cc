#include "app/run_mcap.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <utility>

#include "control/limb_state_machine.h"
#include "core/check.h"
#include "record/foxglove_schemas.h"
#include "record/json_text.h"
#include "sim/arena.h"

namespace alphred::app {
namespace {

using record::JsonText;
using record::SchemaArray;
using record::SchemaBool;
using record::SchemaInteger;
using record::SchemaNumber;
using record::SchemaObject;
using record::SchemaProperty;
using record::SchemaString;
using record::SchemaXyz;

constexpr const char* kJointNames[] = {"hip_yaw", "hip_pitch", "knee"};

std::uint64_t Nanoseconds(double t_s) { return t_s <= 0.0 ? 0 : static_cast<std::uint64_t>(std::llround(t_s * 1e9)); }

std::string Props(std::initializer_list<std::string> properties) {
  std::string s;
  for (const std::string& p : properties) {
    if (!s.empty()) s += ", ";
    s += p;
  }
  return s;
}

// ---- log columns ------------------------------------------------------------------------------
// Column indices of the log buffer, resolved once by name (StandardLogColumns()).
struct Columns {
  explicit Columns(const LogBuffer& log) : log_(log) {}
  int operator()(const std::string& name) const {
    const int c = log_.Column(name);
    ALPHRED_CHECK(c >= 0, "run.mcap: log.csv has no column " + name);
    return c;
  }
  const LogBuffer& log_;
};

struct Xyz {
  int x, y, z;
};

struct BaseColumns {
  Xyz p, rpy, v, w;
  bool has_w = true;
};

BaseColumns Base(const Columns& col, const std::string& prefix, bool with_w) {
  const std::string p = prefix;
  BaseColumns b;
  b.p = {col(p + "base_x_m"), col(p + "base_y_m"), col(p + "base_z_m")};
  b.rpy = {col(p + "roll_rad"), col(p + "pitch_rad"), col(p + "yaw_rad")};
  b.v = {col(p + "vx_W_mps"), col(p + "vy_W_mps"), col(p + "vz_W_mps")};
  b.has_w = with_w;
  if (with_w) b.w = {col(p + "wx_B_radps"), col(p + "wy_B_radps"), col(p + "wz_B_radps")};
  return b;
}

// R_WB from ZYX Euler angles (docs/notation.md, D (1.29)): R = Rz(yaw) Ry(pitch) Rx(roll).
Quat QuatFromRpy(double roll, double pitch, double yaw) {
  return Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
              Eigen::AngleAxisd(roll, Vec3::UnitX()));
}

void Timestamp(JsonText& j, const char* key, std::uint64_t ns) {
  j.Key(key).BeginObject().FieldInt("sec", static_cast<long long>(ns / 1000000000ull));
  j.FieldInt("nsec", static_cast<long long>(ns % 1000000000ull)).EndObject();
}

void Quaternion(JsonText& j, const char* key, const Quat& q) { j.Xyzw(key, q.x(), q.y(), q.z(), q.w()); }

void Pose(JsonText& j, const Vec3& p, const Quat& q) {
  j.Key("pose").BeginObject().Xyz("position", p.x(), p.y(), p.z());
  Quaternion(j, "orientation", q);
  j.EndObject();
}

void Color(JsonText& j, const char* key, double r, double g, double b, double a) {
  j.Key(key).BeginObject().Field("r", r).Field("g", g).Field("b", b).Field("a", a).EndObject();
}

// ---- schemas of alphred's own channels ------------------------------------------------------------
std::string XyzSchema(const std::string& description) { return SchemaXyz("xyz", description); }

std::string BaseStateSchema() {
  return SchemaObject(
      "alphred.BaseState", "pose and twist of the body frame B in the world W",
      Props({SchemaProperty("t_s", SchemaNumber("simulated time, s")),
             SchemaProperty("p_WB_m", XyzSchema("position of B in W, m")),
             SchemaProperty("rpy_rad", SchemaObject("rpy", "ZYX Euler angles of R_WB, rad",
                                                    Props({SchemaProperty("roll", SchemaNumber("roll, rad")),
                                                           SchemaProperty("pitch", SchemaNumber("pitch, rad")),
                                                           SchemaProperty("yaw", SchemaNumber("yaw, rad"))}))),
             SchemaProperty("q_WB", SchemaObject("quaternion", "R_WB as a unit quaternion",
                                                 Props({SchemaProperty("x", SchemaNumber("x")),
                                                        SchemaProperty("y", SchemaNumber("y")),
                                                        SchemaProperty("z", SchemaNumber("z")),
                                                        SchemaProperty("w", SchemaNumber("w"))}))),
             SchemaProperty("v_W_mps", XyzSchema("velocity of B in W, m/s")),
             SchemaProperty("w_B_radps", XyzSchema("angular velocity in B, rad/s (absent for the estimate)"))}));
}

std::string VelocityCommandSchema() {
  return SchemaObject("alphred.VelocityCommand", "the user's command, body frame",
                      Props({SchemaProperty("t_s", SchemaNumber("simulated time, s")),
                             SchemaProperty("vx_B_mps", SchemaNumber("forward velocity, m/s")),
                             SchemaProperty("vy_B_mps", SchemaNumber("lateral velocity, m/s")),
                             SchemaProperty("yaw_rate_radps", SchemaNumber("yaw rate, rad/s"))}));
}

std::string JointsSchema(const char* title, const char* description, const char* q, const char* qd,
                         const char* tau, const char* what) {
  const std::string joint = SchemaObject(
      "joint", "one joint",
      Props({SchemaProperty("name", SchemaString("limb{1..4}_{hip_yaw,hip_pitch,knee}")),
             SchemaProperty(q, SchemaNumber(std::string(what) + " angle, rad")),
             SchemaProperty(qd, SchemaNumber(std::string(what) + " rate, rad/s")),
             SchemaProperty(tau, SchemaNumber(std::string(what) + " torque, N m"))}));
  return SchemaObject(title, description,
                      Props({SchemaProperty("t_s", SchemaNumber("simulated time, s")),
                             SchemaProperty("joints", SchemaArray(joint, "12 joints, limb by limb"))}));
}

std::string ContactsSchema() {
  const std::string limb = SchemaObject(
      "limb_contact", "one limb's contact",
      Props({SchemaProperty("limb", SchemaInteger("1..4")),
             SchemaProperty("desired", SchemaBool("the schedule's contact")),
             SchemaProperty("switch", SchemaBool("the foot switch")),
             SchemaProperty("probability", SchemaNumber("the controller's contact probability, 0..1")),
             SchemaProperty("f_W_n", XyzSchema("contact force on the foot from the ground, world frame, N")),
             SchemaProperty("p_WF_m", XyzSchema("foot position in W, m")),
             SchemaProperty("limb_state", SchemaInteger("limb state machine state (D 4.1), 0..6")),
             SchemaProperty("limb_state_name", SchemaString("stance, swing, touchdown, ..."))}));
  return SchemaObject("alphred.Contacts", "contacts of the four feet",
                      Props({SchemaProperty("t_s", SchemaNumber("simulated time, s")),
                             SchemaProperty("limbs", SchemaArray(limb, "limbs 1..4"))}));
}

std::string SolverStatsSchema() {
  return SchemaObject("alphred.SolverStats", "counters of the controller's solver and the HAL's safety check",
                      Props({SchemaProperty("t_s", SchemaNumber("simulated time, s")),
                             SchemaProperty("solver_failures", SchemaInteger("controller solver failures so far")),
                             SchemaProperty("rejected_commands",
                                            SchemaInteger("non-finite commands the HAL replaced by damping so far"))}));
}

std::string EventSchema() {
  return SchemaObject(
      "alphred.Event", "something that happened once: a solver failure, a rejected command, a plan not used, a fall",
      Props({SchemaProperty("t_s", SchemaNumber("simulated time, s")),
             SchemaProperty("kind", SchemaString("solver_failure | rejected_command | plan_not_used | fall")),
             SchemaProperty("detail", SchemaString("what and why")),
             SchemaProperty("count", SchemaInteger("events of this kind so far, this one included"))}));
}

std::string PathSchema(const char* what) {
  return SchemaArray(SchemaObject("path_point", what,
                                  Props({SchemaProperty("t_s", SchemaNumber("plan time, s")),
                                         SchemaProperty("x", SchemaNumber("x in W, m")),
                                         SchemaProperty("y", SchemaNumber("y in W, m")),
                                         SchemaProperty("z", SchemaNumber("z in W, m"))})),
                     std::string(what) + ", every 0.02 s and at T");
}

std::string PlanSchema() {
  return SchemaObject(
      "alphred.Plan", "one plan of the trajectory planner in W (the fields of plans/plan_NNN.json but the map)",
      Props({SchemaProperty("index", SchemaInteger("0, 1, ... in the order made")),
             SchemaProperty("status", SchemaString("the planner's status")),
             SchemaProperty("used", SchemaBool("false: failed or late, the previous plan's safe stop was kept")),
             SchemaProperty("t_request_s", SchemaNumber("simulated time the planner started, s")),
             SchemaProperty("t_ready_s", SchemaNumber("simulated time its solve finished, s")),
             SchemaProperty("t_start_s", SchemaNumber("simulated time the robot began executing it, s")),
             SchemaProperty("solve_ms", SchemaNumber("wall-clock time of planning + vision + solve, ms")),
             SchemaProperty("iterations", SchemaInteger("solver iterations")),
             SchemaProperty("origin_W_m", XyzSchema("plan frame P's origin in W, m")),
             SchemaProperty("yaw_W_rad", SchemaNumber("plan frame P's yaw in W, rad")),
             SchemaProperty("duration_s", SchemaNumber("plan horizon T, s")),
             SchemaProperty("com_W_m", PathSchema("CoM path")),
             SchemaProperty("cop_W_m", PathSchema("CoP path (D (3.7))"))}));
}

std::string FootholdsSchema() {
  const std::string step = SchemaObject(
      "step", "one step of a foot (D (3.24))",
      Props({SchemaProperty("liftoff_s", SchemaNumber("plan time, s")),
             SchemaProperty("touchdown_s", SchemaNumber("plan time, s")),
             SchemaProperty("nominal_W_m", XyzSchema("the footstep planner's foothold (D (3.25)), m")),
             SchemaProperty("adjusted_W_m", XyzSchema("the vision adjuster's foothold (D (3.30)), m")),
             SchemaProperty("optimized_W_m", XyzSchema("where the plan puts the foot, m")),
             SchemaProperty("alpha", SchemaNumber("the adjuster's score, 0..1"))}));
  const std::string foot = SchemaObject(
      "foot", "one foot",
      Props({SchemaProperty("limb", SchemaInteger("1..4")),
             SchemaProperty("p0_W_m", XyzSchema("where the foot stands at the plan's start, m")),
             SchemaProperty("steps", SchemaArray(step, "its first two steps"))}));
  return SchemaObject("alphred.Footholds", "the footholds of one plan, world frame",
                      Props({SchemaProperty("index", SchemaInteger("the plan's index")),
                             SchemaProperty("t_start_s", SchemaNumber("simulated time the plan starts, s")),
                             SchemaProperty("feet", SchemaArray(foot, "limbs 1..4"))}));
}

// ---- messages -----------------------------------------------------------------------------------
void BaseStateMessage(JsonText& j, const double* r, double t_s, const BaseColumns& b) {
  j.BeginObject().Field("t_s", t_s).Xyz("p_WB_m", r[b.p.x], r[b.p.y], r[b.p.z]);
  j.Key("rpy_rad").BeginObject().Field("roll", r[b.rpy.x]).Field("pitch", r[b.rpy.y]).Field("yaw", r[b.rpy.z]).EndObject();
  Quaternion(j, "q_WB", QuatFromRpy(r[b.rpy.x], r[b.rpy.y], r[b.rpy.z]));
  j.Xyz("v_W_mps", r[b.v.x], r[b.v.y], r[b.v.z]);
  if (b.has_w) j.Xyz("w_B_radps", r[b.w.x], r[b.w.y], r[b.w.z]);
  j.EndObject();
}

void Vec3Json(JsonText& j, const char* key, const Vec3& v) { j.Xyz(key, v.x(), v.y(), v.z()); }

void PathJson(JsonText& j, const char* key, const std::vector<PlanPathPoint>& path) {
  j.Key(key).BeginArray();
  for (const PlanPathPoint& p : path) {
    j.BeginObject().Field("t_s", p.t_s).Field("x", p.p_W_m.x()).Field("y", p.p_W_m.y()).Field("z", p.p_W_m.z()).EndObject();
  }
  j.EndArray();
}

// An entity of a SceneUpdate with every primitive list present (empty unless filled by
// `fill`, which writes the primitive lists it uses after "metadata").
void SceneEntity(JsonText& j, std::uint64_t ns, const char* id,
                 const std::vector<std::pair<std::string, std::string>>& metadata,
                 const std::function<void(JsonText&)>& cubes, const std::function<void(JsonText&)>& spheres,
                 const std::function<void(JsonText&)>& lines) {
  j.BeginObject();
  Timestamp(j, "timestamp", ns);
  j.FieldString("frame_id", "world").FieldString("id", id);
  j.Key("lifetime").BeginObject().FieldInt("sec", 0).FieldInt("nsec", 0).EndObject();
  j.FieldBool("frame_locked", false);
  j.Key("metadata").BeginArray();
  for (const auto& [k, v] : metadata) j.BeginObject().FieldString("key", k).FieldString("value", v).EndObject();
  j.EndArray();
  j.Key("arrows").BeginArray().EndArray();
  j.Key("cubes").BeginArray();
  if (cubes) cubes(j);
  j.EndArray();
  j.Key("spheres").BeginArray();
  if (spheres) spheres(j);
  j.EndArray();
  j.Key("cylinders").BeginArray().EndArray();
  j.Key("lines").BeginArray();
  if (lines) lines(j);
  j.EndArray();
  j.Key("triangles").BeginArray().EndArray();
  j.Key("texts").BeginArray().EndArray();
  j.Key("models").BeginArray().EndArray();
  j.EndObject();
}

void SceneUpdate(JsonText& j, const std::function<void(JsonText&)>& entities) {
  j.BeginObject().Key("deletions").BeginArray().EndArray().Key("entities").BeginArray();
  entities(j);
  j.EndArray().EndObject();
}

void Sphere(JsonText& j, const Vec3& p, double diameter_m, double r, double g, double b) {
  j.BeginObject();
  Pose(j, p, Quat::Identity());
  j.Xyz("size", diameter_m, diameter_m, diameter_m);
  Color(j, "color", r, g, b, 1.0);
  j.EndObject();
}

void LineStrip(JsonText& j, const std::vector<PlanPathPoint>& path, double thickness_m, double r, double g, double b) {
  j.BeginObject().FieldInt("type", 0);
  Pose(j, Vec3::Zero(), Quat::Identity());
  j.Field("thickness", thickness_m).FieldBool("scale_invariant", false).Key("points").BeginArray();
  for (const PlanPathPoint& p : path) {
    j.BeginObject().Field("x", p.p_W_m.x()).Field("y", p.p_W_m.y()).Field("z", p.p_W_m.z()).EndObject();
  }
  j.EndArray();
  Color(j, "color", r, g, b, 1.0);
  j.Key("colors").BeginArray().EndArray().Key("indices").BeginArray().EndArray().EndObject();
}

// Something logged once at a time of its own (plans, events), written in time order between
// the rows.
struct TimedMessage {
  std::uint64_t ns;
  std::uint16_t channel;
  std::string data;
};

}  // namespace

bool WriteRunMcap(const Simulation& sim, const std::vector<PlanRecordW>& plans, const std::string& path,
                  std::string* error, const record::McapWriterOptions& options) {
  const LogBuffer& log = sim.log();
  const RobotModel& model = sim.params();
  const Scenario& scenario = sim.scenario();
  record::McapWriter w(options);
  if (!w.Open(path, error)) return false;

  const record::KeyValues meta = {{"scenario", scenario.name}, {"robot", model.name}};
  const std::uint16_t s_base = w.AddSchema("alphred.BaseState", "jsonschema", BaseStateSchema());
  const std::uint16_t s_cmd = w.AddSchema("alphred.VelocityCommand", "jsonschema", VelocityCommandSchema());
  const std::uint16_t s_jstate = w.AddSchema(
      "alphred.JointStates", "jsonschema",
      JointsSchema("alphred.JointStates", "measured joints (encoders) and applied torques", "q_rad", "qd_radps",
                   "tau_nm", "measured"));
  const std::uint16_t s_jcmd = w.AddSchema(
      "alphred.JointCommands", "jsonschema",
      JointsSchema("alphred.JointCommands", "the controller's joint commands", "q_des_rad", "qd_des_radps",
                   "tau_ff_nm", "commanded"));
  const std::uint16_t s_contacts = w.AddSchema("alphred.Contacts", "jsonschema", ContactsSchema());
  const std::uint16_t s_solver = w.AddSchema("alphred.SolverStats", "jsonschema", SolverStatsSchema());
  const std::uint16_t s_event = w.AddSchema("alphred.Event", "jsonschema", EventSchema());
  const std::uint16_t s_tf = w.AddSchema(record::kFrameTransformsSchemaName, "jsonschema", record::FrameTransformsSchema());
  const std::uint16_t s_scene = w.AddSchema(record::kSceneUpdateSchemaName, "jsonschema", record::SceneUpdateSchema());

  const std::uint16_t c_true = w.AddChannel(s_base, "/base/true", "json", meta);
  const std::uint16_t c_est = w.AddChannel(s_base, "/base/estimated", "json", meta);
  const std::uint16_t c_ref = w.AddChannel(s_base, "/base/reference", "json", meta);
  const std::uint16_t c_cmd = w.AddChannel(s_cmd, "/command/velocity", "json", meta);
  const std::uint16_t c_jstate = w.AddChannel(s_jstate, "/joints/state", "json", meta);
  const std::uint16_t c_jcmd = w.AddChannel(s_jcmd, "/joints/command", "json", meta);
  const std::uint16_t c_contacts = w.AddChannel(s_contacts, "/contacts", "json", meta);
  const std::uint16_t c_solver = w.AddChannel(s_solver, "/solver/stats", "json", meta);
  const std::uint16_t c_event = w.AddChannel(s_event, "/events", "json", meta);
  const std::uint16_t c_tf = w.AddChannel(s_tf, "/tf", "json", meta);
  const std::uint16_t c_terrain = w.AddChannel(s_scene, "/scene/terrain", "json", meta);
  std::uint16_t c_plan = 0, c_footholds = 0, c_scene_plan = 0, c_scene_footholds = 0;
  if (!plans.empty()) {
    const std::uint16_t s_plan = w.AddSchema("alphred.Plan", "jsonschema", PlanSchema());
    const std::uint16_t s_footholds = w.AddSchema("alphred.Footholds", "jsonschema", FootholdsSchema());
    c_plan = w.AddChannel(s_plan, "/plan", "json", meta);
    c_footholds = w.AddChannel(s_footholds, "/plan/footholds", "json", meta);
    c_scene_plan = w.AddChannel(s_scene, "/scene/plan", "json", meta);
    c_scene_footholds = w.AddChannel(s_scene, "/scene/footholds", "json", meta);
  }

  JsonText j;
  // The terrain: the boxes the simulator built (sim/arena.h), once at t = 0.
  {
    const std::vector<sim::TerrainBox> boxes = sim::ExpandTerrain(scenario.terrain);
    SceneUpdate(j, [&](JsonText& e) {
      SceneEntity(e, 0, "terrain", {{"items", std::to_string(scenario.terrain.size())}},
                  [&](JsonText& c) {
                    for (const sim::TerrainBox& b : boxes) {
                      c.BeginObject();
                      Pose(c, Vec3(b.pos_W_m[0], b.pos_W_m[1], b.pos_W_m[2]),
                           Quat(Eigen::AngleAxisd(b.pitch_rad, Vec3::UnitY())));
                      c.Xyz("size", 2 * b.half_size_m[0], 2 * b.half_size_m[1], 2 * b.half_size_m[2]);
                      Color(c, "color", 0.76, 0.70, 0.50, 1.0);
                      c.EndObject();
                    }
                  },
                  nullptr, nullptr);
    });
    w.WriteMessage(c_terrain, 0, j.str());
  }

  // Plans and events, sorted by time and written between the rows.
  std::vector<TimedMessage> timed;
  long long plans_not_used = 0;
  for (const PlanRecordW& p : plans) {
    const std::uint64_t ns = Nanoseconds(p.t_ready_s);
    j.clear();
    j.BeginObject().FieldInt("index", p.index).FieldString("status", p.status).FieldBool("used", p.used);
    j.Field("t_request_s", p.t_request_s).Field("t_ready_s", p.t_ready_s).Field("t_start_s", p.t_start_s);
    j.Field("solve_ms", p.solve_ms).FieldInt("iterations", p.iterations);
    Vec3Json(j, "origin_W_m", p.origin_W_m);
    j.Field("yaw_W_rad", p.yaw_W_rad).Field("duration_s", p.duration_s);
    PathJson(j, "com_W_m", p.com_W);
    PathJson(j, "cop_W_m", p.cop_W);
    j.EndObject();
    timed.push_back({ns, c_plan, j.str()});

    j.clear();
    j.BeginObject().FieldInt("index", p.index).Field("t_start_s", p.t_start_s).Key("feet").BeginArray();
    for (int i = 0; i < kNumLimbs; ++i) {
      const PlanFootW& f = p.feet[i];
      j.BeginObject().FieldInt("limb", i + 1);
      Vec3Json(j, "p0_W_m", f.p0_W_m);
      j.Key("steps").BeginArray();
      for (const PlanStepW& s : f.steps) {
        j.BeginObject().Field("liftoff_s", s.liftoff_s).Field("touchdown_s", s.touchdown_s);
        Vec3Json(j, "nominal_W_m", s.nominal_W_m);
        Vec3Json(j, "adjusted_W_m", s.adjusted_W_m);
        Vec3Json(j, "optimized_W_m", s.optimized_W_m);
        j.Field("alpha", s.alpha).EndObject();
      }
      j.EndArray().EndObject();
    }
    j.EndArray().EndObject();
    timed.push_back({ns, c_footholds, j.str()});

    const std::vector<std::pair<std::string, std::string>> plan_meta = {
        {"index", std::to_string(p.index)}, {"status", p.status}, {"used", p.used ? "true" : "false"}};
    j.clear();
    SceneUpdate(j, [&](JsonText& e) {
      SceneEntity(e, ns, "plan", plan_meta, nullptr, nullptr, [&](JsonText& l) {
        LineStrip(l, p.com_W, 0.01, 0.10, 0.20, 0.60);   // CoM: dark blue
        LineStrip(l, p.cop_W, 0.006, 0.95, 0.55, 0.10);  // CoP: orange
      });
    });
    timed.push_back({ns, c_scene_plan, j.str()});

    j.clear();
    SceneUpdate(j, [&](JsonText& e) {
      SceneEntity(e, ns, "footholds", plan_meta, nullptr, [&](JsonText& s) {
        for (const PlanFootW& f : p.feet) {
          Sphere(s, f.p0_W_m, 0.03, 0.0, 0.0, 0.0);                                 // start: black
          for (const PlanStepW& st : f.steps) {
            Sphere(s, st.nominal_W_m, 0.035, 0.15, 0.35, 0.90);                     // nominal: blue
            Sphere(s, st.adjusted_W_m, 0.03, 0.10, 0.70, 0.20);                     // adjusted: green
            Sphere(s, st.optimized_W_m, 0.025, 0.85, 0.10, 0.10);                   // optimized: red
          }
        }
      }, nullptr);
    });
    timed.push_back({ns, c_scene_footholds, j.str()});

    if (!p.used) {
      j.clear();
      j.BeginObject().Field("t_s", p.t_ready_s).FieldString("kind", "plan_not_used");
      j.FieldString("detail", "plan " + std::to_string(p.index) + ": " + p.status);
      j.FieldInt("count", ++plans_not_used).EndObject();
      timed.push_back({ns, c_event, j.str()});
    }
  }
  const RunMetrics metrics = sim.metrics();
  if (metrics.fell) {
    j.clear();
    j.BeginObject().Field("t_s", metrics.fall_time_s).FieldString("kind", "fall");
    j.FieldString("detail", metrics.fall_reason).FieldInt("count", 1).EndObject();
    timed.push_back({Nanoseconds(metrics.fall_time_s), c_event, j.str()});
  }

  // Events found in the rows: a counter that went up.
  const Columns col(log);
  const int t_col = col("t_s");
  const int fail_col = col("solver_failures"), reject_col = col("rejected_commands");
  {
    double prev_fail = 0, prev_reject = 0;
    for (std::size_t r = 0; r < log.rows(); ++r) {
      const double* row = log.Row(r);
      const double t = row[t_col];
      const double f = row[fail_col], rej = row[reject_col];
      if (f > prev_fail) {
        j.clear();
        j.BeginObject().Field("t_s", t).FieldString("kind", "solver_failure");
        j.FieldString("detail", std::string(sim.controller_name()) + ": solver failed");
        j.FieldInt("count", static_cast<long long>(f)).EndObject();
        timed.push_back({Nanoseconds(t), c_event, j.str()});
      }
      if (rej > prev_reject) {
        j.clear();
        j.BeginObject().Field("t_s", t).FieldString("kind", "rejected_command");
        j.FieldString("detail", "non-finite command replaced by damping");
        j.FieldInt("count", static_cast<long long>(rej)).EndObject();
        timed.push_back({Nanoseconds(t), c_event, j.str()});
      }
      prev_fail = f;
      prev_reject = rej;
    }
  }
  std::stable_sort(timed.begin(), timed.end(), [](const TimedMessage& a, const TimedMessage& b) { return a.ns < b.ns; });

  const BaseColumns truth = Base(col, "", true), ref = Base(col, "des_", true), est = Base(col, "est_", false);
  const Xyz cmd = {col("cmd_vx_mps"), col("cmd_vy_mps"), col("cmd_yaw_rate_radps")};
  struct JointColumns {
    std::string name;
    int q, qd, tau, q_des, qd_des, tau_cmd;
  };
  std::vector<JointColumns> joints;
  for (int i = 1; i <= kNumLimbs; ++i) {
    for (const char* jn : kJointNames) {
      const std::string n = "limb" + std::to_string(i) + "_" + jn;
      joints.push_back({n, col("q_" + n), col("qd_" + n), col("tau_" + n), col("q_des_" + n), col("qd_des_" + n),
                        col("tau_cmd_" + n)});
    }
  }
  struct ContactColumns {
    int desired, sw, p, state;
    Xyz f, foot;
  };
  std::vector<ContactColumns> contacts;
  for (int i = 1; i <= kNumLimbs; ++i) {
    const std::string l = "limb" + std::to_string(i);
    contacts.push_back({col("contact_des_" + l), col("contact_" + l), col("contact_p_" + l), col("limb_state_" + l),
                        {col("fx_" + l + "_n"), col("fy_" + l + "_n"), col("fz_" + l + "_n")},
                        {col("foot_x_" + l + "_m"), col("foot_y_" + l + "_m"), col("foot_z_" + l + "_m")}});
  }
  const LinkLengths& len = model.link_lengths;

  std::size_t next_timed = 0;
  auto flush_timed = [&](std::uint64_t up_to_ns) {
    for (; next_timed < timed.size() && timed[next_timed].ns <= up_to_ns; ++next_timed) {
      w.WriteMessage(timed[next_timed].channel, timed[next_timed].ns, timed[next_timed].data);
    }
  };
  for (std::size_t row = 0; row < log.rows(); ++row) {
    const double* r = log.Row(row);   // valid until the next read of the log: none below
    const double t = r[t_col];
    const std::uint64_t ns = Nanoseconds(t);
    flush_timed(ns);

    j.clear();
    BaseStateMessage(j, r, t, truth);
    w.WriteMessage(c_true, ns, j.str());
    j.clear();
    BaseStateMessage(j, r, t, est);
    w.WriteMessage(c_est, ns, j.str());
    j.clear();
    BaseStateMessage(j, r, t, ref);
    w.WriteMessage(c_ref, ns, j.str());

    j.clear();
    j.BeginObject().Field("t_s", t).Field("vx_B_mps", r[cmd.x]).Field("vy_B_mps", r[cmd.y]);
    j.Field("yaw_rate_radps", r[cmd.z]).EndObject();
    w.WriteMessage(c_cmd, ns, j.str());

    j.clear();
    j.BeginObject().Field("t_s", t).Key("joints").BeginArray();
    for (const JointColumns& jc : joints) {
      j.BeginObject().FieldString("name", jc.name).Field("q_rad", r[jc.q]).Field("qd_radps", r[jc.qd]);
      j.Field("tau_nm", r[jc.tau]).EndObject();
    }
    j.EndArray().EndObject();
    w.WriteMessage(c_jstate, ns, j.str());

    j.clear();
    j.BeginObject().Field("t_s", t).Key("joints").BeginArray();
    for (const JointColumns& jc : joints) {
      j.BeginObject().FieldString("name", jc.name).Field("q_des_rad", r[jc.q_des]).Field("qd_des_radps", r[jc.qd_des]);
      j.Field("tau_ff_nm", r[jc.tau_cmd]).EndObject();
    }
    j.EndArray().EndObject();
    w.WriteMessage(c_jcmd, ns, j.str());

    j.clear();
    j.BeginObject().Field("t_s", t).Key("limbs").BeginArray();
    for (int i = 0; i < kNumLimbs; ++i) {
      const ContactColumns& cc = contacts[i];
      const int state = static_cast<int>(r[cc.state]);
      j.BeginObject().FieldInt("limb", i + 1).FieldBool("desired", r[cc.desired] != 0.0);
      j.FieldBool("switch", r[cc.sw] != 0.0);
      j.Field("probability", r[cc.p]).Xyz("f_W_n", r[cc.f.x], r[cc.f.y], r[cc.f.z]);
      j.Xyz("p_WF_m", r[cc.foot.x], r[cc.foot.y], r[cc.foot.z]).FieldInt("limb_state", state);
      j.FieldString("limb_state_name", state >= 0 && state <= static_cast<int>(LimbState::kEarlyLiftoff)
                                           ? ToString(static_cast<LimbState>(state)) : "unknown");
      j.EndObject();
    }
    j.EndArray().EndObject();
    w.WriteMessage(c_contacts, ns, j.str());

    j.clear();
    j.BeginObject().Field("t_s", t).FieldInt("solver_failures", static_cast<long long>(r[fail_col]));
    j.FieldInt("rejected_commands", static_cast<long long>(r[reject_col])).EndObject();
    w.WriteMessage(c_solver, ns, j.str());

    // Frames: world -> body (truth), body_estimated, body_reference; body -> each limb's
    // links from the measured joint angles (model/leg_kinematics.h):
    //   yaw_link: at h_i, rotated Rz(a_i + q1); femur: (l0, 0, 0), Ry(q2); tibia: (l1, 0, 0),
    //   Ry(q3); foot: (l2, 0, 0), so foot = h_i + Rz(a_i) (rho cos q1, rho sin q1, z).
    j.clear();
    j.BeginObject().Key("transforms").BeginArray();
    auto transform = [&](const std::string& parent, const std::string& child, const Vec3& p, const Quat& q) {
      j.BeginObject();
      Timestamp(j, "timestamp", ns);
      j.FieldString("parent_frame_id", parent).FieldString("child_frame_id", child);
      j.Xyz("translation", p.x(), p.y(), p.z());
      Quaternion(j, "rotation", q);
      j.EndObject();
    };
    auto base_frame = [&](const char* name, const BaseColumns& b) {
      transform("world", name, Vec3(r[b.p.x], r[b.p.y], r[b.p.z]), QuatFromRpy(r[b.rpy.x], r[b.rpy.y], r[b.rpy.z]));
    };
    base_frame("body", truth);
    base_frame("body_estimated", est);
    base_frame("body_reference", ref);
    for (int i = 0; i < kNumLimbs; ++i) {
      const std::string l = "limb" + std::to_string(i + 1) + "_";
      const double q1 = r[joints[3 * i].q], q2 = r[joints[3 * i + 1].q], q3 = r[joints[3 * i + 2].q];
      const LimbGeometry& g = model.limbs[i];
      transform("body", l + "yaw_link", g.hip_pos_B_m, Quat(Eigen::AngleAxisd(g.limb_angle_rad + q1, Vec3::UnitZ())));
      transform(l + "yaw_link", l + "femur", Vec3(len.yaw_to_pitch_m, 0, 0), Quat(Eigen::AngleAxisd(q2, Vec3::UnitY())));
      transform(l + "femur", l + "tibia", Vec3(len.femur_m, 0, 0), Quat(Eigen::AngleAxisd(q3, Vec3::UnitY())));
      transform(l + "tibia", l + "foot", Vec3(len.tibia_m, 0, 0), Quat::Identity());
    }
    j.EndArray().EndObject();
    w.WriteMessage(c_tf, ns, j.str());
  }
  flush_timed(~0ull);
  return w.Close(error);
}

}  // namespace alphred::app

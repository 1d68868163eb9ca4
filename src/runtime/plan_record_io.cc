#include "runtime/plan_record_io.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "core/config_error.h"
#include "core/json_writer.h"

namespace alphred {
namespace {

constexpr const char* kFormat = "alphred_plan_record_v1";
constexpr const char* kCellColumns[] = {"x_W_m", "y_W_m", "height_m", "sigma_m"};

Vec3 ToW(const PlanRecord& r, const Vec3& p_P) {
  return r.origin_W_m + Eigen::AngleAxisd(r.yaw_W_rad, Vec3::UnitZ()) * p_P;
}

// ---- writing -------------------------------------------------------------------------------
// A compact writer of our own rather than JsonWriter: the map holds up to 150 x 150 cells and
// one line per cell keeps the file a third of JsonWriter's one-number-per-line size.

void Num(std::string* out, double v) {
  if (!std::isfinite(v)) {
    *out += "null";
    return;
  }
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof(buf), v).ptr;   // shortest that reads back the same
  out->append(buf, end);
}

void NumF(std::string* out, float v) {
  if (!std::isfinite(v)) {
    *out += "null";
    return;
  }
  char buf[24];
  const auto end = std::to_chars(buf, buf + sizeof(buf), v).ptr;
  out->append(buf, end);
}

void Str(std::string* out, const std::string& s) {
  *out += '"';
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      *out += '\\';
      *out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\u%04x", c);
      *out += buf;
    } else {
      *out += c;
    }
  }
  *out += '"';
}

void Vec(std::string* out, const Vec3& v) {
  *out += '[';
  for (int i = 0; i < 3; ++i) {
    if (i) *out += ", ";
    Num(out, v[i]);
  }
  *out += ']';
}

void Path(std::string* out, const char* key, const std::vector<PlanPathPoint>& path) {
  *out += "  \"";
  *out += key;
  *out += "\": [";
  for (std::size_t i = 0; i < path.size(); ++i) {
    *out += i ? ",\n    [" : "\n    [";
    Num(out, path[i].t_s);
    for (int d = 0; d < 3; ++d) {
      *out += ", ";
      Num(out, path[i].p_W_m[d]);
    }
    *out += ']';
  }
  *out += path.empty() ? "],\n" : "\n  ],\n";
}

// ---- reading -------------------------------------------------------------------------------

std::string Describe(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "null";
}

// One JSON object of the file: fields are read by name and Finish() rejects the rest.
class Obj {
 public:
  Obj(const YAML::Node& n, const std::string& file, std::string path) : n_(n), file_(file), path_(std::move(path)) {
    if (!n_.IsMap()) Fail("", "expected an object, got " + Describe(n_));
    std::set<std::string> seen;
    for (auto it = n_.begin(); it != n_.end(); ++it) {
      const std::string key = it->first.as<std::string>();
      if (!seen.insert(key).second) Fail(key, "appears twice");
    }
  }

  [[noreturn]] void Fail(const std::string& key, const std::string& problem) const {
    throw ConfigError(file_, Key(key), problem);
  }
  std::string Key(const std::string& key) const {
    if (key.empty()) return path_;
    return path_.empty() ? key : path_ + "." + key;
  }
  const std::string& file() const { return file_; }

  YAML::Node Get(const std::string& key) {
    used_.insert(key);
    const YAML::Node v = n_[key];
    if (!v) Fail(key, "missing");
    return v;
  }
  double Number(const std::string& key) { return AsNumber(Get(key), file_, Key(key)); }
  int Int(const std::string& key) {
    const double v = Number(key);
    if (!(std::abs(v) < 1e9) || v != std::floor(v)) Fail(key, "expected an integer");
    return static_cast<int>(v);
  }
  bool Bool(const std::string& key) {
    const YAML::Node v = Get(key);
    if (v.IsScalar() && v.Tag() != "!" && (v.Scalar() == "true" || v.Scalar() == "false")) return v.Scalar() == "true";
    Fail(key, "expected true or false, got " + Describe(v));
  }
  std::string String(const std::string& key) {
    const YAML::Node v = Get(key);
    if (!v.IsScalar() || v.Tag() != "!") Fail(key, "expected a string, got " + Describe(v));
    return v.Scalar();
  }
  Vec3 Vector3(const std::string& key) {
    const std::vector<double> v = Numbers(Get(key), file_, Key(key), 3);
    return Vec3(v[0], v[1], v[2]);
  }
  YAML::Node List(const std::string& key) {
    const YAML::Node v = Get(key);
    if (!v.IsSequence()) Fail(key, "expected a list, got " + Describe(v));
    return v;
  }
  void Finish() const {
    for (auto it = n_.begin(); it != n_.end(); ++it) {
      const std::string key = it->first.as<std::string>();
      if (used_.count(key) == 0) Fail(key, "unknown field");
    }
  }

  // null is how the writer spells a non-finite number.
  static double AsNumber(const YAML::Node& v, const std::string& file, const std::string& path) {
    if (v.IsNull() || (v.IsScalar() && v.Scalar() == "null")) return std::numeric_limits<double>::quiet_NaN();
    if (!v.IsScalar()) throw ConfigError(file, path, "expected a number, got " + Describe(v));
    // yaml-cpp would read quoted "1" as a number too; a JSON string is not one.
    if (v.Tag() == "!") throw ConfigError(file, path, "expected a number, got a string");
    try {
      return v.as<double>();
    } catch (const YAML::Exception&) {
      throw ConfigError(file, path, "expected a number, got " + Describe(v));
    }
  }
  static std::vector<double> Numbers(const YAML::Node& v, const std::string& file, const std::string& path,
                                     std::size_t length) {
    if (!v.IsSequence() || v.size() != length) {
      throw ConfigError(file, path, "expected a list of " + std::to_string(length) + " numbers, got " +
                                        (v.IsSequence() ? std::to_string(v.size()) + " entries" : Describe(v)));
    }
    std::vector<double> out(length);
    for (std::size_t i = 0; i < length; ++i) out[i] = AsNumber(v[i], file, path + "[" + std::to_string(i) + "]");
    return out;
  }

 private:
  YAML::Node n_;
  const std::string& file_;
  std::string path_;
  std::set<std::string> used_;
};

std::vector<PlanPathPoint> ReadPath(Obj& o, const std::string& key) {
  const YAML::Node list = o.List(key);
  std::vector<PlanPathPoint> out(list.size());
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::vector<double> v = Obj::Numbers(list[i], o.file(), o.Key(key) + "[" + std::to_string(i) + "]", 4);
    out[i].t_s = v[0];
    out[i].p_W_m = Vec3(v[1], v[2], v[3]);
  }
  return out;
}

}  // namespace

PlanRecordW ToWorld(const PlanRecord& r) {
  PlanRecordW w;
  w.index = r.index;
  w.t_request_s = r.t_request_s;
  w.t_ready_s = r.t_ready_s;
  w.t_start_s = r.t_start_s;
  w.solve_ms = r.solve_ms;
  w.iterations = r.iterations;
  w.used = r.used;
  w.status = r.status != nullptr ? r.status : "";
  w.origin_W_m = r.origin_W_m;
  w.yaw_W_rad = r.yaw_W_rad;
  w.duration_s = r.plan.duration_s;
  if (r.plan.num_segments > 0) {
    // Sample times i dt, and T itself unless the grid already ends there.
    const int n = static_cast<int>(std::floor(r.plan.duration_s / kPlanPathStep_s + 1e-9));
    std::vector<double> times;
    for (int i = 0; i <= n; ++i) times.push_back(i * kPlanPathStep_s);
    if (r.plan.duration_s - n * kPlanPathStep_s > 1e-9) times.push_back(r.plan.duration_s);
    for (const double t : times) {
      const plan::PlanSample s = r.plan.Sample(t);
      w.com_W.push_back({t, ToW(r, s.p_PC_m)});
      w.cop_W.push_back({t, ToW(r, s.p_P_cop_m)});
    }
  }
  for (int j = 0; j < kNumLimbs; ++j) {
    const plan::FootSchedule& foot = r.plan.feet[j];
    PlanFootW& out = w.feet[j];
    out.p0_W_m = ToW(r, foot.p0_P_m);
    const int steps = std::min(foot.num_steps, 2);
    for (int i = 0; i < steps; ++i) {
      PlanStepW s;
      s.liftoff_s = foot.steps[i].liftoff_s;
      s.touchdown_s = foot.steps[i].touchdown_s;
      s.nominal_W_m = r.nominal_W_m[j][i];
      s.adjusted_W_m = r.adjusted_W_m[j][i];
      s.optimized_W_m = ToW(r, foot.steps[i].p_P_m);
      s.alpha = r.alpha[j][i];
      out.steps.push_back(s);
    }
  }
  w.map = r.map;
  return w;
}

std::string PlanFileName(int index) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "plan_%03d.json", index);
  return buf;
}

void RemovePlanFiles(const std::string& dir, const std::string& extension) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  std::vector<fs::path> stale;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file(ec) && name.rfind("plan_", 0) == 0 && e.path().extension() == extension) stale.push_back(e.path());
  }
  for (const fs::path& f : stale) fs::remove(f, ec);
  if (fs::is_empty(dir, ec)) fs::remove(dir, ec);
}

std::string PlanRecordJson(const PlanRecordW& p) {
  std::string o;
  o.reserve(1024 + 48 * p.map.size() + 100 * (p.com_W.size() + p.cop_W.size()));
  o += "{\n  \"format\": ";
  Str(&o, kFormat);
  o += ",\n  \"index\": " + std::to_string(p.index);
  o += ",\n  \"status\": ";
  Str(&o, p.status);
  o += ",\n  \"used\": ";
  o += p.used ? "true" : "false";
  const std::pair<const char*, double> times[] = {
      {"t_request_s", p.t_request_s}, {"t_ready_s", p.t_ready_s}, {"t_start_s", p.t_start_s}, {"solve_ms", p.solve_ms}};
  for (const auto& [key, value] : times) {
    o += ",\n  \"";
    o += key;
    o += "\": ";
    Num(&o, value);
  }
  o += ",\n  \"iterations\": " + std::to_string(p.iterations);
  o += ",\n  \"frame\": {\"origin_W_m\": ";
  Vec(&o, p.origin_W_m);
  o += ", \"yaw_W_rad\": ";
  Num(&o, p.yaw_W_rad);
  o += "},\n  \"duration_s\": ";
  Num(&o, p.duration_s);
  o += ",\n  \"path_step_s\": ";
  Num(&o, kPlanPathStep_s);
  o += ",\n";
  Path(&o, "com_W_m", p.com_W);
  Path(&o, "cop_W_m", p.cop_W);
  o += "  \"feet\": [";
  for (int j = 0; j < kNumLimbs; ++j) {
    const PlanFootW& f = p.feet[j];
    o += j ? ",\n    {\"limb\": " : "\n    {\"limb\": ";
    o += std::to_string(j + 1);
    o += ", \"p0_W_m\": ";
    Vec(&o, f.p0_W_m);
    o += ", \"steps\": [";
    for (std::size_t i = 0; i < f.steps.size(); ++i) {
      const PlanStepW& s = f.steps[i];
      o += i ? ",\n      {" : "\n      {";
      o += "\"liftoff_s\": ";
      Num(&o, s.liftoff_s);
      o += ", \"touchdown_s\": ";
      Num(&o, s.touchdown_s);
      o += ", \"alpha\": ";
      Num(&o, s.alpha);
      o += ",\n       \"nominal_W_m\": ";
      Vec(&o, s.nominal_W_m);
      o += ", \"adjusted_W_m\": ";
      Vec(&o, s.adjusted_W_m);
      o += ", \"optimized_W_m\": ";
      Vec(&o, s.optimized_W_m);
      o += '}';
    }
    o += f.steps.empty() ? "]}" : "\n    ]}";
  }
  o += "\n  ],\n  \"map\": {\"columns\": [";
  for (int c = 0; c < 4; ++c) {
    if (c) o += ", ";
    Str(&o, kCellColumns[c]);
  }
  o += "], \"cells\": [";
  for (std::size_t i = 0; i < p.map.size(); ++i) {
    const PlanMapCell& c = p.map[i];
    o += i ? ",\n    [" : "\n    [";
    NumF(&o, c.x_W_m);
    o += ", ";
    NumF(&o, c.y_W_m);
    o += ", ";
    NumF(&o, c.height_m);
    o += ", ";
    NumF(&o, c.sigma_m);
    o += ']';
  }
  o += p.map.empty() ? "]}\n}\n" : "\n  ]}\n}\n";
  return o;
}

bool WritePlanRecordJson(const std::string& path, const PlanRecordW& plan) {
  return WriteFileAtomic(path, PlanRecordJson(plan));
}

std::vector<PlanRecordW> WritePlanRecords(const std::vector<PlanRecord>& records, const std::string& plans_dir,
                                          std::string* error) {
  std::vector<PlanRecordW> out;
  RemovePlanFiles(plans_dir, ".json");
  if (records.empty()) return out;
  std::error_code ec;
  std::filesystem::create_directories(plans_dir, ec);
  for (const PlanRecord& r : records) {
    out.push_back(ToWorld(r));
    const std::string path = (std::filesystem::path(plans_dir) / PlanFileName(r.index)).string();
    if (!WritePlanRecordJson(path, out.back())) *error = "cannot write " + path;
  }
  return out;
}

PlanRecordW ReadPlanRecordJson(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "", "cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(buffer.str());
  } catch (const YAML::Exception& e) {
    throw ConfigError(path, "", "not valid JSON (line " + std::to_string(e.mark.line + 1) + "): " + e.msg);
  }
  Obj top(root, path, "");
  const std::string format = top.String("format");
  if (format != kFormat) top.Fail("format", "expected '" + std::string(kFormat) + "', got '" + format + "'");
  PlanRecordW p;
  p.index = top.Int("index");
  p.status = top.String("status");
  p.used = top.Bool("used");
  p.t_request_s = top.Number("t_request_s");
  p.t_ready_s = top.Number("t_ready_s");
  p.t_start_s = top.Number("t_start_s");
  p.solve_ms = top.Number("solve_ms");
  p.iterations = top.Int("iterations");
  {
    Obj frame(top.Get("frame"), path, "frame");
    p.origin_W_m = frame.Vector3("origin_W_m");
    p.yaw_W_rad = frame.Number("yaw_W_rad");
    frame.Finish();
  }
  p.duration_s = top.Number("duration_s");
  const double step = top.Number("path_step_s");
  if (step != kPlanPathStep_s) top.Fail("path_step_s", "expected " + std::to_string(kPlanPathStep_s));
  p.com_W = ReadPath(top, "com_W_m");
  p.cop_W = ReadPath(top, "cop_W_m");
  if (p.cop_W.size() != p.com_W.size()) top.Fail("cop_W_m", "has a different length from com_W_m");
  const YAML::Node feet = top.List("feet");
  if (feet.size() != kNumLimbs) top.Fail("feet", "expected " + std::to_string(kNumLimbs) + " feet, got " + std::to_string(feet.size()));
  for (int j = 0; j < kNumLimbs; ++j) {
    Obj foot(feet[j], path, "feet[" + std::to_string(j) + "]");
    if (foot.Int("limb") != j + 1) foot.Fail("limb", "expected " + std::to_string(j + 1) + " (feet in limb order)");
    p.feet[j].p0_W_m = foot.Vector3("p0_W_m");
    const YAML::Node steps = foot.List("steps");
    if (steps.size() > 2) foot.Fail("steps", "at most 2 steps per foot, got " + std::to_string(steps.size()));
    for (std::size_t i = 0; i < steps.size(); ++i) {
      Obj st(steps[i], path, foot.Key("steps") + "[" + std::to_string(i) + "]");
      PlanStepW s;
      s.liftoff_s = st.Number("liftoff_s");
      s.touchdown_s = st.Number("touchdown_s");
      s.alpha = st.Number("alpha");
      if (!(s.alpha >= 0.0 && s.alpha <= 1.0)) st.Fail("alpha", "expected a number in [0, 1]");
      s.nominal_W_m = st.Vector3("nominal_W_m");
      s.adjusted_W_m = st.Vector3("adjusted_W_m");
      s.optimized_W_m = st.Vector3("optimized_W_m");
      st.Finish();
      p.feet[j].steps.push_back(s);
    }
    foot.Finish();
  }
  {
    Obj map(top.Get("map"), path, "map");
    const YAML::Node columns = map.List("columns");
    bool ok = columns.size() == 4;
    for (std::size_t c = 0; ok && c < 4; ++c) ok = columns[c].IsScalar() && columns[c].Scalar() == kCellColumns[c];
    if (!ok) map.Fail("columns", "expected [\"x_W_m\", \"y_W_m\", \"height_m\", \"sigma_m\"]");
    const YAML::Node cells = map.List("cells");
    p.map.resize(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::vector<double> v = Obj::Numbers(cells[i], path, map.Key("cells") + "[" + std::to_string(i) + "]", 4);
      p.map[i] = {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]), static_cast<float>(v[3])};
    }
    map.Finish();
  }
  top.Finish();
  return p;
}

}  // namespace alphred

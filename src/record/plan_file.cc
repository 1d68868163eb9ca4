#include "record/plan_file.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/config_error.h"
#include "core/json.h"

namespace alphred {
namespace {

constexpr const char* kFormat = "alphred_plan_record_v1";
constexpr const char* kCellColumns[] = {"x_W_m", "y_W_m", "height_m", "sigma_m"};

// ---- writing -------------------------------------------------------------------------------

Json Vec(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json Path(const std::vector<PlanPathPoint>& path) {
  Json rows = Json::array();
  for (const PlanPathPoint& p : path) rows.push_back({p.t_s, p.p_W_m.x(), p.p_W_m.y(), p.p_W_m.z()});
  return rows;
}

// The map's cells are floats: the shortest decimal that reads back as the same float, as a
// double, so that the file says 0.1 and not the float's binary value 0.10000000149011612.
double ShortestDecimal(float v) {
  if (!std::isfinite(v)) return v;   // written as null
  char buf[24];
  const auto end = std::to_chars(buf, buf + sizeof(buf), v).ptr;
  double d = 0.0;
  std::from_chars(buf, end, d);
  return d;
}

// ---- reading -------------------------------------------------------------------------------

std::vector<PlanPathPoint> ReadPath(JsonObjectReader& o, const std::string& key) {
  const Json& list = o.Array(key);
  std::vector<PlanPathPoint> out(list.size());
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::vector<double> v = JsonNumbers(list[i], o.file(), o.Path(key) + "[" + std::to_string(i) + "]", 4);
    out[i].t_s = v[0];
    out[i].p_W_m = Vec3(v[1], v[2], v[3]);
  }
  return out;
}

Vec3 ReadVec3(JsonObjectReader& o, const std::string& key) {
  const std::vector<double> v = o.Numbers(key, 3);
  return Vec3(v[0], v[1], v[2]);
}

}  // namespace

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
  Json j;
  j["format"] = kFormat;
  j["index"] = p.index;
  j["status"] = p.status;
  j["used"] = p.used;
  j["t_request_s"] = p.t_request_s;
  j["t_ready_s"] = p.t_ready_s;
  j["t_start_s"] = p.t_start_s;
  j["solve_ms"] = p.solve_ms;
  j["iterations"] = p.iterations;
  j["frame"] = {{"origin_W_m", Vec(p.origin_W_m)}, {"yaw_W_rad", p.yaw_W_rad}};
  j["duration_s"] = p.duration_s;
  j["path_step_s"] = kPlanPathStep_s;
  j["com_W_m"] = Path(p.com_W);
  j["cop_W_m"] = Path(p.cop_W);
  Json& feet = j["feet"] = Json::array();
  for (int limb = 0; limb < kNumLimbs; ++limb) {
    const PlanFootW& f = p.feet[limb];
    Json steps = Json::array();
    for (const PlanStepW& s : f.steps) {
      steps.push_back({{"liftoff_s", s.liftoff_s}, {"touchdown_s", s.touchdown_s}, {"alpha", s.alpha},
                       {"nominal_W_m", Vec(s.nominal_W_m)}, {"adjusted_W_m", Vec(s.adjusted_W_m)},
                       {"optimized_W_m", Vec(s.optimized_W_m)}});
    }
    feet.push_back({{"limb", limb + 1}, {"p0_W_m", Vec(f.p0_W_m)}, {"steps", std::move(steps)}});
  }
  Json cells = Json::array();
  for (const PlanMapCell& c : p.map) {
    cells.push_back({ShortestDecimal(c.x_W_m), ShortestDecimal(c.y_W_m), ShortestDecimal(c.height_m),
                     ShortestDecimal(c.sigma_m)});
  }
  j["map"] = {{"columns", kCellColumns}, {"cells", std::move(cells)}};
  // Compact: the map holds up to 150 x 150 cells (`jq .` or `python3 -m json.tool` indent it).
  return j.dump() + "\n";
}

bool WritePlanRecordJson(const std::string& path, const PlanRecordW& plan) {
  return WriteFileAtomic(path, PlanRecordJson(plan));
}

PlanRecordW ReadPlanRecordJson(const std::string& path) {
  const Json root = ReadJsonFile(path);
  JsonObjectReader top(root, path, "");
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
    JsonObjectReader frame(top.Get("frame"), path, "frame");
    p.origin_W_m = ReadVec3(frame, "origin_W_m");
    p.yaw_W_rad = frame.Number("yaw_W_rad");
    frame.Finish();
  }
  p.duration_s = top.Number("duration_s");
  const double step = top.Number("path_step_s");
  if (step != kPlanPathStep_s) top.Fail("path_step_s", "expected " + std::to_string(kPlanPathStep_s));
  p.com_W = ReadPath(top, "com_W_m");
  p.cop_W = ReadPath(top, "cop_W_m");
  if (p.cop_W.size() != p.com_W.size()) top.Fail("cop_W_m", "has a different length from com_W_m");
  const Json& feet = top.Array("feet");
  if (feet.size() != kNumLimbs) top.Fail("feet", "expected " + std::to_string(kNumLimbs) + " feet, got " + std::to_string(feet.size()));
  for (int j = 0; j < kNumLimbs; ++j) {
    JsonObjectReader foot(feet[j], path, "feet[" + std::to_string(j) + "]");
    if (foot.Int("limb") != j + 1) foot.Fail("limb", "expected " + std::to_string(j + 1) + " (feet in limb order)");
    p.feet[j].p0_W_m = ReadVec3(foot, "p0_W_m");
    const Json& steps = foot.Array("steps");
    if (steps.size() > 2) foot.Fail("steps", "at most 2 steps per foot, got " + std::to_string(steps.size()));
    for (std::size_t i = 0; i < steps.size(); ++i) {
      JsonObjectReader st(steps[i], path, foot.Path("steps") + "[" + std::to_string(i) + "]");
      PlanStepW s;
      s.liftoff_s = st.Number("liftoff_s");
      s.touchdown_s = st.Number("touchdown_s");
      s.alpha = st.Number("alpha");
      if (!(s.alpha >= 0.0 && s.alpha <= 1.0)) st.Fail("alpha", "expected a number in [0, 1]");
      s.nominal_W_m = ReadVec3(st, "nominal_W_m");
      s.adjusted_W_m = ReadVec3(st, "adjusted_W_m");
      s.optimized_W_m = ReadVec3(st, "optimized_W_m");
      st.Finish();
      p.feet[j].steps.push_back(s);
    }
    foot.Finish();
  }
  {
    JsonObjectReader map(top.Get("map"), path, "map");
    if (map.Get("columns") != Json(kCellColumns)) map.Fail("columns", "expected [\"x_W_m\", \"y_W_m\", \"height_m\", \"sigma_m\"]");
    const Json& cells = map.Array("cells");
    p.map.resize(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::vector<double> v = JsonNumbers(cells[i], path, map.Path("cells") + "[" + std::to_string(i) + "]", 4);
      p.map[i] = {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]), static_cast<float>(v[3])};
    }
    map.Finish();
  }
  top.Finish();
  return p;
}

}  // namespace alphred

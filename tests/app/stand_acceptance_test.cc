// Issue 2 acceptance for the default scenario, scenarios/stand.yaml: the robot stands up
// from lying and does not fall; from 3 s to the end the base is within 2 cm of the omni
// stance's nominal height (robots/alphred2/robot.yaml) and roll and pitch within 0.02 rad.
// Checked twice: through `alphred run` (exit status, log.csv, summary.json against DESIGN.md)
// and in process on MuJoCo's own state at every tick.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <mujoco/mujoco.h>

#include "app_test_util.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace alphred::app_test {
namespace {

double NominalOmniHeightM() {
  const YAML::Node robot = YAML::LoadFile(kSource + "/robots/alphred2/robot.yaml");
  return robot["modes"]["omni"]["base_height_m"].as<double>();
}

// Checks that `key` is in `obj` with the given type; returns it or nullptr.
const Json* Member(const Json& obj, const std::string& key, Json::Type type, const std::string& where) {
  const Json* v = obj.Find(key);
  EXPECT_NE(v, nullptr) << where << " has no key '" << key << "'";
  if (!v) return nullptr;
  EXPECT_EQ(static_cast<int>(v->type), static_cast<int>(type)) << where << "." << key << " has the wrong type";
  return v->type == type ? v : nullptr;
}

const Json* Number(const Json& obj, const std::string& key, const std::string& where = "summary") {
  return Member(obj, key, Json::Type::kNumber, where);
}

class StandCli : public ScratchTest {};

TEST_F(StandCli, StandsUpAndHoldsTheOmniStance) {
  const double nominal = NominalOmniHeightM();
  const fs::path out = dir_ / "out";
  const RunResult r = RunAlphred({"run", kStandScenario, "--out", out.string(), "--quiet"}, cwd(), io());
  ASSERT_EQ(r.exit_status, 0) << Describe(r);
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  ASSERT_TRUE(fs::exists(out / "log.csv"));
  ASSERT_TRUE(fs::exists(out / "timing.csv"));

  const Csv log = ReadCsv(out / "log.csv");
  const std::size_t t = log.Col("t_s"), z = log.Col("base_z_m"), roll = log.Col("roll_rad"),
                    pitch = log.Col("pitch_rad");
  ASSERT_GT(log.rows.size(), 100u);
  EXPECT_NEAR(log.rows.front()[t], 0.0, tol::kSimTimeS);
  double last_t = -1.0, log_min_z = 1e9, log_max_roll = 0.0, log_max_pitch = 0.0;
  int settled_rows = 0, time_not_increasing = 0;
  // Worst settled deviations and when they happen.
  double worst_dz = 0, worst_dz_t = 0, worst_roll = 0, worst_roll_t = 0, worst_pitch = 0, worst_pitch_t = 0;
  for (const auto& row : log.rows) {
    time_not_increasing += !(row[t] > last_t);
    last_t = row[t];
    log_min_z = std::min(log_min_z, row[z]);
    log_max_roll = std::max(log_max_roll, std::abs(row[roll]));
    log_max_pitch = std::max(log_max_pitch, std::abs(row[pitch]));
    if (row[t] < tol::kStandSettledAfterS) continue;
    ++settled_rows;
    if (std::abs(row[z] - nominal) > worst_dz) worst_dz = std::abs(row[z] - nominal), worst_dz_t = row[t];
    if (std::abs(row[roll]) > worst_roll) worst_roll = std::abs(row[roll]), worst_roll_t = row[t];
    if (std::abs(row[pitch]) > worst_pitch) worst_pitch = std::abs(row[pitch]), worst_pitch_t = row[t];
  }
  EXPECT_EQ(time_not_increasing, 0) << "log.csv rows whose time does not increase";
  EXPECT_LE(worst_dz, tol::kStandHeightM) << "|base_z - " << nominal << "| at t = " << worst_dz_t;
  EXPECT_LE(worst_roll, tol::kStandTiltRad) << "|roll| at t = " << worst_roll_t;
  EXPECT_LE(worst_pitch, tol::kStandTiltRad) << "|pitch| at t = " << worst_pitch_t;
  // The log covers the whole 5 s, and the robot started lying (well below the stance).
  EXPECT_GT(last_t, 5.0 - 0.05);
  EXPECT_GT(settled_rows, 10);
  EXPECT_LT(log.rows.front()[z], nominal / 2) << "stand.yaml starts lying on the belly";

  // summary.json: whole, parseable, every key DESIGN.md lists, values consistent with the log.
  Json s;
  ASSERT_NO_THROW(s = JsonParser::Parse(ReadFile(out / "summary.json"))) << ReadFile(out / "summary.json");
  ASSERT_TRUE(s.is_object());
  if (const Json* v = Member(s, "scenario", Json::Type::kString, "summary")) { EXPECT_EQ(v->str, "stand"); }
  if (const Json* v = Number(s, "sim_time_s")) { EXPECT_NEAR(v->num, 5.0, 2e-3); }
  if (const Json* v = Number(s, "wall_time_s")) { EXPECT_GT(v->num, 0.0); }
  if (const Json* v = Member(s, "fell", Json::Type::kBool, "summary")) { EXPECT_FALSE(v->b); }
  const Json* fall_time = s.Find("fall_time_s");
  ASSERT_NE(fall_time, nullptr) << "summary has no key 'fall_time_s'";
  EXPECT_TRUE(fall_time->is_null()) << "fall_time_s of a run without a fall should be null";
  for (const char* k : {"distance_m", "mean_speed_mps", "velocity_tracking_rmse_mps",
                        "yaw_rate_tracking_rmse_radps", "max_abs_roll_rad", "max_abs_pitch_rad"}) {
    if (const Json* v = Number(s, k)) { EXPECT_GE(v->num, 0.0) << k; }
  }
  // Standing still: the base hardly moves and tracks the zero command.
  if (const Json* v = Number(s, "distance_m")) { EXPECT_LT(v->num, 0.05); }
  if (const Json* v = Number(s, "velocity_tracking_rmse_mps")) { EXPECT_LT(v->num, 0.05); }
  // Extremes over every tick bound the logged samples' extremes.
  if (const Json* v = Number(s, "max_abs_roll_rad")) { EXPECT_GE(v->num, log_max_roll - tol::kPrintRound); }
  if (const Json* v = Number(s, "max_abs_pitch_rad")) { EXPECT_GE(v->num, log_max_pitch - tol::kPrintRound); }
  if (const Json* v = Number(s, "min_base_height_m")) {
    EXPECT_LE(v->num, log_min_z + tol::kPrintRound);
    EXPECT_GT(v->num, 0.0);
  }
  const Json* cot = s.Find("cost_of_transport");
  ASSERT_NE(cot, nullptr) << "summary has no key 'cost_of_transport'";
  EXPECT_TRUE(cot->is_null() || (cot->is_number() && cot->num >= 0.0)) << "cost_of_transport";
  if (const Json* ptf = Member(s, "peak_torque_fraction", Json::Type::kObject, "summary")) {
    EXPECT_FALSE(ptf->obj.empty()) << "peak_torque_fraction has no joint kinds";
    for (const auto& [kind, v] : ptf->obj) {
      ASSERT_TRUE(v.is_number()) << "peak_torque_fraction." << kind;
      EXPECT_GE(v.num, 0.0) << kind;
      EXPECT_LE(v.num, 1.0 + 1e-9) << kind << ": the actuators limit the torque";
    }
    // Standing up from lying needs the hip pitch and knee modules.
    if (const Json* hp = ptf->Find("hip_pitch"); hp && hp->is_number()) { EXPECT_GT(hp->num, 0.0); }
    if (const Json* kn = ptf->Find("knee"); kn && kn->is_number()) { EXPECT_GT(kn->num, 0.0); }
  }
  const Json* c = Member(s, "controller", Json::Type::kObject, "summary");
  ASSERT_NE(c, nullptr);
  if (const Json* v = Member(*c, "name", Json::Type::kString, "controller")) { EXPECT_EQ(v->str, "stand"); }
  // One timing.csv row per controller call: the achieved rate is calls over simulated time.
  const Csv timing = ReadCsv(out / "timing.csv");
  if (const Json* v = Number(*c, "achieved_rate_hz", "controller")) {
    EXPECT_GT(v->num, 0.0);
    EXPECT_NEAR(v->num, static_cast<double>(timing.rows.size()) / 5.0, 1.0);
  }
  if (const Json* cyc = Member(*c, "cycle_us", Json::Type::kObject, "controller")) {
    const Json* med = Number(*cyc, "median", "controller.cycle_us");
    const Json* p99 = Number(*cyc, "p99", "controller.cycle_us");
    const Json* max = Number(*cyc, "max", "controller.cycle_us");
    if (med && p99 && max) {
      EXPECT_GE(med->num, 0.0);
      EXPECT_LE(med->num, p99->num);
      EXPECT_LE(p99->num, max->num);
    }
  }
  if (const Json* v = Number(*c, "solver_failures", "controller")) {
    EXPECT_EQ(v->num, std::floor(v->num)) << "solver_failures is a count";
    EXPECT_EQ(v->num, log.rows.back()[log.Col("solver_failures")]);
  }
  // Strict fixtures (STYLE.md 14): MuJoCo warned about nothing during the run.
  if (const Json* v = s.Find("mujoco_warnings")) {
    EXPECT_TRUE(v->is_number() && v->num == 0) << "MuJoCo warnings during stand.yaml";
  }
  // The human summary goes to stdout.
  EXPECT_NE(r.out.find("stand"), std::string::npos) << Describe(r);
}

// A fall is exit status 1 with a whole summary saying when; the run goes on about a second
// after the fall for the log, then stops.
TEST_F(StandCli, FallExitsOneAndSaysWhen) {
  const fs::path out = dir_ / "out";
  const RunResult r = RunAlphred({"run", kData + "/falls.yaml", "--out", out.string(), "--quiet"}, cwd(), io());
  EXPECT_EQ(r.exit_status, 1) << Describe(r);
  EXPECT_NE(r.out.find("FELL"), std::string::npos) << Describe(r);
  ASSERT_TRUE(fs::exists(out / "summary.json")) << Describe(r);
  ASSERT_TRUE(fs::exists(out / "log.csv")) << Describe(r);
  Json s;
  ASSERT_NO_THROW(s = JsonParser::Parse(ReadFile(out / "summary.json")));
  const Json* fell = Member(s, "fell", Json::Type::kBool, "summary");
  ASSERT_NE(fell, nullptr);
  EXPECT_TRUE(fell->b);
  const Json* fall_time = Number(s, "fall_time_s");
  const Json* sim_time = Number(s, "sim_time_s");
  ASSERT_TRUE(fall_time && sim_time);
  EXPECT_GT(fall_time->num, 0.5) << "the impulse that throws the robot comes at 0.5 s";
  EXPECT_LE(fall_time->num, sim_time->num);
  EXPECT_LT(sim_time->num, 3.0 - 0.1) << "the run should stop about a second after the fall";
  // The fall is no later than the first logged row that meets DESIGN.md's criteria (height
  // below half the nominal, |roll| or |pitch| above 1 rad), up to one 1 ms tick.
  const double half = NominalOmniHeightM() / 2;
  const Csv log = ReadCsv(out / "log.csv");
  const std::size_t t = log.Col("t_s"), z = log.Col("base_z_m"), roll = log.Col("roll_rad"),
                    pitch = log.Col("pitch_rad");
  double first = NAN;
  for (const auto& row : log.rows) {
    if (row[z] < half || std::abs(row[roll]) > 1.0 || std::abs(row[pitch]) > 1.0) {
      first = row[t];
      break;
    }
  }
  ASSERT_FALSE(std::isnan(first)) << "the log never shows the fall";
  EXPECT_LE(fall_time->num, first + 1e-3 + tol::kSimTimeS);
}

// Roll and pitch (Z-Y-X Euler angles) of a MuJoCo quaternion (w, x, y, z).
void RollPitch(const mjtNum* q, double* roll, double* pitch) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  *roll = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  *pitch = std::asin(std::clamp(2 * (w * y - z * x), -1.0, 1.0));
}

TEST(StandInProcess, MujocoStateAtEveryTickAfterThreeSeconds) {
  const double nominal = NominalOmniHeightM();
  Simulation sim(LoadScenario(kStandScenario));
  const mjModel* m = sim.robot().model();
  const int root = mj_name2id(m, mjOBJ_JOINT, "root");
  ASSERT_GE(root, 0);
  ASSERT_EQ(m->jnt_type[root], mjJNT_FREE);
  const int adr = m->jnt_qposadr[root];
  double worst_dz = 0, worst_roll = 0, worst_pitch = 0;
  long settled_ticks = 0;
  while (!sim.Done()) {
    sim.Tick();
    const mjData* d = sim.robot().data();
    if (d->time < tol::kStandSettledAfterS) continue;
    ++settled_ticks;
    double roll, pitch;
    RollPitch(d->qpos + adr + 3, &roll, &pitch);
    worst_dz = std::max(worst_dz, std::abs(d->qpos[adr + 2] - nominal));
    worst_roll = std::max(worst_roll, std::abs(roll));
    worst_pitch = std::max(worst_pitch, std::abs(pitch));
  }
  EXPECT_NEAR(sim.time_s(), 5.0, 2e-3);
  EXPECT_GT(settled_ticks, 1900);   // 2 s at 1 kHz
  EXPECT_LE(worst_dz, tol::kStandHeightM);
  EXPECT_LE(worst_roll, tol::kStandTiltRad);
  EXPECT_LE(worst_pitch, tol::kStandTiltRad);
  const RunMetrics metrics = sim.metrics();
  EXPECT_FALSE(metrics.fell) << metrics.fall_reason;
}

}  // namespace
}  // namespace alphred::app_test

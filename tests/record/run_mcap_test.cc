// run.mcap of `alphred run` on CI scenarios, read by the MCAP reference reader from npm
// (mcap_reader_util.h) and checked against the run's other outputs:
//   - the channel set: every documented topic with its schema, including Foxglove's
//     foxglove.FrameTransforms (/tf) and foxglove.SceneUpdate (/scene/...);
//   - counts: one message per log.csv row on each per-row topic, one per plan file on the
//     plan topics, one terrain scene, one event per counter step / unused plan / fall;
//   - round trip: every value of the per-row messages equals its log.csv column (log.csv
//     prints 9 significant digits, the MCAP the exact double, so the MCAP value printed the
//     same way must give the CSV's number), the plan messages equal plans/plan_NNN.json;
//   - the frame tree: the foot frames composed from /tf land on log.csv's foot positions
//     (MuJoCo's) and the kinematics', and the terrain scene has the boxes MuJoCo compiled.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <set>

#include "record/mcap_reader_util.h"
#include "model/leg_kinematics.h"
#include "runtime/scenario.h"
#include "sim/arena.h"
#include "testing/ipopt.h"

namespace alphred::record_test {
namespace {

namespace tol {
// /tf's foot frame against the model's closed-form kinematics (model/leg_kinematics.h) on
// log.csv's angles and base pose: the same numbers but for log.csv's 9 digits.
constexpr double kFootFromFramesVsKinematicsM = 1e-6;
// ... and against log.csv's MuJoCo foot position: the encoder angles are 14-bit quantized
// (0.38 mrad a joint, under 1 mm at the foot) and read at the sensor tick, not at the log's
// instant of the ground truth; a swinging foot at 4 m/s moves 4 mm in a 1 ms tick (4.3 mm
// seen on pd_blocks). 1 cm still fails any wrong frame, axis or sign (the links are 0.1-0.3 m).
constexpr double kFootFromFramesVsMujocoM = 1e-2;
}  // namespace tol

// The MCAP's value printed as log.csv prints it reads back as the CSV's number.
::testing::AssertionResult SameAsCsv(double mcap, double csv, const std::string& what) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.9g", mcap);
  if (std::strtod(buf, nullptr) == csv) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << what << ": run.mcap " << mcap << " (" << buf << "), log.csv " << csv;
}

const Json& At(const Json& j, const std::string& key) {
  const Json* v = j.Find(key);
  if (!v) throw std::runtime_error("no field '" + key + "'");
  return *v;
}
double Num(const Json& j, const std::string& key) { return At(j, key).num; }
Eigen::Vector3d Vec(const Json& j) { return {Num(j, "x"), Num(j, "y"), Num(j, "z")}; }
Eigen::Quaterniond Quat(const Json& j) { return {Num(j, "w"), Num(j, "x"), Num(j, "y"), Num(j, "z")}; }

const std::map<std::string, std::string> kRowTopics = {
    {"/base/true", "alphred.BaseState"},          {"/base/estimated", "alphred.BaseState"},
    {"/base/reference", "alphred.BaseState"},     {"/command/velocity", "alphred.VelocityCommand"},
    {"/joints/state", "alphred.JointStates"},     {"/joints/command", "alphred.JointCommands"},
    {"/contacts", "alphred.Contacts"},            {"/solver/stats", "alphred.SolverStats"},
    {"/tf", "foxglove.FrameTransforms"}};
const std::map<std::string, std::string> kPlanTopics = {{"/plan", "alphred.Plan"},
                                                        {"/plan/footholds", "alphred.Footholds"},
                                                        {"/scene/plan", "foxglove.SceneUpdate"},
                                                        {"/scene/footholds", "foxglove.SceneUpdate"}};

class RunMcap : public app_test::ScratchTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(RunMcap, ReferenceReaderAgreesWithLogCsvAndPlans) {
  const std::string missing = ReaderMissing();
  ASSERT_TRUE(missing.empty()) << missing;
  if (std::string(GetParam()) == "scenarios/nlp_obstacle") ALPHRED_SKIP_WITHOUT_IPOPT();
  const std::string scenario_file = app_test::kSource + "/" + GetParam() + ".yaml";
  const std::string name = fs::path(GetParam()).filename().string();
  const fs::path out = dir_ / "out";
  const app_test::RunResult run = app_test::RunAlphred({"run", scenario_file, "--out", out.string(), "--quiet"}, cwd(), io());
  ASSERT_TRUE(run.exit_status == 0 || run.exit_status == 1) << app_test::Describe(run);
  ASSERT_TRUE(fs::exists(out / "run.mcap")) << app_test::Describe(run);
  EXPECT_FALSE(fs::exists(out / "run.mcap.tmp"));

  const ReaderResult r = ReadMcap(out / "run.mcap", dir_ / "dump.jsonl");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const app_test::Csv log = app_test::ReadCsv(out / "log.csv");
  const Json summary = JsonParser::Parse(app_test::ReadFile(out / "summary.json"));
  std::vector<Json> plans;
  if (fs::exists(out / "plans")) {
    std::set<fs::path> files;
    for (const auto& e : fs::directory_iterator(out / "plans")) files.insert(e.path());
    for (const fs::path& p : files) plans.push_back(JsonParser::Parse(app_test::ReadFile(p)));
  }
  if (name == "nlp_obstacle") {
    ASSERT_FALSE(plans.empty());
  }

  // ---- channels and counts ---------------------------------------------------------------
  std::map<std::string, std::string> expected = kRowTopics;
  expected["/events"] = "alphred.Event";
  expected["/scene/terrain"] = "foxglove.SceneUpdate";
  if (!plans.empty()) expected.insert(kPlanTopics.begin(), kPlanTopics.end());
  std::map<std::string, std::string> topics;
  std::set<std::string> schema_names;
  for (const Json& c : r.summary.Find("channels")->arr) {
    topics[c.Find("topic")->str] = c.Find("schema_name")->str;
    schema_names.insert(c.Find("schema_name")->str);
    EXPECT_EQ(c.Find("schema_encoding")->str, "jsonschema") << c.Find("topic")->str;
    EXPECT_EQ(c.Find("message_encoding")->str, "json") << c.Find("topic")->str;
  }
  EXPECT_EQ(topics, expected);
  EXPECT_TRUE(schema_names.count("foxglove.FrameTransforms"));
  EXPECT_TRUE(schema_names.count("foxglove.SceneUpdate"));
  for (const auto& [topic, schema] : kRowTopics) EXPECT_EQ(Channel(r.summary, topic)->Find("count")->num, log.rows.size()) << topic;
  EXPECT_EQ(Channel(r.summary, "/scene/terrain")->Find("count")->num, 1);
  for (const auto& [topic, schema] : kPlanTopics) {
    if (!plans.empty()) {
      EXPECT_EQ(Channel(r.summary, topic)->Find("count")->num, plans.size()) << topic;
    }
  }
  std::size_t events = summary.Find("fell")->b ? 1 : 0;
  for (const char* counter : {"solver_failures", "rejected_commands"}) {
    double prev = 0;
    for (const auto& row : log.rows) {
      if (row[log.Col(counter)] > prev) ++events;
      prev = row[log.Col(counter)];
    }
  }
  for (const Json& p : plans) events += p.Find("used")->b ? 0 : 1;
  EXPECT_EQ(Channel(r.summary, "/events")->Find("count")->num, events);

  // ---- round trip against log.csv ------------------------------------------------------------
  const std::vector<Dumped> dump = ReadDump(dir_ / "dump.jsonl");
  std::map<std::string, std::size_t> row_of;   // next row per topic
  const std::vector<std::string> limbs = {"limb1", "limb2", "limb3", "limb4"};
  const char* joint_kinds[] = {"hip_yaw", "hip_pitch", "knee"};
  const Scenario scenario = LoadScenario(scenario_file);
  const RobotModel model = LoadRobotModel(scenario.robot_dir);
  const LegKinematics& kinematics = model.kinematics();
  std::size_t checked = 0, plan_k = 0, falls_seen = 0;
  double max_foot_error_m = 0;
  for (const Dumped& d : dump) {
    const Json& m = d.message;
    if (kRowTopics.count(d.topic)) {
      const std::size_t k = row_of[d.topic]++;
      ASSERT_LT(k, log.rows.size());
      const std::vector<double>& row = log.rows[k];
      auto csv = [&](const std::string& col) { return row[log.Col(col)]; };
      const std::string at = d.topic + " row " + std::to_string(k);
      EXPECT_EQ(d.log_time_ns, static_cast<std::uint64_t>(std::llround(csv("t_s") * 1e9))) << at;
      if (d.topic != "/tf") {
        ASSERT_TRUE(SameAsCsv(Num(m, "t_s"), csv("t_s"), at));
      }
      if (d.topic.rfind("/base/", 0) == 0) {
        const std::string p = d.topic == "/base/true" ? "" : d.topic == "/base/estimated" ? "est_" : "des_";
        const Json& pos = At(m, "p_WB_m");
        const Json& rpy = At(m, "rpy_rad");
        const Json& v = At(m, "v_W_mps");
        EXPECT_TRUE(SameAsCsv(Num(pos, "x"), csv(p + "base_x_m"), at));
        EXPECT_TRUE(SameAsCsv(Num(pos, "y"), csv(p + "base_y_m"), at));
        EXPECT_TRUE(SameAsCsv(Num(pos, "z"), csv(p + "base_z_m"), at));
        EXPECT_TRUE(SameAsCsv(Num(rpy, "roll"), csv(p + "roll_rad"), at));
        EXPECT_TRUE(SameAsCsv(Num(rpy, "pitch"), csv(p + "pitch_rad"), at));
        EXPECT_TRUE(SameAsCsv(Num(rpy, "yaw"), csv(p + "yaw_rad"), at));
        EXPECT_TRUE(SameAsCsv(Num(v, "x"), csv(p + "vx_W_mps"), at));
        EXPECT_TRUE(SameAsCsv(Num(v, "y"), csv(p + "vy_W_mps"), at));
        EXPECT_TRUE(SameAsCsv(Num(v, "z"), csv(p + "vz_W_mps"), at));
        if (p != "est_") {
          const Json& w = At(m, "w_B_radps");
          EXPECT_TRUE(SameAsCsv(Num(w, "x"), csv(p + "wx_B_radps"), at));
          EXPECT_TRUE(SameAsCsv(Num(w, "y"), csv(p + "wy_B_radps"), at));
          EXPECT_TRUE(SameAsCsv(Num(w, "z"), csv(p + "wz_B_radps"), at));
        }
        // The quaternion is the ZYX Euler angles' rotation.
        const Eigen::Matrix3d R = (Eigen::AngleAxisd(csv(p + "yaw_rad"), Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(csv(p + "pitch_rad"), Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(csv(p + "roll_rad"), Eigen::Vector3d::UnitX())).toRotationMatrix();
        EXPECT_LT((Quat(At(m, "q_WB")).toRotationMatrix() - R).norm(), 1e-7) << at;
      } else if (d.topic == "/command/velocity") {
        EXPECT_TRUE(SameAsCsv(Num(m, "vx_B_mps"), csv("cmd_vx_mps"), at));
        EXPECT_TRUE(SameAsCsv(Num(m, "vy_B_mps"), csv("cmd_vy_mps"), at));
        EXPECT_TRUE(SameAsCsv(Num(m, "yaw_rate_radps"), csv("cmd_yaw_rate_radps"), at));
      } else if (d.topic == "/joints/state" || d.topic == "/joints/command") {
        const std::vector<Json>& joints = At(m, "joints").arr;
        ASSERT_EQ(joints.size(), 12u) << at;
        const bool state = d.topic == "/joints/state";
        for (int i = 0; i < 12; ++i) {
          const std::string n = limbs[i / 3] + "_" + joint_kinds[i % 3];
          EXPECT_EQ(At(joints[i], "name").str, n) << at;
          EXPECT_TRUE(SameAsCsv(Num(joints[i], state ? "q_rad" : "q_des_rad"), csv((state ? "q_" : "q_des_") + n), at));
          EXPECT_TRUE(SameAsCsv(Num(joints[i], state ? "qd_radps" : "qd_des_radps"), csv((state ? "qd_" : "qd_des_") + n), at));
          EXPECT_TRUE(SameAsCsv(Num(joints[i], state ? "tau_nm" : "tau_ff_nm"), csv((state ? "tau_" : "tau_cmd_") + n), at));
        }
      } else if (d.topic == "/contacts") {
        const std::vector<Json>& c = At(m, "limbs").arr;
        ASSERT_EQ(c.size(), 4u) << at;
        for (int i = 0; i < 4; ++i) {
          const std::string& l = limbs[i];
          EXPECT_EQ(Num(c[i], "limb"), i + 1);
          EXPECT_EQ(At(c[i], "desired").b ? 1.0 : 0.0, csv("contact_des_" + l)) << at;
          EXPECT_EQ(At(c[i], "switch").b ? 1.0 : 0.0, csv("contact_" + l)) << at;
          EXPECT_TRUE(SameAsCsv(Num(c[i], "probability"), csv("contact_p_" + l), at));
          EXPECT_TRUE(SameAsCsv(Num(At(c[i], "f_W_n"), "x"), csv("fx_" + l + "_n"), at));
          EXPECT_TRUE(SameAsCsv(Num(At(c[i], "f_W_n"), "y"), csv("fy_" + l + "_n"), at));
          EXPECT_TRUE(SameAsCsv(Num(At(c[i], "f_W_n"), "z"), csv("fz_" + l + "_n"), at));
          EXPECT_TRUE(SameAsCsv(Num(At(c[i], "p_WF_m"), "x"), csv("foot_x_" + l + "_m"), at));
          EXPECT_TRUE(SameAsCsv(Num(At(c[i], "p_WF_m"), "y"), csv("foot_y_" + l + "_m"), at));
          EXPECT_TRUE(SameAsCsv(Num(At(c[i], "p_WF_m"), "z"), csv("foot_z_" + l + "_m"), at));
          EXPECT_EQ(Num(c[i], "limb_state"), csv("limb_state_" + l)) << at;
        }
      } else if (d.topic == "/solver/stats") {
        EXPECT_EQ(Num(m, "solver_failures"), csv("solver_failures")) << at;
        EXPECT_EQ(Num(m, "rejected_commands"), csv("rejected_commands")) << at;
      } else if (d.topic == "/tf") {
        // Compose world -> body -> yaw_link -> femur -> tibia -> foot and compare the foot.
        std::map<std::string, std::pair<std::string, Eigen::Isometry3d>> parent_of;
        for (const Json& t : At(m, "transforms").arr) {
          EXPECT_EQ(Num(At(t, "timestamp"), "sec") * 1e9 + Num(At(t, "timestamp"), "nsec"), static_cast<double>(d.log_time_ns));
          Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
          X.linear() = Quat(At(t, "rotation")).normalized().toRotationMatrix();
          X.translation() = Vec(At(t, "translation"));
          parent_of[At(t, "child_frame_id").str] = {At(t, "parent_frame_id").str, X};
        }
        ASSERT_EQ(parent_of.size(), 3u + 4u * 4u) << at;
        EXPECT_TRUE(SameAsCsv(parent_of.at("body").second.translation().x(), csv("base_x_m"), at));
        EXPECT_TRUE(SameAsCsv(parent_of.at("body_estimated").second.translation().y(), csv("est_base_y_m"), at));
        EXPECT_TRUE(SameAsCsv(parent_of.at("body_reference").second.translation().z(), csv("des_base_z_m"), at));
        for (const std::string& l : limbs) {
          Eigen::Isometry3d X_WF = Eigen::Isometry3d::Identity();
          std::string frame = l + "_foot";
          int depth = 0;
          while (frame != "world") {
            ASSERT_TRUE(parent_of.count(frame)) << at << ": no transform to " << frame;
            X_WF = parent_of.at(frame).second * X_WF;
            frame = parent_of.at(frame).first;
            ASSERT_LT(++depth, 10);
          }
          ASSERT_EQ(depth, 5) << at;   // foot, tibia, femur, yaw_link, body
          const Eigen::Vector3d p_csv(csv("foot_x_" + l + "_m"), csv("foot_y_" + l + "_m"), csv("foot_z_" + l + "_m"));
          const double e = (X_WF.translation() - p_csv).norm();
          max_foot_error_m = std::max(max_foot_error_m, e);
          EXPECT_LT(e, tol::kFootFromFramesVsMujocoM) << at << " " << l;
          const int limb = l.back() - '1';
          const Eigen::Vector3d q(csv("q_" + l + "_hip_yaw"), csv("q_" + l + "_hip_pitch"), csv("q_" + l + "_knee"));
          const Eigen::Vector3d p_WB(csv("base_x_m"), csv("base_y_m"), csv("base_z_m"));
          const Eigen::Matrix3d R_WB = (Eigen::AngleAxisd(csv("yaw_rad"), Eigen::Vector3d::UnitZ()) *
                                        Eigen::AngleAxisd(csv("pitch_rad"), Eigen::Vector3d::UnitY()) *
                                        Eigen::AngleAxisd(csv("roll_rad"), Eigen::Vector3d::UnitX())).toRotationMatrix();
          const Eigen::Vector3d p_kin = p_WB + R_WB * kinematics.FootPosition(limb, q);
          EXPECT_LT((X_WF.translation() - p_kin).norm(), tol::kFootFromFramesVsKinematicsM) << at << " " << l;
        }
      }
      ++checked;
    } else if (d.topic == "/plan") {
      ASSERT_LT(plan_k, plans.size());
      const Json& p = plans[plan_k++];
      EXPECT_EQ(Num(m, "index"), Num(p, "index"));
      EXPECT_EQ(At(m, "status").str, At(p, "status").str);
      EXPECT_EQ(At(m, "used").b, At(p, "used").b);
      for (const char* f : {"t_request_s", "t_ready_s", "t_start_s", "duration_s", "iterations"}) {
        EXPECT_EQ(Num(m, f), Num(p, f)) << f;
      }
      EXPECT_EQ(d.log_time_ns, static_cast<std::uint64_t>(std::llround(Num(p, "t_ready_s") * 1e9)));
      for (const char* path : {"com_W_m", "cop_W_m"}) {
        const std::vector<Json>& a = At(m, path).arr;
        const std::vector<Json>& b = At(p, path).arr;
        ASSERT_EQ(a.size(), b.size()) << path;
        for (std::size_t i = 0; i < a.size(); ++i) {
          EXPECT_EQ(Num(a[i], "t_s"), b[i].arr[0].num);
          EXPECT_EQ(Num(a[i], "x"), b[i].arr[1].num);
          EXPECT_EQ(Num(a[i], "y"), b[i].arr[2].num);
          EXPECT_EQ(Num(a[i], "z"), b[i].arr[3].num);
        }
      }
    } else if (d.topic == "/plan/footholds") {
      const Json& p = plans.at(plan_k - 1);   // follows its /plan message
      const std::vector<Json>& feet = At(m, "feet").arr;
      ASSERT_EQ(feet.size(), 4u);
      for (int i = 0; i < 4; ++i) {
        const Json& f = At(p, "feet").arr[i];
        EXPECT_EQ(Vec(At(feet[i], "p0_W_m")).x(), At(f, "p0_W_m").arr[0].num);
        const std::vector<Json>& steps = At(feet[i], "steps").arr;
        ASSERT_EQ(steps.size(), At(f, "steps").arr.size());
        for (std::size_t s = 0; s < steps.size(); ++s) {
          const Json& fs = At(f, "steps").arr[s];
          for (const char* key : {"nominal_W_m", "adjusted_W_m", "optimized_W_m"}) {
            const Eigen::Vector3d v = Vec(At(steps[s], key));
            for (int a = 0; a < 3; ++a) EXPECT_EQ(v[a], At(fs, key).arr[a].num) << key;
          }
          EXPECT_EQ(Num(steps[s], "alpha"), Num(fs, "alpha"));
        }
      }
    } else if (d.topic == "/events") {
      const std::string kind = At(m, "kind").str;
      EXPECT_TRUE(kind == "solver_failure" || kind == "rejected_command" || kind == "plan_not_used" || kind == "fall") << kind;
      EXPECT_EQ(d.log_time_ns, static_cast<std::uint64_t>(std::llround(Num(m, "t_s") * 1e9)));
      if (kind == "fall") {
        ++falls_seen;
        EXPECT_TRUE(SameAsCsv(Num(m, "t_s"), Num(summary, "fall_time_s"), "fall event"));
        EXPECT_FALSE(At(m, "detail").str.empty());
      }
    } else if (d.topic == "/scene/terrain") {
      // The cubes are the boxes MuJoCo compiled into the world body, in order, pose and size.
      std::unique_ptr<mjModel, sim::ModelDeleter> mj(sim::LoadArena(model.mjcf_path, scenario.terrain, scenario.ground));
      std::vector<int> boxes;
      for (int g = 0; g < mj->ngeom; ++g) {
        if (mj->geom_bodyid[g] == 0 && mj->geom_type[g] == mjGEOM_BOX) boxes.push_back(g);
      }
      const Json& entity = At(m, "entities").arr.at(0);
      EXPECT_EQ(At(entity, "frame_id").str, "world");
      const std::vector<Json>& cubes = At(entity, "cubes").arr;
      ASSERT_EQ(cubes.size(), boxes.size());
      if (name == "pd_blocks" || name == "pd_slope") {
        EXPECT_GE(cubes.size(), 3u);
      }
      for (std::size_t i = 0; i < boxes.size(); ++i) {
        const int g = boxes[i];
        const Eigen::Vector3d size = Vec(At(cubes[i], "size"));
        const Eigen::Vector3d pos = Vec(At(At(cubes[i], "pose"), "position"));
        const Eigen::Quaterniond q = Quat(At(At(cubes[i], "pose"), "orientation"));
        const Eigen::Quaterniond q_mj(mj->geom_quat[4 * g], mj->geom_quat[4 * g + 1], mj->geom_quat[4 * g + 2],
                                      mj->geom_quat[4 * g + 3]);
        for (int a = 0; a < 3; ++a) {
          EXPECT_NEAR(size[a], 2 * mj->geom_size[3 * g + a], 1e-12) << "box " << i;
          EXPECT_NEAR(pos[a], mj->geom_pos[3 * g + a], 1e-12) << "box " << i;
        }
        EXPECT_NEAR(std::abs(q.dot(q_mj)), 1.0, 1e-9) << "box " << i;
      }
    }
  }
  for (const auto& [topic, schema] : kRowTopics) EXPECT_EQ(row_of[topic], log.rows.size()) << topic;
  EXPECT_EQ(plan_k, plans.size());
  EXPECT_EQ(falls_seen, summary.Find("fell")->b ? 1u : 0u);
  EXPECT_EQ(checked, kRowTopics.size() * log.rows.size());
  std::printf("%s: %zu rows x %zu per-row topics, %zu plans, %zu events; max |foot from /tf - log.csv| = %.2f mm\n",
              name.c_str(), log.rows.size(), kRowTopics.size(), plans.size(), events, 1e3 * max_foot_error_m);
}

// The CI scenarios that run the binary: stand (tests/app), the MPC trot, the NLP planner over
// an obstacle (plans and footholds), the PD over random blocks and up a slope (terrain boxes,
// pitched ones), and a fall (an event).
INSTANTIATE_TEST_SUITE_P(CiScenarios, RunMcap,
                         ::testing::Values("scenarios/stand", "scenarios/mpc_trot", "scenarios/nlp_obstacle",
                                           "scenarios/pd_blocks", "scenarios/pd_slope", "tests/app/data/falls"),
                         [](const auto& info) { return fs::path(info.param).filename().string(); });

}  // namespace
}  // namespace alphred::record_test

namespace alphred::record_test {
namespace {

// The same scenario and seed give the same run.mcap, byte for byte (no wall clock in it
// without a planner).
class RunMcapDeterminism : public app_test::ScratchTest {};

TEST_F(RunMcapDeterminism, StandTwiceGivesTheSameFile) {
  for (const char* name : {"a", "b"}) {
    const app_test::RunResult r =
        app_test::RunAlphred({"run", app_test::kStandScenario, "--out", (dir_ / name).string(), "--quiet"}, cwd(), io());
    ASSERT_EQ(r.exit_status, 0) << app_test::Describe(r);
  }
  const std::string a = app_test::ReadFile(dir_ / "a" / "run.mcap"), b = app_test::ReadFile(dir_ / "b" / "run.mcap");
  EXPECT_GT(a.size(), 100000u);
  EXPECT_TRUE(a == b) << "run.mcap differs between two runs of stand.yaml (see " << dir_ << ")";
}

}  // namespace
}  // namespace alphred::record_test

#include "runtime/scenario.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/config_error.h"
#include "testing/ipopt.h"

namespace alphred {
namespace {

namespace fs = std::filesystem;

const std::string kSource = ALPHRED_SOURCE_DIR;
const std::string kData = kSource + "/tests/runtime/data";

// The error LoadScenario throws for `path`, or a ConfigError saying it threw none.
ConfigError ErrorOf(const std::string& path) {
  try {
    LoadScenario(path);
  } catch (const ConfigError& e) {
    return e;
  }
  return ConfigError(path, "", "loaded without error");
}

// A scratch folder outside the repository, so robot lookup cannot find robots/ above it.
class ScratchDir : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("alphred_scenario_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    old_cwd_ = fs::current_path();
  }
  void TearDown() override {
    fs::current_path(old_cwd_);
    fs::remove_all(dir_);
  }
  std::string Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  fs::path dir_;
  fs::path old_cwd_;
};

TEST(ScenarioLoader, DesignExampleLoadsWithEveryValue) {
  const std::string path = kData + "/trot_push.yaml";
  const Scenario s = LoadScenario(path);
  EXPECT_EQ(s.file, path);
  EXPECT_EQ(s.name, "trot_push");
  EXPECT_EQ(s.robot, "alphred2");
  EXPECT_EQ(s.robot_dir, fs::canonical(kSource + "/robots/alphred2").string());
  EXPECT_DOUBLE_EQ(s.duration_s, 8.0);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.start, StartPose::kStanding);
  EXPECT_DOUBLE_EQ(s.ground.friction, 1.0);

  ASSERT_EQ(s.terrain.size(), 4u);
  const sim::TerrainItem& box = s.terrain[0];
  EXPECT_EQ(box.type, sim::TerrainType::kBox);
  EXPECT_EQ(box.pos_W_m, (std::array<double, 3>{1.5, 0.0, 0.02}));
  EXPECT_EQ(box.size_m, (std::array<double, 3>{0.4, 1.0, 0.04}));
  const sim::TerrainItem& step = s.terrain[1];
  EXPECT_EQ(step.type, sim::TerrainType::kStep);
  EXPECT_DOUBLE_EQ(step.x_m, 2.0);
  EXPECT_DOUBLE_EQ(step.height_m, 0.14);
  const sim::TerrainItem& slope = s.terrain[2];
  EXPECT_EQ(slope.type, sim::TerrainType::kSlope);
  EXPECT_DOUBLE_EQ(slope.x_m, 3.0);
  EXPECT_DOUBLE_EQ(slope.angle_deg, 15.0);
  EXPECT_DOUBLE_EQ(slope.length_m, 2.0);   // terrain.h's default: the file gives none
  const sim::TerrainItem& blocks = s.terrain[3];
  EXPECT_EQ(blocks.type, sim::TerrainType::kRandomBlocks);
  EXPECT_EQ(blocks.min_xy_m, (std::array<double, 2>{0.5, -1.0}));
  EXPECT_EQ(blocks.max_xy_m, (std::array<double, 2>{4.0, 1.0}));
  EXPECT_DOUBLE_EQ(blocks.size_m[0], 0.2);
  EXPECT_EQ(blocks.height_range_m, (std::array<double, 2>{0.02, 0.04}));
  EXPECT_EQ(blocks.seed, 3u);

  EXPECT_EQ(s.mode, Mode::kDynamic);
  EXPECT_EQ(s.gait.name, GaitType::kTrot);
  EXPECT_DOUBLE_EQ(s.gait.stance_s, 0.25);
  EXPECT_DOUBLE_EQ(s.gait.swing_s, 0.25);
  EXPECT_EQ(s.controller, ControllerKind::kMpc);
  EXPECT_EQ(s.mpc.horizon, 10);
  EXPECT_DOUBLE_EQ(s.mpc.dt_s, 0.03);
  EXPECT_EQ(s.mpc.form, mpc::MpcForm::kDirect);
  EXPECT_TRUE(s.mpc.swing_dynamics);
  EXPECT_DOUBLE_EQ(s.mpc.rate_hz, 250.0);
  EXPECT_EQ(s.pd.mode, PdOutput::kTorque);
  EXPECT_EQ(s.planner, PlannerKind::kStraightLine);
  EXPECT_EQ(s.estimator, EstimatorKind::kGroundTruth);
  EXPECT_TRUE(s.sensors.imu_noise);
  EXPECT_DOUBLE_EQ(s.sensors.contact_delay_s, 0.005);

  ASSERT_EQ(s.commands.size(), 2u);
  EXPECT_DOUBLE_EQ(s.commands[0].t_s, 0.0);
  EXPECT_DOUBLE_EQ(s.commands[0].vx_mps, 0.0);
  EXPECT_DOUBLE_EQ(s.commands[1].t_s, 1.0);
  EXPECT_DOUBLE_EQ(s.commands[1].vx_mps, 0.4);
  EXPECT_DOUBLE_EQ(s.commands[1].vy_mps, 0.0);
  EXPECT_DOUBLE_EQ(s.commands[1].yaw_rate_radps, 0.0);

  ASSERT_EQ(s.disturbances.size(), 2u);
  EXPECT_DOUBLE_EQ(s.disturbances[0].t_s, 4.0);
  EXPECT_EQ(s.disturbances[0].type, sim::DisturbanceType::kImpulse);
  EXPECT_EQ(s.disturbances[0].delta_v_W_mps, (std::array<double, 3>{0.0, 0.7, 0.0}));
  EXPECT_DOUBLE_EQ(s.disturbances[1].t_s, 6.0);
  EXPECT_EQ(s.disturbances[1].type, sim::DisturbanceType::kPush);
  EXPECT_EQ(s.disturbances[1].force_W_n, (std::array<double, 3>{0.0, -150.0, 0.0}));
  EXPECT_DOUBLE_EQ(s.disturbances[1].duration_s, 0.1);
}

// every_key.yaml sets each key to a value that differs from its default.
TEST(ScenarioLoader, EveryKeyLandsInItsField) {
  ALPHRED_SKIP_WITHOUT_IPOPT();
  const Scenario s = LoadScenario(kData + "/every_key.yaml");
  EXPECT_EQ(s.name, "every_key");
  EXPECT_EQ(s.robot, "../../../robots/alphred2_heavy_feet");
  EXPECT_EQ(s.robot_dir, fs::canonical(kSource + "/robots/alphred2_heavy_feet").string());
  EXPECT_DOUBLE_EQ(s.duration_s, 12.5);
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.start, StartPose::kLying);
  EXPECT_DOUBLE_EQ(s.ground.friction, 0.6);
  EXPECT_DOUBLE_EQ(s.ground.contact_time_constant_s, 0.008);
  EXPECT_DOUBLE_EQ(s.ground.contact_damping_ratio, 0.9);
  ASSERT_EQ(s.terrain.size(), 1u);
  EXPECT_EQ(s.terrain[0].type, sim::TerrainType::kSlope);
  EXPECT_DOUBLE_EQ(s.terrain[0].x_m, -1.0);
  EXPECT_DOUBLE_EQ(s.terrain[0].angle_deg, 10.0);
  EXPECT_DOUBLE_EQ(s.terrain[0].length_m, 1.5);
  EXPECT_EQ(s.mode, Mode::kTripod);
  EXPECT_EQ(s.gait.name, GaitType::kFlyingTrot);
  EXPECT_DOUBLE_EQ(s.gait.stance_s, 0.2);
  EXPECT_DOUBLE_EQ(s.gait.swing_s, 0.3);
  EXPECT_EQ(s.controller, ControllerKind::kPd);
  EXPECT_EQ(s.mpc.horizon, 20);
  EXPECT_DOUBLE_EQ(s.mpc.dt_s, 0.02);
  EXPECT_EQ(s.mpc.form, mpc::MpcForm::kIndirect);
  EXPECT_FALSE(s.mpc.swing_dynamics);
  EXPECT_DOUBLE_EQ(s.mpc.rate_hz, 300.0);
  EXPECT_EQ(s.mpc.weight_overrides.theta.value_or(Vec3::Zero()), Vec3(2, 3, 4));
  EXPECT_EQ(s.mpc.weight_overrides.position.value_or(Vec3::Zero()), Vec3(5, 6, 7));
  EXPECT_EQ(s.mpc.weight_overrides.omega.value_or(Vec3::Zero()), Vec3(0.1, 0.2, 0.3));
  EXPECT_EQ(s.mpc.weight_overrides.velocity.value_or(Vec3::Zero()), Vec3(0.4, 0.5, 0.6));
  EXPECT_DOUBLE_EQ(s.mpc.weight_overrides.force.value_or(0.0), 2e-6);
  EXPECT_EQ(s.pd.mode, PdOutput::kPosition);
  EXPECT_DOUBLE_EQ(s.pd.rate_hz, 500.0);
  EXPECT_EQ(s.planner, PlannerKind::kNlp);
  EXPECT_EQ(s.planning.timing, PlanTiming::kMeasured);
  EXPECT_DOUBLE_EQ(s.planning.latency_s, 0.12);
  EXPECT_EQ(s.planning.fail_plan, 3);
  EXPECT_FALSE(s.planning.restart_after_stop);
  EXPECT_EQ(s.estimator, EstimatorKind::kUkf);
  EXPECT_EQ(s.contact_estimator, ContactSource::kSwitch);

  const hal::DepthCameraConfig& k = s.camera;
  EXPECT_TRUE(k.enabled);
  EXPECT_EQ(k.width_px, 120);
  EXPECT_EQ(k.height_px, 60);
  EXPECT_DOUBLE_EQ(k.hfov_deg, 70.0);
  EXPECT_DOUBLE_EQ(k.vfov_deg, 40.0);
  EXPECT_DOUBLE_EQ(k.rate_hz, 15.0);
  EXPECT_DOUBLE_EQ(k.min_depth_m, 0.3);
  EXPECT_DOUBLE_EQ(k.max_depth_m, 3.0);
  EXPECT_FALSE(k.noise);
  EXPECT_DOUBLE_EQ(k.noise_frac_at_2m, 0.03);
  EXPECT_DOUBLE_EQ(k.quantization_m, 0.002);
  EXPECT_EQ(k.p_BC_m, Vec3(0.15, 0.01, 0.02));
  EXPECT_DOUBLE_EQ(k.pitch_deg, 35.0);

  const hal::SensorConfig& c = s.sensors;
  EXPECT_FALSE(c.imu_noise);
  EXPECT_DOUBLE_EQ(c.gyro_noise_radps, 0.01);
  EXPECT_DOUBLE_EQ(c.accel_noise_mps2, 0.1);
  EXPECT_DOUBLE_EQ(c.gyro_bias_walk_radps, 1e-4);
  EXPECT_DOUBLE_EQ(c.accel_bias_walk_mps2, 1e-3);
  EXPECT_DOUBLE_EQ(c.gyro_bias_init_radps, 0.005);
  EXPECT_DOUBLE_EQ(c.accel_bias_init_mps2, 0.05);
  EXPECT_FALSE(c.encoder_quantization);
  EXPECT_DOUBLE_EQ(c.encoder_resolution_rad, 0.001);
  EXPECT_DOUBLE_EQ(c.contact_threshold_n, 12.5);
  EXPECT_DOUBLE_EQ(c.contact_delay_s, 0.0);
  EXPECT_DOUBLE_EQ(c.contact_touchdown_delay_s, 0.012);
  EXPECT_DOUBLE_EQ(c.contact_false_swing_fraction, 0.25);
  EXPECT_DOUBLE_EQ(c.contact_false_pulse_s, 0.03);
  EXPECT_EQ(c.contact_false_pulse_start_s, (std::array<double, 2>{0.05, 0.15}));

  // Keys an entry leaves out hold the previous entry's value.
  ASSERT_EQ(s.commands.size(), 3u);
  EXPECT_DOUBLE_EQ(s.commands[1].t_s, 1.5);
  EXPECT_DOUBLE_EQ(s.commands[1].vx_mps, 0.4);
  EXPECT_DOUBLE_EQ(s.commands[1].vy_mps, 0.2);
  EXPECT_DOUBLE_EQ(s.commands[1].yaw_rate_radps, 0.3);
  EXPECT_DOUBLE_EQ(s.commands[2].t_s, 3.0);
  EXPECT_DOUBLE_EQ(s.commands[2].vx_mps, 0.4);
  EXPECT_DOUBLE_EQ(s.commands[2].vy_mps, 0.2);
  EXPECT_DOUBLE_EQ(s.commands[2].yaw_rate_radps, -0.5);

  // Written push-at-9 s first: handed over in time order.
  ASSERT_EQ(s.disturbances.size(), 2u);
  EXPECT_EQ(s.disturbances[0].type, sim::DisturbanceType::kImpulse);
  EXPECT_DOUBLE_EQ(s.disturbances[0].t_s, 2.0);
  EXPECT_EQ(s.disturbances[0].delta_v_W_mps, (std::array<double, 3>{0.1, 0.2, 0.3}));
  EXPECT_EQ(s.disturbances[1].type, sim::DisturbanceType::kPush);
  EXPECT_DOUBLE_EQ(s.disturbances[1].t_s, 9.0);
  EXPECT_EQ(s.disturbances[1].force_W_n, (std::array<double, 3>{10.0, 20.0, 30.0}));
  EXPECT_DOUBLE_EQ(s.disturbances[1].duration_s, 0.25);

  EXPECT_DOUBLE_EQ(s.estimator_rate_hz, 500.0);
  EXPECT_DOUBLE_EQ(s.planner_rate_hz, 350.0);
  EXPECT_DOUBLE_EQ(s.log_rate_hz, 100.0);
  EXPECT_DOUBLE_EQ(s.payload.mass_kg, 2.5);
  EXPECT_EQ(s.payload.offset_B_m, Vec3(0.05, -0.02, 0.1));
  EXPECT_DOUBLE_EQ(s.actuator_strength, 0.9);
}

TEST(ScenarioLoader, AbsentKeysTakeTheHeaderDefaults) {
  const Scenario s = LoadScenario(kData + "/minimal.yaml");
  const Scenario d;
  EXPECT_EQ(s.name, "minimal");   // the file's stem
  EXPECT_DOUBLE_EQ(s.duration_s, d.duration_s);
  EXPECT_EQ(s.seed, d.seed);
  EXPECT_EQ(s.start, d.start);
  EXPECT_DOUBLE_EQ(s.ground.friction, d.ground.friction);
  EXPECT_DOUBLE_EQ(s.ground.contact_time_constant_s, d.ground.contact_time_constant_s);
  EXPECT_FALSE(s.mpc.weight_overrides.theta.has_value());   // the robot's own weights apply
  EXPECT_FALSE(d.mpc.weight_overrides.force.has_value());
  EXPECT_TRUE(s.terrain.empty());
  EXPECT_EQ(s.mode, d.mode);
  EXPECT_EQ(s.gait.name, d.gait.name);
  EXPECT_EQ(s.controller, d.controller);
  EXPECT_EQ(s.mpc.horizon, d.mpc.horizon);
  EXPECT_EQ(s.mpc.form, d.mpc.form);
  EXPECT_EQ(s.pd.mode, d.pd.mode);
  EXPECT_EQ(s.planner, d.planner);
  EXPECT_EQ(s.planning.timing, PlanTiming::kFixed);
  EXPECT_DOUBLE_EQ(s.planning.latency_s, d.planning.latency_s);
  EXPECT_EQ(s.planning.fail_plan, -1);
  EXPECT_TRUE(s.planning.restart_after_stop);
  EXPECT_EQ(s.estimator, d.estimator);
  EXPECT_EQ(s.contact_estimator, ContactSource::kFused);   // fused by default
  EXPECT_EQ(s.sensors.imu_noise, d.sensors.imu_noise);
  // Faults are off unless asked for.
  EXPECT_DOUBLE_EQ(s.sensors.contact_touchdown_delay_s, 0.0);
  EXPECT_DOUBLE_EQ(s.sensors.contact_false_swing_fraction, 0.0);
  EXPECT_DOUBLE_EQ(s.sensors.contact_threshold_n, d.sensors.contact_threshold_n);
  EXPECT_TRUE(s.disturbances.empty());
  EXPECT_DOUBLE_EQ(s.estimator_rate_hz, d.estimator_rate_hz);
  EXPECT_DOUBLE_EQ(s.planner_rate_hz, d.planner_rate_hz);
  EXPECT_DOUBLE_EQ(s.log_rate_hz, d.log_rate_hz);
  EXPECT_DOUBLE_EQ(s.payload.mass_kg, 0.0);   // the plant is the model unless asked
  EXPECT_DOUBLE_EQ(s.actuator_strength, 1.0);
  // No timeline: one zero command from t = 0.
  ASSERT_EQ(s.commands.size(), 1u);
  EXPECT_DOUBLE_EQ(s.commands[0].t_s, 0.0);
  EXPECT_DOUBLE_EQ(s.commands[0].vx_mps, 0.0);
  EXPECT_DOUBLE_EQ(s.commands[0].vy_mps, 0.0);
  EXPECT_DOUBLE_EQ(s.commands[0].yaw_rate_radps, 0.0);
}

TEST(ScenarioLoader, NamesAreTheFileSpellings) {
  EXPECT_STREQ(ToString(Mode::kOmni), "omni");
  EXPECT_STREQ(ToString(Mode::kDynamic), "dynamic");
  EXPECT_STREQ(ToString(Mode::kCaster), "caster");
  EXPECT_STREQ(ToString(Mode::kTripod), "tripod");
  EXPECT_STREQ(ToString(Mode::kBiped), "biped");
  EXPECT_STREQ(ToString(Mode::kPronk), "pronk");
  EXPECT_STREQ(ToString(GaitType::kStand), "stand");
  EXPECT_STREQ(ToString(GaitType::kWalk), "walk");
  EXPECT_STREQ(ToString(GaitType::kTrot), "trot");
  EXPECT_STREQ(ToString(GaitType::kPace), "pace");
  EXPECT_STREQ(ToString(GaitType::kBound), "bound");
  EXPECT_STREQ(ToString(GaitType::kAmble), "amble");
  EXPECT_STREQ(ToString(GaitType::kPronk), "pronk");
  EXPECT_STREQ(ToString(GaitType::kFlyingTrot), "flying_trot");
  EXPECT_STREQ(ToString(ControllerKind::kStand), "stand");
  EXPECT_STREQ(ToString(ControllerKind::kMpc), "mpc");
  EXPECT_STREQ(ToString(ControllerKind::kPd), "pd");
  EXPECT_STREQ(ToString(PlannerKind::kStraightLine), "straight_line");
  EXPECT_STREQ(ToString(PlannerKind::kZmpQp), "zmp_qp");
  EXPECT_STREQ(ToString(PlannerKind::kNlp), "nlp");
  EXPECT_STREQ(ToString(EstimatorKind::kGroundTruth), "ground_truth");
  EXPECT_STREQ(ToString(EstimatorKind::kEkf), "ekf");
  EXPECT_STREQ(ToString(EstimatorKind::kUkf), "ukf");
  EXPECT_STREQ(ToString(ContactSource::kFused), "fused");
  EXPECT_STREQ(ToString(ContactSource::kSwitch), "switch");
}

TEST_F(ScratchDir, EveryModeAndGaitSpellingLoads) {
  for (Mode m : {Mode::kOmni, Mode::kDynamic, Mode::kCaster, Mode::kTripod, Mode::kBiped,
                 Mode::kPronk}) {
    const std::string path = Write("m.yaml", "robot: " + kSource + "/robots/alphred2\nmode: " +
                                                 ToString(m) + "\n");
    EXPECT_EQ(LoadScenario(path).mode, m) << ToString(m);
  }
  for (GaitType g : {GaitType::kStand, GaitType::kWalk, GaitType::kTrot, GaitType::kPace,
                     GaitType::kBound, GaitType::kAmble, GaitType::kPronk, GaitType::kFlyingTrot}) {
    const std::string path = Write("g.yaml", "robot: " + kSource + "/robots/alphred2\ngait: {name: " +
                                                 ToString(g) + "}\n");
    EXPECT_EQ(LoadScenario(path).gait.name, g) << ToString(g);
  }
}

TEST_F(ScratchDir, MpcBackendSpellings) {
  for (qp::QpBackendKind b : {qp::QpBackendKind::kRiccati, qp::QpBackendKind::kDense, qp::QpBackendKind::kIpopt,
                              qp::QpBackendKind::kActiveSet}) {
    if (b == qp::QpBackendKind::kIpopt && !qp::IpoptAvailable()) continue;   // rejected by name: tested below
    const std::string path = Write("b.yaml", "robot: " + kSource + "/robots/alphred2\nmpc: {backend: " +
                                                 std::string(qp::ToString(b)) + "}\n");
    EXPECT_EQ(LoadScenario(path).mpc.backend, b) << qp::ToString(b);
  }
  const std::string bad = Write("b.yaml", "robot: " + kSource + "/robots/alphred2\nmpc: {backend: osqp}\n");
  try {
    LoadScenario(bad);
    ADD_FAILURE() << "osqp accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), bad + ": mpc.backend: unknown value 'osqp' (expected riccati | dense | ipopt | active_set)");
  }
}

// What needs IPOPT is accepted with it and rejected by file and key without it
// (-DALPHRED_WITH_IPOPT=OFF), before anything runs.
TEST_F(ScratchDir, PartsThatNeedIpoptAreNamedWithoutIt) {
  const std::string robot = "robot: " + kSource + "/robots/alphred2\n";
  const std::string backend = Write("i.yaml", robot + "mpc: {backend: ipopt}\n");
  const std::string planner = Write("n.yaml", robot + "planner: nlp\ngait: {name: trot}\n");
  if (qp::IpoptAvailable()) {
    EXPECT_EQ(LoadScenario(backend).mpc.backend, qp::QpBackendKind::kIpopt);
    EXPECT_EQ(LoadScenario(planner).planner, PlannerKind::kNlp);
    return;
  }
  const std::string needs = "is not available in this build: it needs IPOPT (configured with -DALPHRED_WITH_IPOPT=OFF)";
  try {
    LoadScenario(backend);
    ADD_FAILURE() << "ipopt accepted without IPOPT";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), backend + ": mpc.backend: 'ipopt' " + needs);
  }
  try {
    LoadScenario(planner);
    ADD_FAILURE() << "nlp accepted without IPOPT";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), planner + ": planner: 'nlp' " + needs);
  }
}

TEST_F(ScratchDir, CameraBlockSwitchesTheDepthCameraOn) {
  EXPECT_FALSE(LoadScenario(Write("n.yaml", "robot: " + kSource + "/robots/alphred2\n")).camera.enabled);
  const Scenario s = LoadScenario(Write("c.yaml", "robot: " + kSource + "/robots/alphred2\n"
                                                  "camera: {width_px: 80, height_px: 45, rate_hz: 15, "
                                                  "pos_B_m: [0.2, 0, 0.05], pitch_deg: 30, noise: false}\n"));
  EXPECT_TRUE(s.camera.enabled);
  EXPECT_EQ(s.camera.width_px, 80);
  EXPECT_EQ(s.camera.height_px, 45);
  EXPECT_DOUBLE_EQ(s.camera.rate_hz, 15.0);
  EXPECT_DOUBLE_EQ(s.camera.p_BC_m.x(), 0.2);
  EXPECT_DOUBLE_EQ(s.camera.p_BC_m.z(), 0.05);
  EXPECT_DOUBLE_EQ(s.camera.pitch_deg, 30.0);
  EXPECT_FALSE(s.camera.noise);
  EXPECT_DOUBLE_EQ(s.camera.hfov_deg, 87.0);   // defaults kept
  EXPECT_FALSE(LoadScenario(Write("o.yaml", "robot: " + kSource + "/robots/alphred2\ncamera: {enabled: false}\n"))
                   .camera.enabled);
}

TEST_F(ScratchDir, StandGaitIgnoresPhaseTimes) {
  const std::string path = Write("s.yaml", "robot: " + kSource +
                                               "/robots/alphred2\ngait: {name: stand, stance_s: 0, "
                                               "swing_s: -1}\n");
  EXPECT_EQ(LoadScenario(path).gait.name, GaitType::kStand);
}

TEST_F(ScratchDir, EmptyCommandListIsOneZeroCommand) {
  const std::string path = Write("c.yaml", "robot: " + kSource + "/robots/alphred2\ncommands: []\n");
  const Scenario s = LoadScenario(path);
  ASSERT_EQ(s.commands.size(), 1u);
  EXPECT_DOUBLE_EQ(s.commands[0].t_s, 0.0);
  EXPECT_DOUBLE_EQ(s.commands[0].vx_mps, 0.0);
}

TEST_F(ScratchDir, CommandAtTheLastInstantIsAllowed) {
  const std::string path = Write("c.yaml", "robot: " + kSource +
                                               "/robots/alphred2\nduration_s: 2\ncommands: [{t: 0}, "
                                               "{t: 2, vx: 0.3}]\n");
  const Scenario s = LoadScenario(path);
  ASSERT_EQ(s.commands.size(), 2u);
  EXPECT_DOUBLE_EQ(s.commands[1].t_s, 2.0);
}

TEST_F(ScratchDir, RobotAsAbsolutePath) {
  const std::string path = Write("a.yaml", "robot: " + kSource + "/robots/alphred2_heavy_feet\n");
  EXPECT_EQ(LoadScenario(path).robot_dir,
            fs::canonical(kSource + "/robots/alphred2_heavy_feet").string());
}

TEST_F(ScratchDir, RobotNameFallsBackToWorkingDirectory) {
  // No robots/ above the scratch folder: the name must come from the working directory's.
  const std::string path = Write("w.yaml", "robot: alphred2\n");
  fs::current_path(kSource);
  EXPECT_EQ(LoadScenario(path).robot_dir, fs::canonical(kSource + "/robots/alphred2").string());
}

TEST_F(ScratchDir, RobotDefaultsToAlphred2) {
  const std::string path = Write("d.yaml", "duration_s: 1\n");
  fs::current_path(kSource);
  const Scenario s = LoadScenario(path);
  EXPECT_EQ(s.robot, "alphred2");
  EXPECT_EQ(s.robot_dir, fs::canonical(kSource + "/robots/alphred2").string());
}

TEST_F(ScratchDir, RobotNameBesideTheScenario) {
  fs::create_directories(dir_ / "my_bot");
  std::ofstream(dir_ / "my_bot" / "robot.yaml") << "name: my_bot\n";
  const std::string path = Write("b.yaml", "robot: my_bot\n");
  fs::current_path(dir_);
  EXPECT_EQ(LoadScenario(path).robot_dir, fs::canonical(dir_ / "my_bot").string());
}

TEST_F(ScratchDir, UnknownRobotNamesWhereItLooked) {
  // The working directory has no robots/, so only the checkout's robots/ and the scenario's
  // own folder are searched.
  fs::current_path(dir_);
  const std::string path = kData + "/bad/unknown_robot.yaml";
  const ConfigError e = ErrorOf(path);
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.key(), "robot");
  const std::string expected = path + ": robot: unknown robot 'xyz' (no robot.yaml in " + kSource +
                               "/robots/xyz or " + kData + "/bad/xyz); known robots: ";
  EXPECT_EQ(std::string(e.what()).substr(0, expected.size()), expected) << e.what();
  EXPECT_NE(std::string(e.what()).find("known robots: alphred2"), std::string::npos) << e.what();
}

TEST_F(ScratchDir, UnknownRobotPath) {
  fs::current_path(dir_);
  const std::string path = kData + "/bad/unknown_robot_path.yaml";
  const ConfigError e = ErrorOf(path);
  EXPECT_EQ(e.key(), "robot");
  EXPECT_STREQ(e.what(), (path + ": robot: unknown robot './no_such_robot' (no robot.yaml in " +
                          kData + "/bad/no_such_robot)")
                             .c_str());
}

TEST(ScenarioLoader, MissingFile) {
  const std::string path = kData + "/bad/does_not_exist.yaml";
  const ConfigError e = ErrorOf(path);
  EXPECT_EQ(e.file(), path);
  EXPECT_STREQ(e.what(), (path + ": no such file").c_str());
}

TEST(ScenarioLoader, FolderIsNotAScenario) {
  const std::string path = kData + "/bad";
  EXPECT_STREQ(ErrorOf(path).what(), (path + ": is a folder, not a scenario file").c_str());
}

// One bad fixture under data/bad/, the key the message must name and what it must say.
struct BadCase {
  const char* file;      // stem of data/bad/<file>.yaml
  const char* key;       // dotted key path; empty for whole-file problems
  const char* problem;
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.file; }

class BadScenario : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScenario, FailsNamingFileAndKey) {
  const BadCase& c = GetParam();
  const std::string path = kData + "/bad/" + c.file + ".yaml";
  ASSERT_TRUE(fs::exists(path)) << path;
  const ConfigError e = ErrorOf(path);
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.key(), c.key);
  const std::string key_part = std::string(c.key).empty() ? "" : std::string(c.key) + ": ";
  EXPECT_EQ(std::string(e.what()), path + ": " + key_part + c.problem);
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, BadScenario,
    ::testing::Values(
        BadCase{"misspelled_key", "durration_s", "unknown key"},
        BadCase{"nested_misspelled_key", "mpc.horizn", "unknown key"},
        BadCase{"duration_not_number", "duration_s", "expected a number, got 'abc'"},
        BadCase{"seed_negative", "seed", "expected a non-negative integer, got -3"},
        BadCase{"seed_fraction", "seed", "expected an integer, got '1.5'"},
        BadCase{"duration_negative", "duration_s", "must be positive, got -2"},
        BadCase{"duration_too_long", "duration_s", "at most 3600 s, got 7200"},
        BadCase{"unknown_gait", "gait.name",
                "unknown value 'gallop' (expected stand | walk | trot | pace | bound | amble | "
                "pronk | flying_trot)"},
        BadCase{"unknown_mode", "mode",
                "unknown value 'crawl' (expected omni | dynamic | caster | tripod | biped | pronk)"},
        BadCase{"gait_zero_stance", "gait.stance_s", "value 0 out of range [0.01, 10]"},
        BadCase{"commands_out_of_order", "commands[2].t", "1 is not after commands[1].t = 1.5"},
        BadCase{"commands_same_time", "commands[2].t", "1 is not after commands[1].t = 1"},
        BadCase{"first_command_not_at_0", "commands[0].t",
                "the first command must be at t = 0, got 0.5"},
        BadCase{"command_after_end", "commands[1].t",
                "3 is after the end of the scenario (duration_s = 2)"},
        BadCase{"command_unknown_key", "commands[0].vz", "unknown key"},
        BadCase{"disturbance_unknown_type", "disturbances[0].type",
                "unknown value 'kick' (expected impulse | push)"},
        BadCase{"push_without_duration", "disturbances[0].duration_s", "missing required key"},
        BadCase{"push_zero_duration", "disturbances[0].duration_s", "must be positive, got 0"},
        BadCase{"impulse_with_force", "disturbances[0].force", "unknown key"},
        BadCase{"disturbance_after_end", "disturbances[0].t", "4 is outside the scenario's [0, 3] s"},
        BadCase{"terrain_unknown_type", "terrain[1].type",
                "unknown value 'hill' (expected box | step | slope | random_blocks)"},
        BadCase{"terrain_unknown_key", "terrain[0].sise", "unknown key"},
        BadCase{"terrain_negative_size", "terrain[0].size", "every size must be positive, got -1"},
        BadCase{"terrain_item_not_map", "terrain[0]", "expected a mapping, got 'box'"},
        BadCase{"friction_zero", "ground.friction", "value 0 out of range [0.01, 10]"},
        BadCase{"payload_negative_mass", "payload.mass_kg", "must not be negative, got -1"},
        BadCase{"payload_offset_off_the_robot", "payload.offset", "value 3 out of range [-1, 1]"},
        BadCase{"payload_unknown_key", "payload.size", "unknown key"},
        BadCase{"actuator_strength_too_high", "actuator_strength", "value 2 out of range [0.5, 1.5]"},
        BadCase{"contact_time_constant_zero", "ground.contact_time_constant_s", "value 0 out of range [0.002, 1]"},
        BadCase{"mpc_weight_negative", "mpc.weights.theta", "must not be negative, got -1"},
        BadCase{"mpc_weight_unknown", "mpc.weights.roll", "unknown key"},
        BadCase{"horizon_too_long", "mpc.horizon", "value 21 out of range [1, 20]"},
        BadCase{"rate_zero", "planner_rate_hz", "must be positive, got 0"},
        BadCase{"planning_unknown_timing", "planning.timing", "unknown value 'wall' (expected fixed | measured)"},
        BadCase{"planning_fail_plan_negative", "planning.fail_plan", "must be -1 (none) or a plan index >= 0"},
        BadCase{"planning_unknown_key", "planning.latency", "unknown key"},
        BadCase{"sensor_unknown_key", "sensors.imu_nosie", "unknown key"},
        BadCase{"sensor_wrong_type", "sensors.imu_noise", "expected true or false, got 'maybe'"},
        BadCase{"slope_vertical", "terrain[0].angle_deg",
                "must be strictly between 0 and 90 degrees (a slope rises from the ground; top_m brings it "
                "down again), got 90"},
        BadCase{"slope_downward", "terrain[0].angle_deg",
                "must be strictly between 0 and 90 degrees (a slope rises from the ground; top_m brings it "
                "down again), got -10"},
        BadCase{"blocks_max_below_min", "terrain[0].max",
                "must exceed min in x and y, got max -1 <= min 1"},
        BadCase{"blocks_heights_inverted", "terrain[0].height",
                "expected [lo, hi] with 0 < lo <= hi <= 5, got [0.04, 0.02]"},
        BadCase{"box_missing_size", "terrain[0].size", "missing required key"},
        BadCase{"terrain_missing_type", "terrain[0].type",
                "missing required key (box | step | slope | random_blocks)"},
        BadCase{"sensor_negative_noise", "sensors.gyro_noise_radps", "must not be negative, got -0.1"},
        BadCase{"camera_unknown_key", "camera.pitch_dg", "unknown key"},
        BadCase{"camera_too_wide", "camera.width_px", "value 640 out of range [1, 320]"},
        BadCase{"camera_range_inverted", "camera.max_depth_m", "must exceed min_depth_m = 2, got 1"},
        BadCase{"unknown_controller", "controller", "unknown value 'lqr' (expected stand | mpc | pd)"},
        BadCase{"unknown_contact_estimator", "contact_estimator",
                "unknown value 'kalman' (expected fused | switch)"},
        BadCase{"sensor_false_fraction_above_1", "sensors.contact_false_swing_fraction",
                "value 1.5 out of range [0, 1]"},
        BadCase{"sensor_pulse_window_inverted", "sensors.contact_false_pulse_start_s",
                "expected [lo, hi] seconds with 0 <= lo <= hi <= 10, got [0.2, 0.1]"},
        BadCase{"sensor_touchdown_delay_negative", "sensors.contact_touchdown_delay_s",
                "must not be negative, got -0.01"},
        BadCase{"sensor_contact_delay_too_long", "sensors.contact_delay_s", "value 0.5 out of range [0, 0.199]"},
        BadCase{"unknown_start", "start", "unknown value 'sitting' (expected standing | lying)"},
        BadCase{"point_not_3d", "disturbances[0].delta_v", "expected 3 numbers, got 2"},
        BadCase{"not_yaml", "", "not valid YAML (line 3): end of sequence flow not found"},
        BadCase{"not_a_mapping", "", "expected a mapping at the top level"}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.file); });

}  // namespace
}  // namespace alphred

namespace alphred {
namespace {

TEST_F(ScratchDir, CommandsCarryModeAndGaitRequestsOnTheirOwnEntryOnly) {
  const std::string path = Write("r.yaml", "robot: " + kSource + "/robots/alphred2\nduration_s: 9\n"
                                           "gait: {name: trot, stance_s: 0.3, swing_s: 0.2}\n"
                                           "commands:\n"
                                           "  - {t: 0, vx: 0.1}\n"
                                           "  - {t: 1, mode: dynamic, gait: trot}\n"
                                           "  - {t: 2, vx: 0.4}\n"
                                           "  - {t: 3, gait: {name: walk, swing_s: 0.15}}\n"
                                           "  - {t: 4, mode: caster}\n");
  const Scenario s = LoadScenario(path);
  ASSERT_EQ(s.commands.size(), 5u);
  EXPECT_FALSE(s.commands[0].has_mode);
  EXPECT_FALSE(s.commands[0].has_gait);
  EXPECT_TRUE(s.commands[1].has_mode);
  EXPECT_EQ(s.commands[1].mode, Mode::kDynamic);
  EXPECT_DOUBLE_EQ(s.commands[1].vx_mps, 0.1);   // velocity held
  ASSERT_TRUE(s.commands[1].has_gait);
  EXPECT_EQ(s.commands[1].gait.name, GaitType::kTrot);
  EXPECT_DOUBLE_EQ(s.commands[1].gait.stance_s, 0.3);   // the scenario's gait times
  EXPECT_DOUBLE_EQ(s.commands[1].gait.swing_s, 0.2);
  EXPECT_FALSE(s.commands[2].has_mode);   // requests are not held
  EXPECT_FALSE(s.commands[2].has_gait);
  ASSERT_TRUE(s.commands[3].has_gait);
  EXPECT_EQ(s.commands[3].gait.name, GaitType::kWalk);
  EXPECT_DOUBLE_EQ(s.commands[3].gait.stance_s, 0.3);
  EXPECT_DOUBLE_EQ(s.commands[3].gait.swing_s, 0.15);
  EXPECT_EQ(s.commands[4].mode, Mode::kCaster);
}

TEST_F(ScratchDir, AnUnknownRequestedModeOrGaitNamesItsKey) {
  const std::string mode = Write("m.yaml", "robot: " + kSource + "/robots/alphred2\n"
                                           "commands: [{t: 0}, {t: 1, mode: swim}]\n");
  const ConfigError e = ErrorOf(mode);
  EXPECT_EQ(e.key(), "commands[1].mode");
  EXPECT_EQ(std::string(e.what()),
            mode + ": commands[1].mode: unknown value 'swim' (expected omni | dynamic | caster | tripod | biped | pronk)");
  const std::string gait = Write("g.yaml", "robot: " + kSource + "/robots/alphred2\n"
                                           "commands: [{t: 0, gait: {name: trot, stance_s: 0}}]\n");
  EXPECT_EQ(ErrorOf(gait).key(), "commands[0].gait.stance_s");
  const std::string word = Write("w.yaml", "robot: " + kSource + "/robots/alphred2\n"
                                           "commands: [{t: 0, gait: gallop}]\n");
  EXPECT_EQ(ErrorOf(word).key(), "commands[0].gait");
}

}  // namespace
}  // namespace alphred

// The biped mode on MuJoCo under the EKF (issue 12 item 4's acceptance, driven directly until
// the mode machine runs it from scenarios/biped_balance.yaml): from omni's stance into the
// biped stance on the two winged feet, 30 s of balance with the free limbs moving through
// their workspace, a lateral and a forward push of 0.3 m/s, back to omni's stance; no fall,
// and the CoM inside the support polygon (its margin > 0) at every cycle. The references
// are independent of the controller: the fall test and the tilt come from MuJoCo's state,
// the margin from SupportMargin over the contact points.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <Eigen/Geometry>

#include "biped_driver.h"
#include "core/config_error.h"
#include "model/robot_model.h"

namespace alphred::test {
namespace {

const RobotModel& Model() {
  static const RobotModel model = LoadRobotModel(ALPHRED_SOURCE_DIR "/robots/alphred2");
  return model;
}

BipedRunConfig Acceptance() {
  BipedRunConfig c;
  c.balance_s = 30.0;
  c.pushes = {{8.0, Vec3(0.0, 0.3, 0.0)}, {18.0, Vec3(0.3, 0.0, 0.0)}};
  return c;
}

TEST(BipedMode, BalancesThirtySecondsWithPushesAndReturnsToOmni) {
  const BipedRunResult r = RunBiped(Model(), Acceptance());
  ASSERT_TRUE(r.can_enter) << r.reason;
  EXPECT_TRUE(r.entered) << r.reason;
  EXPECT_TRUE(r.exited) << r.reason;
  EXPECT_FALSE(r.failed) << r.reason;
  EXPECT_FALSE(r.fell);
  EXPECT_GT(r.min_margin_m, 0.0);
  EXPECT_GT(r.min_margin_balance_m, 0.0);
  EXPECT_LT(r.max_tilt_rad, 0.2);
  EXPECT_EQ(r.nonfinite_commands, 0);
  // The free limbs did move through their workspace (the 8 cm amplitudes, both ways).
  EXPECT_GT(r.max_free_foot_travel_m, 0.1);
  std::printf("biped: least margin with limb %d stepping %s, CoM %.4f m from its reference\n", r.min_margin_step_limb,
              r.min_margin_to_biped ? "in" : "out", r.min_margin_com_error_m);
  std::printf("biped: balance from %.2f s, done at %.2f s, min margin %.4f m in %s (balance %.4f m), max tilt %.4f rad, "
              "max |p_WB est - truth| %.4f m\n",
              r.t_balance_start_s, r.t_done_s, r.min_margin_m, r.min_margin_phase, r.min_margin_balance_m, r.max_tilt_rad,
              r.max_estimate_error_m);
}

// Body height within the legs' range: high (issue 13's shelf) and low, held to a few mm.
TEST(BipedMode, HoldsTheBodyHeightItIsGiven) {
  BipedRunConfig c;
  c.balance_s = 22.0;
  c.mode.move_free_limbs = false;
  c.heights = {{1.0, 0.54}, {11.0, 0.32}};
  const BipedRunResult r = RunBiped(Model(), c);
  ASSERT_TRUE(r.entered) << r.reason;
  EXPECT_TRUE(r.exited) << r.reason;
  EXPECT_FALSE(r.fell);
  EXPECT_GT(r.min_margin_m, 0.0);
  EXPECT_LT(r.max_height_error_m, 0.01);
  std::printf("biped heights: max |height - reference| %.4f m\n", r.max_height_error_m);
}

}  // namespace
}  // namespace alphred::test

namespace alphred::test {
namespace {

// The mode against synthetic readings (no simulator): the legs stay in omni's pose, the
// wings follow their command, and the stepping foot's switch never closes. The step must
// fail with its reason, hold a finite command and report the safe stand.
struct Synthetic {
  hal::SensorFrame sensors;
  BodyState state;
  ContactReport contacts;
  explicit Synthetic(const RobotModel& m) {
    const ModePose& omni = m.mode_pose(ModePoseId::kOmni);
    for (int i = 0; i < kNumLimbs; ++i) {
      Vec3 q;
      m.kinematics().InverseKinematics(i, omni.foot_pos_B_m[i], &q);
      sensors.q_rad.segment<3>(3 * i) = q;
      sensors.contact[i] = true;
    }
    state.p_WB_m = Vec3(0, 0, omni.base_height_m);
    state.valid = true;
  }
  ControlInput In(double t) {
    sensors.t_s = t;
    ControlInput in;
    in.t_s = t;
    in.sensors = &sensors;
    in.state = &state;
    in.contacts = &contacts;
    return in;
  }
};

TEST(BipedMode, AStepThatFindsNoGroundFailsWithItsReason) {
  const RobotModel& m = Model();
  BipedMode mode(m);
  Synthetic s(m);
  const char* why = "x";
  ASSERT_TRUE(mode.CanEnter(s.In(0.0), &why)) << why;
  mode.Activate(s.In(0.0));
  hal::JointCommand cmd;
  const int stepping = m.roles.biped_stance[0];
  ControlStatus status = ControlStatus::kRunning;
  double t = 0.0;
  bool lifted = false;
  for (; t < 20.0 && mode.progress().phase != ModePhase::kFailed; t += 1.0 / 700.0) {
    status = mode.Update(s.In(t), cmd);
    for (int i = 0; i < kNumLimbs; ++i) s.sensors.wing_rad[i] = cmd.wing_des_rad[i];
    if (mode.phase() == BipedMode::Phase::kStepSwing) lifted = true;
    if (lifted) s.sensors.contact[stepping] = false;   // no ground where it goes
    ASSERT_TRUE(cmd.q_des_rad.allFinite() && cmd.tau_ff_nm.allFinite());
  }
  EXPECT_TRUE(lifted);
  ASSERT_EQ(mode.progress().phase, ModePhase::kFailed);
  EXPECT_STREQ(mode.progress().reason, "a stepping foot found no ground");
  status = mode.Update(s.In(t), cmd);
  EXPECT_EQ(status, ControlStatus::kSafeStand);
  EXPECT_TRUE(mode.stats().safe_stand);
}

TEST(BipedMode, RefusesEntryWithAFootOffTheGround) {
  const RobotModel& m = Model();
  BipedMode mode(m);
  Synthetic s(m);
  s.sensors.contact[m.roles.manipulation[1]] = false;
  const char* why = "";
  EXPECT_FALSE(mode.CanEnter(s.In(0.0), &why));
  EXPECT_STREQ(why, "a foot is not on the ground");
  s.sensors.contact[m.roles.manipulation[1]] = true;
  s.state.q_WB = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitX()));
  EXPECT_FALSE(mode.CanEnter(s.In(0.0), &why));
  EXPECT_STREQ(why, "the body is not level");
}

// A robot without wings has no biped mode: a configuration error naming the key.
TEST(BipedMode, NeedsWingsOnTheBipedStancePair) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("biped_no_wings_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path src = fs::path(ALPHRED_SOURCE_DIR) / "robots" / "alphred2";
  fs::copy_file(src / "alphred2.xml", dir / "alphred2.xml", fs::copy_options::overwrite_existing);
  std::ifstream in(src / "robot.yaml");
  std::stringstream buf;
  buf << in.rdbuf();
  std::string text = buf.str();
  text = text.substr(0, text.find("# Optional parts"));
  std::ofstream(dir / "robot.yaml") << text;
  const RobotModel bare = LoadRobotModel(dir.string());
  ASSERT_EQ(bare.wings(), nullptr);
  try {
    BipedMode mode(bare);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "extras.wings");
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace alphred::test

// Caster mode (issue 12 item 3) closed loop on MuJoCo under the EKF, without the mode
// machine (tests/behavior/caster_rig.h). The acceptance of issue 12, measured on the
// simulator's ground truth while the controller runs on the estimate:
//   from omni's stance it sits down onto the casters and rolls: mean speed over 3 s
//   >= 2.1 m/s on flat ground (D 2.1); turns 90 deg on a yaw-rate command; stops within 2 m
//   of a zero command; rises back to omni's stance; nothing but the casters and the feet
//   touches the ground. And lying on the casters (`start: lying`) it rises to omni.
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "../testing/default_robot.h"
#include "caster_rig.h"
#include "core/so3.h"

namespace alphred {
namespace {

using testing::CasterRig;
using testing::CasterRigConfig;

constexpr double kPi = 3.14159265358979323846;

ControlCommand Velocity(double vx, double yaw_rate) {
  ControlCommand c;
  c.velocity.vx_mps = vx;
  c.velocity.yaw_rate_radps = yaw_rate;
  return c;
}

double Yaw(const hal::GroundTruth& t) { return YawOf(t.q_WB.toRotationMatrix()); }

double WrapPi(double a) { return std::atan2(std::sin(a), std::cos(a)); }

// What the acceptance run measured.
struct RollResult {
  bool body_touched = false;
  double min_height_m = 1e9;
  double mean_speed_3s_mps = 0.0;
  double cost_of_transport = 0.0;     // over the same 3 s, summary.json's definition
  double turn_rad = 0.0;              // heading change over the yaw-rate command
  double course_turn_rad = 0.0;       // velocity direction change over it
  double stop_distance_m = 0.0;       // from the zero command to rest
  double final_height_m = 0.0;
  double max_tilt_rad = 0.0;
  ModePhase final_phase = ModePhase::kFailed;
  bool finite = true;
};

// The acceptance sequence: omni, sit, roll at vx, turn by yaw_rate for 90 deg, roll, stop, rise.
RollResult RunRoll(const CasterRigConfig& config, double vx, double yaw_rate) {
  const RobotModel& p = alphred::testing::DefaultRobot();
  CasterRig rig(p, config);
  RollResult r;
  auto run = [&](double seconds, const ControlCommand& cmd) {
    const long n = static_cast<long>(seconds / rig.robot().tick_s() + 0.5);
    for (long k = 0; k < n; ++k) {
      rig.Tick(cmd);
      const hal::GroundTruth& t = rig.truth();
      r.body_touched |= t.body_contact;
      r.min_height_m = std::min(r.min_height_m, t.p_WB_m.z());
      const Vec3 rpy = RollPitchYaw(t.q_WB.toRotationMatrix());
      r.max_tilt_rad = std::max({r.max_tilt_rad, std::abs(rpy.x()), std::abs(rpy.y())});
      const hal::JointCommand& j = rig.joint_command();
      r.finite &= j.tau_ff_nm.allFinite() && j.q_des_rad.allFinite() && j.qd_des_radps.allFinite();
    }
  };
  run(0.5, Velocity(0, 0));
  rig.Start();
  run(2.5, Velocity(0, 0));   // sit (1.5 s), settle, tuck
  EXPECT_EQ(rig.mode().stage(), CasterMode::Stage::kRoll) << ToString(rig.mode().stage());
  run(3.0, Velocity(vx, 0));  // accelerate
  const Vec3 p0 = rig.truth().p_WB_m;
  rig.OpenWindow();
  run(3.0, Velocity(vx, 0));  // the 3 s of D's 2.1 m/s
  const RunMetrics cruise = rig.Score();
  r.mean_speed_3s_mps = (rig.truth().p_WB_m - p0).head<2>().norm() / 3.0;
  r.cost_of_transport = cruise.cost_of_transport;
  const double yaw0 = Yaw(rig.truth());
  const Vec2 v0 = rig.truth().v_WB_mps.head<2>();
  run(0.5 * kPi / std::abs(yaw_rate), Velocity(vx, yaw_rate));
  run(1.0, Velocity(vx, 0));
  r.turn_rad = WrapPi(Yaw(rig.truth()) - yaw0);
  const Vec2 v1 = rig.truth().v_WB_mps.head<2>();
  r.course_turn_rad = std::atan2(v0.x() * v1.y() - v0.y() * v1.x(), v0.dot(v1));
  const Vec3 p_stop_cmd = rig.truth().p_WB_m;
  run(3.0, Velocity(0, 0));
  r.stop_distance_m = (rig.truth().p_WB_m - p_stop_cmd).head<2>().norm();
  EXPECT_LT(rig.truth().v_WB_mps.head<2>().norm(), 0.05);
  rig.mutable_mode().RequestExit();
  run(4.0, Velocity(0, 0));
  r.final_height_m = rig.truth().p_WB_m.z();
  r.final_phase = rig.mode().progress().phase;
  std::printf("caster roll (seed %u, friction %.2f, vx %.2f, yaw rate %.2f): mean speed over 3 s %.3f m/s, "
              "cost of transport %.4f, turn %.1f deg (course %.1f deg), stop distance %.2f m, final height %.3f m, "
              "max tilt %.3f rad, body touched %d, phase %d\n",
              config.seed, config.friction, vx, yaw_rate, r.mean_speed_3s_mps, r.cost_of_transport,
              r.turn_rad * 180 / kPi, r.course_turn_rad * 180 / kPi, r.stop_distance_m, r.final_height_m,
              r.max_tilt_rad, r.body_touched ? 1 : 0, static_cast<int>(r.final_phase));
  return r;
}

TEST(CasterMode, SitsRollsAtDsSpeedTurnsStopsAndRisesOnTheEkf) {
  const RollResult r = RunRoll(CasterRigConfig{}, 2.1, 0.5);
  EXPECT_GE(r.mean_speed_3s_mps, 2.1);
  EXPECT_NEAR(r.turn_rad, 0.5 * kPi, 10.0 * kPi / 180.0);
  EXPECT_NEAR(r.course_turn_rad, 0.5 * kPi, 15.0 * kPi / 180.0);
  EXPECT_LE(r.stop_distance_m, 2.0);
  EXPECT_EQ(r.final_phase, ModePhase::kDone);
  EXPECT_NEAR(r.final_height_m, alphred::testing::DefaultRobot().mode_pose(ModePoseId::kOmni).base_height_m, 0.03);
  EXPECT_FALSE(r.body_touched);
  EXPECT_LT(r.max_tilt_rad, 0.2);
  EXPECT_TRUE(r.finite);
  // D 2.1: 0.55 on the casters against 2.6 for the trot; ours against pd_trot_turn's 0.50
  // (docs/results.md, the same metric): the roll at most 0.21 of it.
  EXPECT_LT(r.cost_of_transport, 0.21 * 0.50);
  EXPECT_GT(r.cost_of_transport, 0.0);
}

// `start: lying`: on the casters with the feet on the ground around the body; the mode takes
// over in place and RequestExit() rises to omni's stance (the mode machine's lying -> omni).
TEST(CasterMode, RisesFromLyingToOmnisStance) {
  CasterRigConfig config;
  config.start_lying = true;
  const RobotModel& p = alphred::testing::DefaultRobot();
  CasterRig rig(p, config);
  rig.RunFor(0.3, Velocity(0, 0));
  rig.StartLying();
  rig.RunFor(0.5, Velocity(0, 0));
  EXPECT_EQ(rig.mode().progress().phase, ModePhase::kActive);
  EXPECT_NEAR(rig.truth().p_WB_m.z(), p.mode_pose(ModePoseId::kCaster).base_height_m, 0.01);   // still on the casters
  rig.mutable_mode().RequestExit();
  bool touched = false;
  double min_margin = 1e9;
  for (int k = 0; k < 4000; ++k) {
    rig.Tick(Velocity(0, 0));
    touched |= rig.truth().body_contact;
    const double m = rig.mode().progress().support_margin_m;
    if (std::isfinite(m)) min_margin = std::min(min_margin, m);
  }
  EXPECT_EQ(rig.mode().progress().phase, ModePhase::kDone) << ToString(rig.mode().stage());
  EXPECT_NEAR(rig.truth().p_WB_m.z(), p.mode_pose(ModePoseId::kOmni).base_height_m, 0.03);
  EXPECT_LT(rig.truth().p_WB_m.head<2>().norm(), 0.05);   // rose in place
  EXPECT_FALSE(touched);
  // The rise is quasi-static over omni's four feet: the body's centre deep inside them.
  EXPECT_GT(min_margin, 0.2);
}

// The stroke's centre puts the tibia upright (D 2.1: "the feet are always able to stay
// perpendicular to the ground"): the absolute tibia pitch q2 + q3 = pi/2 (the knee motor's
// angle, D 2) with the foot on the ground beside its hip.
TEST(CasterMode, StrokeCentresStandTheTibiaUpright) {
  const RobotModel& p = alphred::testing::DefaultRobot();
  const CasterMode mode(p);
  const double ground = -(p.mode_pose(ModePoseId::kCaster).base_height_m - p.foot_radius_m);
  EXPECT_NEAR(mode.ground_z_B_m(), ground, 1e-12);
  for (int i = 0; i < kNumLimbs; ++i) {
    Vec3 q;
    ASSERT_EQ(p.kinematics().InverseKinematics(i, mode.stroke_centre_B_m(i), &q), IkStatus::kOk);
    EXPECT_NEAR(q[1] + q[2], 0.5 * kPi, 1e-9) << "limb " << i;
    EXPECT_NEAR(mode.stroke_centre_B_m(i).z(), ground, 1e-12);
    // Beside the hip (same x), outside it.
    EXPECT_NEAR(mode.stroke_centre_B_m(i).x(), p.limbs[i].hip_pos_B_m.x(), 1e-12);
    EXPECT_GT(std::abs(mode.stroke_centre_B_m(i).y()), std::abs(p.limbs[i].hip_pos_B_m.y()) + 0.2);
  }
}

TEST(CasterMode, RefusesToSitWhileMovingOrTilted) {
  const RobotModel& p = alphred::testing::DefaultRobot();
  const CasterMode mode(p);
  hal::SensorFrame sensors;
  BodyState state;
  state.valid = true;
  state.p_WB_m = Vec3(0, 0, 0.4);
  ControlInput in;
  in.sensors = &sensors;
  in.state = &state;
  const char* why = "";
  EXPECT_TRUE(mode.CanEnter(in, &why));
  state.v_WB_mps = Vec3(0.5, 0, 0);
  EXPECT_FALSE(mode.CanEnter(in, &why));
  EXPECT_NE(std::string(why).find("moving"), std::string::npos) << why;
  state.v_WB_mps.setZero();
  state.q_WB = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitX()));
  EXPECT_FALSE(mode.CanEnter(in, &why));
  EXPECT_NE(std::string(why).find("level"), std::string::npos) << why;
}

// A non-finite estimate: the mode writes a finite damping sit (no position hold, no
// feed-forward), says kSafeStand and reports kFailed with the reason.
TEST(CasterMode, NonFiniteInputFallsBackToAFiniteDampingSit) {
  const RobotModel& p = alphred::testing::DefaultRobot();
  CasterRig rig(p, CasterRigConfig{});
  rig.RunFor(0.3, Velocity(0, 0));
  rig.Start();
  rig.RunFor(1.0, Velocity(0, 0));
  ControlInput in = rig.LastInput();
  BodyState bad = *in.state;
  bad.v_WB_mps.x() = std::numeric_limits<double>::quiet_NaN();
  in.state = &bad;
  hal::JointCommand out;
  out.q_des_rad.setConstant(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(rig.mutable_mode().Update(in, out), ControlStatus::kSafeStand);
  EXPECT_TRUE(out.q_des_rad.allFinite() && out.qd_des_radps.allFinite() && out.tau_ff_nm.allFinite());
  EXPECT_EQ(out.kp_nm_per_rad.maxCoeff(), 0.0);
  EXPECT_GT(out.kd_nms_per_rad.minCoeff(), 0.0);
  EXPECT_EQ(out.tau_ff_nm.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(rig.mode().progress().phase, ModePhase::kFailed);
  EXPECT_NE(std::string(rig.mode().progress().reason).find("non-finite"), std::string::npos);
  EXPECT_TRUE(rig.mode().stats().safe_stand);
}

// Robustness (issue 12: "robust, not tuned"): the acceptance run over seeds, ground
// frictions, speeds and turn directions, with the hold rate of each criterion. Not part of
// the suite (a minute of simulation); run it with
//   build/tests/behavior/caster_mode_test --gtest_also_run_disabled_tests --gtest_filter='*Sweep*'
TEST(CasterMode, DISABLED_SweepSeedsFrictionsSpeedsAndTurns) {
  struct Count { int held = 0, runs = 0; };
  Count speed, turn, stop, rise, contact;
  for (const unsigned seed : {1u, 2u, 3u}) {
    for (const double friction : {0.4, 0.7, 1.0}) {
      for (const double vx : {1.0, 2.1}) {
        for (const double yaw_rate : {0.5, -0.5}) {
          CasterRigConfig c;
          c.seed = seed;
          c.friction = friction;
          const RollResult r = RunRoll(c, vx, yaw_rate);
          auto count = [](Count& k, bool ok) { k.held += ok ? 1 : 0; ++k.runs; };
          count(speed, r.mean_speed_3s_mps >= vx);
          count(turn, std::abs(r.turn_rad - std::copysign(0.5 * kPi, yaw_rate)) <= 10.0 * kPi / 180.0);
          count(stop, r.stop_distance_m <= 2.0);
          count(rise, r.final_phase == ModePhase::kDone);
          count(contact, !r.body_touched);
        }
      }
    }
  }
  std::printf("hold rates: mean speed >= command %d/%d, turn 90 +- 10 deg %d/%d, stop <= 2 m %d/%d, "
              "rise to omni %d/%d, no body contact %d/%d\n",
              speed.held, speed.runs, turn.held, turn.runs, stop.held, stop.runs, rise.held, rise.runs,
              contact.held, contact.runs);
}

}  // namespace
}  // namespace alphred

// PronkMode (behavior/pronk_mode.h) on a robot that stands still with every switch closed,
// started in the mode (ActivateInMode: the dynamic stance, no repositioning): its stages in
// order with their end conditions up to the exit's repositioning, the pronk's expectation
// (all four feet together), the command ramp against its closed form, the entry
// precondition, and the failure paths (the stance strategy's safe stand, a legged controller
// that is not the MPC). The repositioning (FootReposition) and the physics of the hop are
// tests/behavior/pronk_scenario_test.cc's, on MuJoCo.
#include "behavior/pronk_mode.h"

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "../testing/default_robot.h"
#include "control/locomotion_controller.h"
#include "core/config_error.h"
#include "core/so3.h"
#include "model/leg_kinematics.h"

namespace alphred {
namespace {

constexpr double kDt = 1.0 / 700.0;   // the controller's rate (runtime/stack.cc)

// A stance strategy whose wish for the safe stand the test sets. Named "mpc": the mode takes
// only the MPC's locomotion controller, and this stands in for it.
class FakeStance final : public StanceStrategy {
 public:
  const char* name() const override { return name_; }
  const char* name_ = "mpc";
  void Compute(const LocomotionState&, std::array<Vec3, kNumLimbs>* tau_nm) override {
    for (Vec3& t : *tau_nm) t.setZero();
  }
  bool wants_safe_stand() const override { return *safe_stand; }
  void Reset() override { *safe_stand = false; }
  bool* safe_stand = nullptr;
};

// The robot in the dynamic stance, at rest, every foot down.
struct StillRobot {
  StillRobot() {
    const RobotModel& m = testing::DefaultRobot();
    const ModePose& pose = m.mode_pose(ModePoseId::kDynamic);
    for (int i = 0; i < kNumLimbs; ++i) {
      Vec3 q;
      m.kinematics().InverseKinematics(i, pose.foot_pos_B_m[i], &q);
      sensors.q_rad.segment<3>(3 * i) = q;
      sensors.contact[i] = true;
    }
    state.p_WB_m = Vec3(0, 0, pose.base_height_m);
    state.valid = true;
  }
  ControlInput At(double t_s) {
    sensors.t_s = state.t_s = t_s;
    ControlInput in;
    in.t_s = t_s;
    in.sensors = &sensors;
    in.state = &state;
    in.contacts = &contacts;
    in.command.velocity = command;
    return in;
  }
  hal::SensorFrame sensors;
  BodyState state;
  ContactReport contacts;
  VelocityCommand command;
};

struct Fixture {
  explicit Fixture(const char* stance_name = "mpc") {
    auto stance = std::make_unique<FakeStance>();
    stance->safe_stand = &safe_stand;
    stance->name_ = stance_name;
    LocomotionConfig loco;
    loco.pose = ModePoseId::kDynamic;
    auto legged = std::make_unique<LocomotionController>(testing::DefaultRobot(), loco, std::move(stance));
    mode = std::make_unique<PronkMode>(testing::DefaultRobot(), std::move(legged), config);
    mode->Configure(ControllerContext{});
  }
  // Runs cycles until `until` says stop or t_end; returns the time reached.
  double RunUntil(double t_end, const std::function<bool()>& until) {
    for (; t < t_end; t += kDt) {
      EXPECT_NE(mode->Update(robot.At(t), out), ControlStatus::kInactive);
      t_last = t;
      EXPECT_TRUE(out.tau_ff_nm.allFinite());
      if (until()) return t;
    }
    return t;
  }
  PronkConfig config;
  bool safe_stand = false;
  std::unique_ptr<PronkMode> mode;
  StillRobot robot;
  hal::JointCommand out;
  double t = 0.0;
  double t_last = 0.0;   // the last cycle run
};

TEST(PronkMode, StagesRunInOrderWithTheirEndConditions) {
  Fixture f;
  f.mode->ActivateInMode(f.robot.At(0.0));
  EXPECT_EQ(f.mode->stage(), PronkMode::Stage::kSettleIn);
  EXPECT_EQ(f.mode->progress().phase, ModePhase::kEntering);
  EXPECT_TRUE(std::isnan(f.mode->progress().support_margin_m));
  // Settles for settle_s, then hops on the pronk schedule that starts then.
  const double t_hop = f.RunUntil(2.0, [&] { return f.mode->stage() == PronkMode::Stage::kHopping; });
  EXPECT_NEAR(t_hop, f.config.settle_s, kDt);
  EXPECT_EQ(f.mode->progress().phase, ModePhase::kActive);
  EXPECT_EQ(f.mode->schedule().gait(), GaitType::kPronk);
  EXPECT_NEAR(f.mode->schedule().start_s(), f.config.settle_s, 1e-12);
  // Two hops, then the exit request: it stops at the next mid-stance (every foot is down on
  // this robot), then stands until at rest for settle_s.
  f.RunUntil(t_hop + 2 * (f.config.stance_s + f.config.flight_s) + 0.05, [] { return false; });
  f.mode->RequestExit();
  const double t_request = f.t;
  const double t_stop = f.RunUntil(10.0, [&] { return f.mode->stage() == PronkMode::Stage::kSettleOut; });
  EXPECT_EQ(f.mode->progress().phase, ModePhase::kExiting);
  EXPECT_EQ(f.mode->schedule().gait(), GaitType::kStand);
  const double period = f.config.stance_s + f.config.flight_s;
  const double in_cycle = std::fmod(t_stop - f.config.settle_s, period);
  EXPECT_NEAR(in_cycle, f.config.stance_s / 2, 2 * kDt);   // the first mid-stance after the request
  EXPECT_LT(t_stop - t_request, period + kDt);
  // At rest for settle_s: the way back to omni's stance begins (FootReposition).
  const double t_exit = f.RunUntil(20.0, [&] { return f.mode->stage() == PronkMode::Stage::kExit; });
  EXPECT_NEAR(t_exit - t_stop, f.config.settle_s, kDt);
  EXPECT_EQ(f.mode->progress().phase, ModePhase::kExiting);
  EXPECT_FALSE(std::isnan(f.mode->progress().support_margin_m));   // the reposition measures it
  EXPECT_STREQ(f.mode->progress().reason, "");
}

TEST(PronkMode, ExpectsAllFourFeetTogether) {
  Fixture f;
  f.mode->ActivateInMode(f.robot.At(0.0));
  ContactExpectation e;
  f.mode->Expect(0.2, &e);   // settling: standing
  for (const FootExpectation& foot : e.feet) {
    EXPECT_TRUE(foot.scheduled_stance);
    EXPECT_TRUE(std::isinf(foot.elapsed_s));
  }
  // The first flight: from settle_s + T_s for T_f.
  const double t_flight = f.config.settle_s + f.config.stance_s + f.config.flight_s / 2;
  f.mode->Expect(t_flight, &e);
  for (const FootExpectation& foot : e.feet) {
    EXPECT_FALSE(foot.scheduled_stance);
    EXPECT_NEAR(foot.elapsed_s, f.config.flight_s / 2, 1e-9);
  }
  f.mode->Expect(t_flight + f.config.flight_s, &e);   // the next stance
  for (const FootExpectation& foot : e.feet) EXPECT_TRUE(foot.scheduled_stance);
}

TEST(PronkMode, RampsTheCommandAtItsAcceleration) {
  Fixture f;
  f.robot.command.vx_mps = 1.0;
  f.robot.command.yaw_rate_radps = -0.04;
  f.mode->ActivateInMode(f.robot.At(0.0));
  // Settling: the command is held at zero.
  f.RunUntil(f.config.settle_s - kDt, [] { return false; });
  EXPECT_EQ(f.mode->ramped_command().vx_mps, 0.0);
  const double t0 = f.RunUntil(2.0, [&] { return f.mode->stage() == PronkMode::Stage::kHopping; });
  f.RunUntil(t0 + 0.4, [] { return false; });
  // v(t) = min(a (t - t0), v_cmd) per component, t0 the first hopping cycle (its own target
  // is still the settle's zero).
  const double elapsed = f.t_last - t0;
  EXPECT_NEAR(f.mode->ramped_command().vx_mps, f.config.max_accel_mps2 * elapsed, 1e-9);
  EXPECT_NEAR(f.mode->ramped_command().yaw_rate_radps, -0.04, 1e-12);
  // The exit ramps it back to zero before the stop.
  f.mode->RequestExit();
  f.RunUntil(20.0, [&] { return f.mode->stage() == PronkMode::Stage::kSettleOut; });
  EXPECT_EQ(f.mode->ramped_command().vx_mps, 0.0);
  EXPECT_EQ(f.mode->ramped_command().yaw_rate_radps, 0.0);
}

TEST(PronkMode, OnlyTheMpcPronks) {
  Fixture f("pd");
  const char* why = "unset";
  EXPECT_FALSE(f.mode->CanEnter(f.robot.At(0.0), &why));
  EXPECT_STREQ(why, "pronk: needs controller: mpc (the MPC plans the flight)");
  // Started in the mode anyway: it stands and says why.
  f.mode->ActivateInMode(f.robot.At(0.0));
  EXPECT_EQ(f.mode->Update(f.robot.At(0.0), f.out), ControlStatus::kSafeStand);
  EXPECT_EQ(f.mode->progress().phase, ModePhase::kFailed);
  EXPECT_STREQ(f.mode->progress().reason, why);
  EXPECT_EQ(f.mode->schedule().gait(), GaitType::kStand);
  EXPECT_TRUE(f.out.tau_ff_nm.allFinite());
}

TEST(PronkMode, EntryNeedsALevelBodyOnFourFeet) {
  Fixture f;
  const char* why = "unset";
  EXPECT_TRUE(f.mode->CanEnter(f.robot.At(0.0), &why));
  EXPECT_STREQ(why, "");
  f.robot.state.q_WB = Quat(Eigen::AngleAxisd(PronkMode::kMaxEntryTilt_rad + 0.01, Vec3::UnitY()));
  EXPECT_FALSE(f.mode->CanEnter(f.robot.At(0.0), &why));
  EXPECT_STREQ(why, "pronk: the body is not level (|roll| or |pitch| above 0.1 rad)");
  f.robot.state.q_WB = Quat(Eigen::AngleAxisd(PronkMode::kMaxEntryTilt_rad - 0.01, Vec3::UnitX()));
  EXPECT_TRUE(f.mode->CanEnter(f.robot.At(0.0), &why));
  f.robot.contacts.contact[2] = false;
  EXPECT_FALSE(f.mode->CanEnter(f.robot.At(0.0), &why));
  EXPECT_STREQ(why, "pronk: a foot is not on the ground");
}

TEST(PronkMode, ASafeStandOfTheStanceStrategyFailsTheMode) {
  Fixture f;
  f.mode->ActivateInMode(f.robot.At(0.0));
  f.RunUntil(0.7, [] { return false; });
  f.safe_stand = true;
  EXPECT_EQ(f.mode->Update(f.robot.At(f.t), f.out), ControlStatus::kSafeStand);
  EXPECT_EQ(f.mode->stage(), PronkMode::Stage::kSafe);
  EXPECT_EQ(f.mode->progress().phase, ModePhase::kFailed);
  EXPECT_STREQ(f.mode->progress().reason, "pronk: the MPC gave up (safe stand)");
  EXPECT_EQ(f.out.mode, hal::CommandMode::kPositionPd);   // the damping stand
  EXPECT_TRUE(f.out.q_des_rad.allFinite());
  // A reset mode starts afresh.
  f.mode->Reset();
  EXPECT_EQ(f.mode->Update(f.robot.At(f.t), f.out), ControlStatus::kInactive);
  f.mode->ActivateInMode(f.robot.At(f.t));
  EXPECT_EQ(f.mode->stage(), PronkMode::Stage::kSettleIn);
  EXPECT_EQ(f.mode->Update(f.robot.At(f.t + kDt), f.out), ControlStatus::kRunning);
}

TEST(PronkMode, BadConfigIsNamed) {
  PronkConfig c;
  c.flight_s = 0.0;
  try {
    Validate(c);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "pronk: flight_s: must be a finite value > 0, got 0.000000");
  }
  c = PronkConfig{};
  c.settle_s = -1;
  EXPECT_THROW(Validate(c), ConfigError);
  EXPECT_NO_THROW(Validate(PronkConfig{}));
}

}  // namespace
}  // namespace alphred

// The controller lifecycle (control/controller.h): nothing is commanded before Activate();
// a safe stand latches until Reset(), and a reset controller can be activated and run again.
#include <gtest/gtest.h>

#include <memory>

#include "control/locomotion_controller.h"
#include "control/stand_controller.h"
#include "core/config_error.h"
#include "gait/gait_schedule.h"
#include "model/leg_kinematics.h"

namespace alphred {
namespace {

const RobotModel& Params() {
  static const RobotModel params = LoadRobotModel(ALPHRED_SOURCE_DIR "/robots/alphred2");
  return params;
}

// A stance strategy whose wish for the safe stand the test sets; it counts its resets.
class SwitchableStance final : public StanceStrategy {
 public:
  const char* name() const override { return "switchable"; }
  void Compute(const LocomotionState&, std::array<Vec3, kNumLimbs>* tau_nm) override {
    for (Vec3& t : *tau_nm) t.setZero();
  }
  bool wants_safe_stand() const override { return want_safe_stand; }
  void Reset() override {
    ++resets;
    want_safe_stand = false;
  }
  bool want_safe_stand = false;
  int resets = 0;
};

// The robot standing in the dynamic stance, every foot on the ground.
struct Standing {
  Standing() {
    const ModePose& pose = Params().mode_pose(ModePoseId::kDynamic);
    const LegKinematics& kin = Params().kinematics();
    for (int i = 0; i < kNumLimbs; ++i) {
      Vec3 q;
      kin.InverseKinematics(i, pose.foot_pos_B_m[i], &q);
      sensors.q_rad.segment<3>(3 * i) = q;
      sensors.contact[i] = true;
    }
    state.p_WB_m = Vec3(0, 0, pose.base_height_m);
    state.valid = true;
  }
  ControlInput At(double t_s) {
    sensors.t_s = t_s;
    state.t_s = t_s;
    ControlInput in;
    in.t_s = t_s;
    in.sensors = &sensors;
    in.state = &state;
    in.contacts = &contacts;
    return in;
  }
  hal::SensorFrame sensors;
  BodyState state;
  ContactReport contacts;
};

TEST(ControllerLifecycle, StandControllerCommandsNothingBeforeActivate) {
  StandController stand(Params(), ModePoseId::kOmni);
  Standing robot;
  hal::JointCommand out;
  out.tau_ff_nm.setConstant(7.0);
  EXPECT_FALSE(stand.active());
  EXPECT_EQ(stand.Update(robot.At(0.0), out), ControlStatus::kInactive);
  EXPECT_EQ(out.tau_ff_nm.minCoeff(), 7.0);   // untouched
  stand.Activate(robot.At(0.0));
  EXPECT_EQ(stand.Update(robot.At(0.0), out), ControlStatus::kRunning);
  EXPECT_TRUE(out.tau_ff_nm.allFinite() && out.q_des_rad.allFinite() && out.kp_nm_per_rad.allFinite());
  stand.Deactivate();
  EXPECT_EQ(stand.Update(robot.At(0.01), out), ControlStatus::kInactive);
}

TEST(ControllerLifecycle, ASafeStandLatchesUntilReset) {
  auto stance = std::make_unique<SwitchableStance>();
  SwitchableStance* strategy = stance.get();
  LocomotionConfig config;
  LocomotionController loco(Params(), config, std::move(stance));
  const GaitSchedule schedule(GaitType::kTrot, Params().roles, 0.25, 0.25, 0.3);
  Mailbox<SupportState> support;
  ControllerContext context;
  context.schedule = &schedule;
  context.support = &support;
  loco.Configure(context);
  Standing robot;
  hal::JointCommand out;
  loco.Activate(robot.At(0.0));
  EXPECT_EQ(loco.Update(robot.At(0.0), out), ControlStatus::kRunning);
  EXPECT_EQ(support.sequence(), 1u);   // every cycle reports its support
  EXPECT_FALSE(loco.stats().safe_stand);

  strategy->want_safe_stand = true;
  robot.sensors.q_rad[1] += 0.05;   // the joints where the stand begins
  const JointVector q_hold = robot.sensors.q_rad;
  EXPECT_EQ(loco.Update(robot.At(0.001), out), ControlStatus::kSafeStand);
  EXPECT_TRUE(loco.stats().safe_stand);
  EXPECT_EQ(out.mode, hal::CommandMode::kPositionPd);
  EXPECT_EQ((out.q_des_rad - q_hold).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(out.kp_nm_per_rad.maxCoeff(), config.damping_kp_nm_per_rad);
  EXPECT_EQ(out.tau_ff_nm.cwiseAbs().maxCoeff(), 0.0);

  // The strategy recovers, the stand stays: it is latched.
  strategy->want_safe_stand = false;
  robot.sensors.q_rad[1] -= 0.05;
  EXPECT_EQ(loco.Update(robot.At(0.002), out), ControlStatus::kSafeStand);
  EXPECT_EQ((out.q_des_rad - q_hold).cwiseAbs().maxCoeff(), 0.0);

  // Reset leaves it: inactive until activated, then running on the strategy again.
  loco.Reset();
  EXPECT_EQ(strategy->resets, 1);
  EXPECT_FALSE(loco.active());
  EXPECT_FALSE(loco.stats().safe_stand);
  EXPECT_EQ(loco.Update(robot.At(0.003), out), ControlStatus::kInactive);
  loco.Activate(robot.At(0.003));
  EXPECT_EQ(loco.Update(robot.At(0.003), out), ControlStatus::kRunning);
  EXPECT_FALSE(loco.stats().safe_stand);
  EXPECT_EQ(out.mode, hal::CommandMode::kTorque);
}

TEST(ControllerLifecycle, LocomotionNeedsASchedule) {
  LocomotionController loco(Params(), LocomotionConfig{}, std::make_unique<SwitchableStance>());
  EXPECT_THROW(loco.Configure(ControllerContext{}), ConfigError);
}

}  // namespace
}  // namespace alphred

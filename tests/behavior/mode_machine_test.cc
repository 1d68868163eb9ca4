// The mode machine's routing, preconditions and failure paths against scripted modes: each
// fake mode's phases are set by the test, so every expectation below is the machine's rule
// (behavior/mode_machine.h), not a physics outcome.
#include "behavior/mode_machine.h"

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "../testing/default_robot.h"

namespace alphred {
namespace {

// A hub that counts its activations and writes a recognisable command.
class FakeHub final : public Controller {
 public:
  const char* name() const override { return "hub"; }
  void Activate(const ControlInput&) override {
    active_ = true;
    ++activations;
  }
  void Reset() override { active_ = false; }
  ControlStatus Update(const ControlInput& in, hal::JointCommand& out) override {
    if (!active_) return ControlStatus::kInactive;
    out.q_des_rad.setConstant(1.0);
    last_velocity = in.command.velocity;
    return ControlStatus::kRunning;
  }
  const BodyReference& reference() const override { return reference_; }
  int activations = 0;
  VelocityCommand last_velocity;

 private:
  BodyReference reference_;
};

// A mode whose entry and exit each take `steps` cycles, unless told to fail.
class FakeMode final : public ModeBehavior {
 public:
  FakeMode(LocomotionMode m, double value) : mode_(m), value_(value) {}
  const char* name() const override { return "fake"; }
  LocomotionMode mode() const override { return mode_; }
  bool CanEnter(const ControlInput&, const char** why) const override {
    if (!can_enter) *why = "fake precondition";
    return can_enter;
  }
  void Activate(const ControlInput&) override {
    active_ = true;
    phase_ = ModePhase::kEntering;
    count_ = 0;
    ++entries;
  }
  void ActivateInMode(const ControlInput&) override {
    active_ = true;
    phase_ = ModePhase::kActive;
  }
  void RequestExit() override {
    if (phase_ == ModePhase::kActive) {
      phase_ = ModePhase::kExiting;
      count_ = 0;
    }
    ++exits;
  }
  void Reset() override { active_ = false; }
  ControlStatus Update(const ControlInput& in, hal::JointCommand& out) override {
    out.q_des_rad.setConstant(value_);
    last_velocity = in.command.velocity;
    if (phase_ == ModePhase::kEntering && ++count_ >= steps) phase_ = fail_entry ? ModePhase::kFailed : ModePhase::kActive;
    else if (phase_ == ModePhase::kExiting && ++count_ >= steps) phase_ = ModePhase::kDone;
    return phase_ == ModePhase::kFailed && safe_stand ? ControlStatus::kSafeStand : ControlStatus::kRunning;
  }
  ModeProgress progress() const override {
    ModeProgress p;
    p.phase = phase_;
    if (phase_ == ModePhase::kFailed) p.reason = "fake failure";
    if (phase_ == ModePhase::kEntering) p.support_margin_m = 0.05 - 0.001 * count_;
    return p;
  }
  void Expect(double, ContactExpectation* out) const override {
    for (auto& f : out->feet) f.scheduled_stance = false;
  }
  const BodyReference& reference() const override { return reference_; }

  bool can_enter = true, fail_entry = false, safe_stand = false;
  int steps = 5, entries = 0, exits = 0;
  VelocityCommand last_velocity;

 private:
  LocomotionMode mode_;
  double value_;
  ModePhase phase_ = ModePhase::kDone;
  int count_ = 0;
  BodyReference reference_;
};

struct Rig {
  explicit Rig(MachineState start = MachineState::kOmni, std::size_t capacity = 16, GaitType gait = GaitType::kStand) {
    BehaviorConfig bc;
    bc.gait.name = gait;
    bc.roles = testing::DefaultRobot().roles;
    behavior = std::make_unique<Behavior>(bc);
    ModeSet set;
    auto h = std::make_unique<FakeHub>();
    hub = h.get();
    set.omni = std::move(h);
    for (LocomotionMode m : {LocomotionMode::kDynamic, LocomotionMode::kCaster, LocomotionMode::kBiped}) {
      auto f = std::make_unique<FakeMode>(m, 10.0 + static_cast<int>(m));
      mode[static_cast<int>(m)] = f.get();
      set.modes[static_cast<int>(m)] = std::move(f);
    }
    ModeMachineStart st;
    st.state = start;
    st.capacity = capacity;
    machine = std::make_unique<ModeMachine>(std::move(set), behavior.get(), ControllerContext{}, st, config);
    for (auto& c : contacts.contact) c = true;
  }
  // One control cycle at 1 kHz; `request` makes a mode request this cycle.
  ControlStatus Step(const LocomotionMode* request = nullptr) {
    t += 0.001;
    MachineInput in;
    in.control.t_s = t;
    in.control.sensors = &sensors;
    in.control.state = &state;
    in.control.contacts = &contacts;
    in.control.command.velocity = velocity;
    if (request) in.control.command.mode = ModeRequest{true, *request};
    in.estimator_settled = settled;
    return machine->Update(in, out);
  }
  void Run(int cycles) {
    for (int k = 0; k < cycles; ++k) Step();
  }
  FakeMode& Mode(LocomotionMode m) { return *mode[static_cast<int>(m)]; }

  ModeMachineConfig config;
  VelocityCommand velocity{0.5, 0.0, 0.0};   // the user's, every cycle
  std::unique_ptr<Behavior> behavior;
  FakeHub* hub = nullptr;
  std::array<FakeMode*, kNumLocomotionModes> mode{};
  std::unique_ptr<ModeMachine> machine;
  hal::SensorFrame sensors;
  BodyState state;
  ContactReport contacts;
  hal::JointCommand out;
  bool settled = true;
  double t = 0.0;
};

TEST(ModeMachine, StartsInOmniOnTheHub) {
  Rig r(MachineState::kOmni, 16, GaitType::kTrot);
  r.Run(3);
  EXPECT_EQ(r.machine->state(), MachineState::kOmni);
  EXPECT_EQ(r.hub->activations, 1);
  EXPECT_EQ(r.out.q_des_rad[0], 1.0);
  EXPECT_DOUBLE_EQ(r.hub->last_velocity.vx_mps, 0.5);   // no goal: the user's velocity
  EXPECT_EQ(r.machine->transitions_size(), 0);
}

TEST(ModeMachine, EntersAModeFromOmniAndRecordsTheTransition) {
  Rig r;
  r.Run(400);   // settle_s in omni
  const LocomotionMode biped = LocomotionMode::kBiped;
  r.Step(&biped);
  EXPECT_EQ(r.machine->state(), MachineState::kBiped);
  EXPECT_DOUBLE_EQ(r.Mode(biped).last_velocity.vx_mps, 0.0);   // transitions at rest
  r.Run(10);
  ASSERT_EQ(r.machine->transitions_size(), 1);
  const TransitionRecord& tr = r.machine->transitions()[0];
  EXPECT_EQ(tr.from, MachineState::kOmni);
  EXPECT_EQ(tr.to, MachineState::kBiped);
  EXPECT_TRUE(tr.ok);
  // The fake's margin falls by 1 mm a cycle over its 5 entry cycles: the minimum seen.
  EXPECT_NEAR(tr.min_support_margin_m, 0.05 - 0.001 * 4, 1e-12);
  EXPECT_DOUBLE_EQ(r.Mode(biped).last_velocity.vx_mps, 0.5);   // in the mode: the user's again
  EXPECT_EQ(r.out.q_des_rad[0], 10.0 + static_cast<int>(biped));
}

TEST(ModeMachine, AChangeBetweenTwoModesGoesThroughOmni) {
  Rig r;
  r.Run(400);
  const LocomotionMode caster = LocomotionMode::kCaster, biped = LocomotionMode::kBiped;
  r.Step(&caster);
  r.Run(20);
  ASSERT_EQ(r.machine->state(), MachineState::kCaster);
  r.Step(&biped);
  r.Run(1000);
  ASSERT_EQ(r.machine->state(), MachineState::kBiped);
  ASSERT_EQ(r.machine->transitions_size(), 3);
  const auto& t = r.machine->transitions();
  EXPECT_EQ(t[1].from, MachineState::kCaster);
  EXPECT_EQ(t[1].to, MachineState::kOmni);
  EXPECT_EQ(t[2].from, MachineState::kOmni);
  EXPECT_EQ(t[2].to, MachineState::kBiped);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(t[i].ok) << i;
  // The omni stop on the way lasts at least settle_s.
  EXPECT_GE(t[2].t_start_s - t[1].t_end_s, r.config.settle_s - 1e-9);
  ASSERT_EQ(r.machine->timeline_size(), 4);   // omni, caster, omni, biped
  EXPECT_EQ(r.machine->timeline()[2].mode, MachineState::kOmni);
  EXPECT_DOUBLE_EQ(r.machine->timeline()[2].t_enter_s, t[1].t_end_s);
  EXPECT_EQ(r.hub->activations, 2);
}

TEST(ModeMachine, ARequestWhoseEstimatorIsNotSettledIsRefusedAndTheRobotStaysInOmni) {
  Rig r(MachineState::kOmni, 16, GaitType::kTrot);
  r.settled = false;
  r.Run(400);
  const LocomotionMode biped = LocomotionMode::kBiped;
  r.Step(&biped);
  const double t_request = r.t;
  r.Run(static_cast<int>(1000 * r.config.request_timeout_s) + 10);
  EXPECT_EQ(r.machine->state(), MachineState::kOmni);
  EXPECT_EQ(r.Mode(biped).entries, 0);
  ASSERT_EQ(r.machine->transitions_size(), 1);
  const TransitionRecord& tr = r.machine->transitions()[0];
  EXPECT_FALSE(tr.ok);
  EXPECT_STREQ(tr.reason, "the state estimator is not settled");
  EXPECT_DOUBLE_EQ(tr.t_start_s, t_request);
  EXPECT_NEAR(tr.t_end_s - tr.t_start_s, r.config.request_timeout_s, 0.0015);
  EXPECT_DOUBLE_EQ(r.hub->last_velocity.vx_mps, 0.5);   // refused: the user's velocity again
}

// A refused request leaves the robot in omni under the user's velocity: never more than the
// broad stance can do (omni_velocity_limit.h), so a caster speed cannot walk it off its feet.
TEST(ModeMachine, AfterARefusalOmniOnTheStandGaitHoldsStillUnderAnyVelocity) {
  Rig r;   // the stand gait: no foot steps
  r.settled = false;
  r.Run(400);
  const LocomotionMode caster = LocomotionMode::kCaster;
  r.Step(&caster);
  r.velocity = VelocityCommand{2.1, 0.0, 0.5};
  r.Run(static_cast<int>(1000 * r.config.request_timeout_s) + 10);
  ASSERT_EQ(r.machine->transitions_size(), 1);
  EXPECT_FALSE(r.machine->transitions()[0].ok);
  EXPECT_EQ(r.machine->state(), MachineState::kOmni);
  EXPECT_EQ(r.hub->last_velocity.vx_mps, 0.0);
  EXPECT_EQ(r.hub->last_velocity.vy_mps, 0.0);
  EXPECT_EQ(r.hub->last_velocity.yaw_rate_radps, 0.0);
}

TEST(ModeMachine, OmniSteppingIsLimitedToItsSpeedWithTheUsersDirection) {
  Rig r(MachineState::kOmni, 16, GaitType::kTrot);
  r.velocity = VelocityCommand{1.5, -2.0, -3.0};   // 2.5 m/s, direction (0.6, -0.8)
  r.Run(50);
  const OmniVelocityLimit& lim = r.config.omni_limit;
  EXPECT_NEAR(r.hub->last_velocity.vx_mps, 0.6 * lim.max_speed_mps, 1e-12);
  EXPECT_NEAR(r.hub->last_velocity.vy_mps, -0.8 * lim.max_speed_mps, 1e-12);
  EXPECT_EQ(r.hub->last_velocity.yaw_rate_radps, -lim.max_yaw_rate_radps);
  r.velocity = VelocityCommand{0.3, 0.4, 0.2};   // within: untouched
  r.Step();
  EXPECT_EQ(r.hub->last_velocity.vx_mps, 0.3);
  EXPECT_EQ(r.hub->last_velocity.vy_mps, 0.4);
  EXPECT_EQ(r.hub->last_velocity.yaw_rate_radps, 0.2);
}

TEST(ModeMachine, InAModeTheUsersVelocityIsTheModesToLimit) {
  Rig r;
  r.velocity = VelocityCommand{2.1, 0.0, 0.0};
  const LocomotionMode caster = LocomotionMode::kCaster;
  r.Run(400);
  r.Step(&caster);
  r.Run(20);
  ASSERT_EQ(r.machine->state(), MachineState::kCaster);
  EXPECT_EQ(r.Mode(caster).last_velocity.vx_mps, 2.1);   // caster rolls at 2.1 m/s (D 2.1)
}

TEST(ModeMachine, EachCommonPreconditionAndTheModesOwnAreReported) {
  struct Case {
    const char* reason;
    void (*spoil)(Rig&);
  };
  const Case cases[] = {
      {"not all four feet are on the ground", [](Rig& r) { r.contacts.contact[2] = false; }},
      {"the body is not at rest", [](Rig& r) { r.state.v_WB_mps = Vec3(0.2, 0.0, 0.0); }},
      {"fake precondition", [](Rig& r) { r.Mode(LocomotionMode::kDynamic).can_enter = false; }},
  };
  for (const Case& c : cases) {
    Rig r;
    r.Run(400);
    c.spoil(r);
    const LocomotionMode dynamic = LocomotionMode::kDynamic;
    r.Step(&dynamic);
    r.Run(static_cast<int>(1000 * r.config.request_timeout_s) + 10);
    EXPECT_EQ(r.machine->state(), MachineState::kOmni) << c.reason;
    ASSERT_EQ(r.machine->transitions_size(), 1) << c.reason;
    EXPECT_STREQ(r.machine->transitions()[0].reason, c.reason);
  }
}

TEST(ModeMachine, APreconditionThatHoldsWithinTheTimeoutLetsTheEntryGo) {
  Rig r;
  r.Run(400);
  r.state.v_WB_mps = Vec3(0.2, 0.0, 0.0);
  const LocomotionMode dynamic = LocomotionMode::kDynamic;
  r.Step(&dynamic);
  r.Run(500);
  EXPECT_EQ(r.machine->state(), MachineState::kOmni);
  r.state.v_WB_mps.setZero();   // comes to rest
  r.Run(20);
  EXPECT_EQ(r.machine->state(), MachineState::kDynamic);
  ASSERT_EQ(r.machine->transitions_size(), 1);
  EXPECT_TRUE(r.machine->transitions()[0].ok);
}

TEST(ModeMachine, AFailedEntryBackInOmnisStanceReturnsToOmni) {
  Rig r;
  r.Run(400);
  r.Mode(LocomotionMode::kBiped).fail_entry = true;
  const LocomotionMode biped = LocomotionMode::kBiped;
  r.Step(&biped);
  r.Run(20);
  EXPECT_EQ(r.machine->state(), MachineState::kOmni);
  ASSERT_EQ(r.machine->transitions_size(), 1);
  EXPECT_FALSE(r.machine->transitions()[0].ok);
  EXPECT_STREQ(r.machine->transitions()[0].reason, "fake failure");
  EXPECT_EQ(r.out.q_des_rad[0], 1.0);   // the hub commands again
}

TEST(ModeMachine, AFailedEntryInItsOwnSafeStandIsKeptAndLaterRequestsAreRefused) {
  Rig r;
  r.Run(400);
  FakeMode& biped_mode = r.Mode(LocomotionMode::kBiped);
  biped_mode.fail_entry = true;
  biped_mode.safe_stand = true;
  const LocomotionMode biped = LocomotionMode::kBiped, dynamic = LocomotionMode::kDynamic;
  r.Step(&biped);
  r.Run(20);
  EXPECT_EQ(r.machine->state(), MachineState::kBiped);
  EXPECT_EQ(r.Step(), ControlStatus::kSafeStand);
  r.Step(&dynamic);
  r.Run(10);
  ASSERT_EQ(r.machine->transitions_size(), 2);
  EXPECT_STREQ(r.machine->transitions()[1].reason, "in a safe stand after a failed transition");
  EXPECT_EQ(r.Mode(dynamic).entries, 0);
}

TEST(ModeMachine, StartingInAModeLeavesItThroughOmni) {
  Rig r(MachineState::kDynamic);
  r.Run(10);
  EXPECT_EQ(r.machine->state(), MachineState::kDynamic);
  EXPECT_EQ(r.Mode(LocomotionMode::kDynamic).entries, 0);   // performed from the first cycle
  const LocomotionMode omni = LocomotionMode::kOmni;
  r.Step(&omni);
  r.Run(20);
  EXPECT_EQ(r.machine->state(), MachineState::kOmni);
  ASSERT_EQ(r.machine->transitions_size(), 1);
  EXPECT_EQ(r.machine->transitions()[0].from, MachineState::kDynamic);
  EXPECT_TRUE(r.machine->transitions()[0].ok);
  EXPECT_EQ(r.Mode(LocomotionMode::kDynamic).exits, 1);
}

TEST(ModeMachine, TheExpectationIsTheBehavioursInOmniAndTheModesInAMode) {
  Rig r;
  r.Run(400);
  ContactExpectation e;
  r.machine->Expect(r.t, &e);
  EXPECT_TRUE(e.feet[0].scheduled_stance);   // the stand schedule
  const LocomotionMode caster = LocomotionMode::kCaster;
  r.Step(&caster);
  r.machine->Expect(r.t, &e);
  EXPECT_FALSE(e.feet[0].scheduled_stance);   // the fake's
}

TEST(ModeMachine, RecordsPastTheCapacityAreCountedNotWritten) {
  Rig r(MachineState::kOmni, 4);
  r.Run(400);
  const LocomotionMode caster = LocomotionMode::kCaster, omni = LocomotionMode::kOmni;
  for (int k = 0; k < 6; ++k) {
    r.Step(&caster);
    r.Run(400);
    r.Step(&omni);
    r.Run(400);
  }
  EXPECT_EQ(r.machine->transitions_size(), 4);
  EXPECT_EQ(r.machine->timeline_size(), 4);
  EXPECT_EQ(r.machine->dropped_records(), (12 - 4) + (13 - 4));   // 12 transitions, 13 intervals, 4 of each kept
}

TEST(ModeMachine, TheReportClosesWhatIsOpenAtTheEnd) {
  Rig r;
  r.Run(400);
  r.Mode(LocomotionMode::kBiped).steps = 1000000;   // never finishes its entry
  const LocomotionMode biped = LocomotionMode::kBiped;
  r.Step(&biped);
  r.Run(10);
  std::vector<ModeInterval> timeline;
  std::vector<TransitionRecord> transitions;
  r.machine->Report(9.0, &timeline, &transitions);
  ASSERT_EQ(transitions.size(), 1u);
  EXPECT_FALSE(transitions[0].ok);
  EXPECT_STREQ(transitions[0].reason, "not completed by the end of the run");
  EXPECT_DOUBLE_EQ(transitions[0].t_end_s, 9.0);
  ASSERT_EQ(timeline.size(), 2u);
  EXPECT_DOUBLE_EQ(timeline[1].t_exit_s, 9.0);
}

TEST(ModeMachine, AGaitRequestRestartsTheScheduleWithALead) {
  Rig r;
  r.Run(400);
  MachineInput in;
  r.t += 0.001;
  in.control.t_s = r.t;
  in.control.sensors = &r.sensors;
  in.control.state = &r.state;
  in.control.contacts = &r.contacts;
  in.control.command.gait = GaitRequest{true, GaitType::kTrot, 0.2, 0.3};
  in.estimator_settled = true;
  r.machine->Update(in, r.out);
  const GaitSchedule& s = r.behavior->schedule();
  EXPECT_EQ(s.gait(), GaitType::kTrot);
  EXPECT_DOUBLE_EQ(s.stance_s(), 0.2);
  EXPECT_DOUBLE_EQ(s.swing_s(), 0.3);
  EXPECT_DOUBLE_EQ(s.start_s(), r.t + r.config.gait_lead_s);
  // A mode request stands the gait down at once ...
  const LocomotionMode caster = LocomotionMode::kCaster;
  r.Mode(caster).can_enter = false;
  r.Step(&caster);
  EXPECT_EQ(r.behavior->schedule().gait(), GaitType::kStand);
  // ... and a refusal in omni brings it back.
  r.Run(static_cast<int>(1000 * r.config.request_timeout_s) + 10);
  ASSERT_EQ(r.machine->transitions_size(), 1);
  EXPECT_FALSE(r.machine->transitions()[0].ok);
  EXPECT_EQ(r.behavior->schedule().gait(), GaitType::kTrot);
  EXPECT_DOUBLE_EQ(r.behavior->schedule().stance_s(), 0.2);
}

}  // namespace
}  // namespace alphred

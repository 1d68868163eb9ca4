// One test per edge of D Fig. 4.1 (as listed in limb_state_machine.h), plus the 5 ms
// touchdown debounce, the 60 % rule, the early-liftoff threshold and the 1.5 cm hold point.
#include "control/limb_state_machine.h"

#include <gtest/gtest.h>

#include "tolerances.h"

namespace alphred {
namespace {

constexpr double kDt = 0.001;   // the 1 kHz motor loop

class LimbFsmTest : public ::testing::Test {
 protected:
  // Starts in `state` at t = 0 with the foot at p_.
  void Start(LimbState state, double swing_s = 0.25) {
    t_ = 0.0;
    fsm_.Reset(state, t_, p_, swing_s);
    ASSERT_EQ(fsm_.state(), state);
  }
  // One update at t_ + kDt (s1: des & sw, s2: !des & sw, s3: des & !sw, s4: !des & !sw).
  LimbState Step(bool desired, bool contact) {
    t_ += kDt;
    in_.t_s = t_;
    in_.desired_contact = desired;
    in_.contact = contact;
    in_.p_WF_m = p_;
    return fsm_.Update(in_).state;
  }
  LimbState StepFor(double duration_s, bool desired, bool contact) {
    LimbState s = fsm_.state();
    const int n = static_cast<int>(duration_s / kDt + 0.5);
    for (int k = 0; k < n; ++k) s = Step(desired, contact);
    return s;
  }
  // Into TD from SW with a rising edge.
  void TouchDown(bool desired) {
    Start(LimbState::kSwing);
    ASSERT_EQ(Step(desired, true), LimbState::kTouchdown);
  }

  LimbStateMachine fsm_;
  LimbInput in_;
  Vec3 p_ = Vec3(0.4, 0.2, 0.02);
  double t_ = 0.0;
};

constexpr bool kDes = true, kSw = true, kNo = false;

TEST(LimbState, Names) {
  EXPECT_STREQ(ToString(LimbState::kEarlyLiftoff), "early_liftoff");
  EXPECT_STREQ(ShortName(LimbState::kLateTouchdown), "LTD");
  EXPECT_STREQ(ShortName(LimbState::kEarlyTouchdown), "ETD");
}

// --- ST ---
TEST_F(LimbFsmTest, StanceHoldsOnS1) {
  Start(LimbState::kStance);
  EXPECT_EQ(StepFor(0.1, kDes, kSw), LimbState::kStance);
  EXPECT_TRUE(fsm_.output().stance_owned);
}
TEST_F(LimbFsmTest, StanceLiftsOffOnS2) {
  Start(LimbState::kStance);
  EXPECT_EQ(Step(kNo, kSw), LimbState::kLiftoff);
  EXPECT_FALSE(fsm_.output().stance_owned);
}
TEST_F(LimbFsmTest, StanceLiftsOffOnS4) {
  Start(LimbState::kStance);
  EXPECT_EQ(Step(kNo, kNo), LimbState::kLiftoff);
}
TEST_F(LimbFsmTest, StanceGoesToEarlyLiftoffOnASteadyS3) {
  Start(LimbState::kStance);
  EXPECT_EQ(StepFor(0.05, kDes, kSw), LimbState::kStance);    // past the bounce window
  EXPECT_EQ(StepFor(0.003, kDes, kNo), LimbState::kStance);   // a 3 ms blip is ignored
  EXPECT_EQ(Step(kDes, kSw), LimbState::kStance);
  EXPECT_EQ(StepFor(0.005, kDes, kNo), LimbState::kStance);   // low since the 1st of these 5 steps: 4 ms
  EXPECT_EQ(Step(kDes, kNo), LimbState::kEarlyLiftoff);       // 5 ms
}
TEST_F(LimbFsmTest, StanceGoesToEarlyLiftoffAtOnceWithoutTheLossDebounce) {
  LimbStateMachineConfig c;
  c.contact_loss_debounce_s = 0.0;   // D's behaviour
  fsm_ = LimbStateMachine(c);
  Start(LimbState::kStance);
  EXPECT_EQ(StepFor(0.05, kDes, kSw), LimbState::kStance);   // seen in this stance, past the bounce window
  EXPECT_EQ(Step(kDes, kNo), LimbState::kEarlyLiftoff);
}
TEST_F(LimbFsmTest, ResetStanceThatNeverSawItsSwitchReachesDown) {
  // A robot started (or set down) in the air: s3 before any contact is a late touchdown.
  LimbStateMachineConfig c;
  c.contact_loss_debounce_s = 0.0;
  fsm_ = LimbStateMachine(c);
  Start(LimbState::kStance);
  EXPECT_EQ(Step(kDes, kNo), LimbState::kLateTouchdown);
  EXPECT_FALSE(fsm_.output().stance_owned);
}
TEST_F(LimbFsmTest, StanceGoesToEarlyLiftoffWhenTheFootMovesFasterThan2_5TimesTheCommand) {
  Start(LimbState::kStance);
  in_.desired_speed_mps = 0.6;                 // threshold 1.5 m/s
  in_.v_WF_mps = Vec3(1.49, 0.0, 0.0);
  EXPECT_EQ(Step(kDes, kSw), LimbState::kStance);
  in_.v_WF_mps = Vec3(1.5, 0.0, -0.25);        // |v| = 1.52, not dropping
  EXPECT_EQ(Step(kDes, kSw), LimbState::kEarlyLiftoff);
}
TEST_F(LimbFsmTest, StandingStillTheEarlyLiftoffFloorApplies) {
  Start(LimbState::kStance);
  in_.desired_speed_mps = 0.0;                 // floor 0.4 m/s -> threshold 1.0 m/s
  in_.v_WF_mps = Vec3(0.0, 0.7, 0.0);
  EXPECT_EQ(Step(kDes, kSw), LimbState::kStance);
  in_.v_WF_mps = Vec3(0.0, 1.01, 0.0);
  EXPECT_EQ(Step(kDes, kSw), LimbState::kEarlyLiftoff);
}
TEST_F(LimbFsmTest, ASlipDoesNotLiftAFootTheBodyNeeds) {
  Start(LimbState::kStance);
  in_.desired_speed_mps = 0.0;                 // threshold 1.0 m/s
  in_.v_WF_mps = Vec3(0.0, 1.5, 0.0);
  in_.slip_liftoff_allowed = false;            // the support guard needs this foot
  EXPECT_EQ(StepFor(0.02, kDes, kSw), LimbState::kStance);
  in_.slip_liftoff_allowed = true;
  EXPECT_EQ(Step(kDes, kSw), LimbState::kEarlyLiftoff);
}

// --- LO ---
TEST_F(LimbFsmTest, LiftoffBecomesSwingAt60PercentAndNotBefore) {
  Start(LimbState::kStance);
  in_.time_to_touchdown_s = 0.25;
  ASSERT_EQ(Step(kNo, kNo), LimbState::kLiftoff);   // t = 1 ms, swing of 0.25 s until 0.251
  // Foot pressed on an obstacle on the way up (s2): stays LO, no early touchdown.
  EXPECT_EQ(StepFor(0.100, kNo, kSw), LimbState::kLiftoff);
  EXPECT_EQ(StepFor(0.049, kNo, kNo), LimbState::kLiftoff);   // elapsed 0.149 s: 59.6 %
  EXPECT_EQ(Step(kNo, kNo), LimbState::kSwing);               // elapsed 0.150 s: 60 %
  EXPECT_NEAR(fsm_.output().swing_phase, 0.6, test::kExactTol);
}
TEST_F(LimbFsmTest, LiftoffGoesToTouchdownOnS1) {
  Start(LimbState::kLiftoff);
  EXPECT_EQ(Step(kDes, kSw), LimbState::kTouchdown);
}
TEST_F(LimbFsmTest, LiftoffGoesToLateTouchdownOnS3) {
  Start(LimbState::kLiftoff);
  EXPECT_EQ(Step(kDes, kNo), LimbState::kLateTouchdown);
}

// --- SW ---
TEST_F(LimbFsmTest, SwingStaysOnS4) {
  Start(LimbState::kSwing);
  EXPECT_EQ(StepFor(0.05, kNo, kNo), LimbState::kSwing);
}
TEST_F(LimbFsmTest, SwingGoesToTouchdownOnS2) {
  Start(LimbState::kSwing);
  EXPECT_EQ(Step(kNo, kSw), LimbState::kTouchdown);
}
TEST_F(LimbFsmTest, SwingGoesToTouchdownOnS1) {
  Start(LimbState::kSwing);
  EXPECT_EQ(Step(kDes, kSw), LimbState::kTouchdown);
}
TEST_F(LimbFsmTest, SwingGoesToLateTouchdownOnS3) {
  Start(LimbState::kSwing);
  EXPECT_EQ(Step(kDes, kNo), LimbState::kLateTouchdown);
}

// --- TD: the 5 ms debounce ---
TEST_F(LimbFsmTest, TouchdownWaits5msOfSteadyContactThenStance) {
  TouchDown(kDes);
  EXPECT_TRUE(fsm_.output().low_impedance);
  EXPECT_FALSE(fsm_.output().stance_owned);
  EXPECT_EQ(StepFor(0.004, kDes, kSw), LimbState::kTouchdown);   // 4 ms
  EXPECT_EQ(Step(kDes, kSw), LimbState::kStance);                // 5 ms
  EXPECT_TRUE(fsm_.output().stance_owned);
}
TEST_F(LimbFsmTest, TouchdownDebounceRestartsOnChatter) {
  TouchDown(kDes);
  EXPECT_EQ(StepFor(0.002, kDes, kSw), LimbState::kTouchdown);
  EXPECT_EQ(Step(kDes, kNo), LimbState::kTouchdown);   // bounce
  EXPECT_EQ(Step(kDes, kSw), LimbState::kTouchdown);   // high again: the 5 ms restart here
  EXPECT_EQ(StepFor(0.004, kDes, kSw), LimbState::kTouchdown);
  EXPECT_EQ(Step(kDes, kSw), LimbState::kStance);
}
TEST_F(LimbFsmTest, TouchdownBecomesEarlyTouchdownWhenTheScheduleStillSaysSwing) {
  TouchDown(kNo);
  EXPECT_EQ(StepFor(0.004, kNo, kSw), LimbState::kTouchdown);
  EXPECT_EQ(Step(kNo, kSw), LimbState::kEarlyTouchdown);
  EXPECT_TRUE(fsm_.output().stance_owned);
}
TEST_F(LimbFsmTest, TouchdownReturnsToSwingOnASteadyLowReading) {
  TouchDown(kNo);
  EXPECT_EQ(StepFor(0.005, kNo, kNo), LimbState::kTouchdown);   // low for 4 ms
  EXPECT_EQ(Step(kNo, kNo), LimbState::kSwing);                 // 5 ms
}

// --- ETD ---
TEST_F(LimbFsmTest, EarlyTouchdownHoldsOnS2) {
  Start(LimbState::kEarlyTouchdown);
  EXPECT_EQ(StepFor(0.05, kNo, kSw), LimbState::kEarlyTouchdown);
}
TEST_F(LimbFsmTest, EarlyTouchdownBecomesStanceOnS1) {
  Start(LimbState::kEarlyTouchdown);
  EXPECT_EQ(Step(kDes, kSw), LimbState::kStance);
}
TEST_F(LimbFsmTest, EarlyTouchdownReturnsToSwingOnASteadyS4) {
  Start(LimbState::kEarlyTouchdown);
  EXPECT_EQ(StepFor(0.005, kNo, kNo), LimbState::kEarlyTouchdown);   // 4 ms low
  EXPECT_EQ(Step(kNo, kNo), LimbState::kSwing);
}
TEST_F(LimbFsmTest, EarlyTouchdownGoesToEarlyLiftoffOnASteadyS3) {
  Start(LimbState::kEarlyTouchdown);
  EXPECT_EQ(StepFor(0.05, kNo, kSw), LimbState::kEarlyTouchdown);   // loaded, past the bounce window
  EXPECT_EQ(StepFor(0.005, kDes, kNo), LimbState::kEarlyTouchdown);
  EXPECT_EQ(Step(kDes, kNo), LimbState::kEarlyLiftoff);
}
// D 4.1.1: the speed transition is the stance state's alone. A foot that has just landed
// early is still decelerating from its swing (after a push, at well over the threshold).
TEST_F(LimbFsmTest, EarlyTouchdownHasNoSpeedTest) {
  Start(LimbState::kEarlyTouchdown);
  in_.v_WF_mps = Vec3(1.8, 0.0, 0.0);   // 1.8x the standing threshold
  EXPECT_EQ(StepFor(0.02, kNo, kSw), LimbState::kEarlyTouchdown);
  // The same reading in ST is a slip.
  Start(LimbState::kStance);
  EXPECT_EQ(Step(kDes, kSw), LimbState::kEarlyLiftoff);
}

// Beyond D: a stance foot sliding off a block edge slips and drops; it reaches down (LTD)
// where it fell instead of lifting off.
TEST_F(LimbFsmTest, StanceFootThatSlipsWhileDroppingReachesDown) {
  Start(LimbState::kStance);
  in_.v_WF_mps = Vec3(1.2, 0.0, -0.6);   // over the slip threshold, moving down
  EXPECT_EQ(Step(kDes, kSw), LimbState::kLateTouchdown);
  Start(LimbState::kStance);
  in_.v_WF_mps = Vec3(1.2, 0.0, -0.1);   // a slip on the level
  EXPECT_EQ(Step(kDes, kSw), LimbState::kEarlyLiftoff);
}
TEST_F(LimbFsmTest, StanceFootThatLosesContactWhileDroppingReachesDown) {
  Start(LimbState::kStance);
  ASSERT_EQ(StepFor(0.06, kDes, kSw), LimbState::kStance);   // past the bounce window
  in_.v_WF_mps = Vec3(0.0, 0.0, -0.5);
  EXPECT_EQ(StepFor(0.005, kDes, kNo), LimbState::kStance);
  EXPECT_EQ(Step(kDes, kNo), LimbState::kLateTouchdown);
}

// --- bounces: a contact lost right after TD accepted it was never established ---
TEST_F(LimbFsmTest, StanceThatBouncesOffRightAfterTouchdownReachesDown) {
  TouchDown(kDes);
  ASSERT_EQ(StepFor(0.005, kDes, kSw), LimbState::kStance);   // TD passed on the impact, t = 6 ms
  EXPECT_EQ(StepFor(0.005, kDes, kNo), LimbState::kStance);   // off the ground again
  EXPECT_EQ(Step(kDes, kNo), LimbState::kLateTouchdown);      // 5 ms low, 6 ms after ST: a bounce
  EXPECT_EQ(Step(kDes, kSw), LimbState::kTouchdown);          // lands again
}
TEST_F(LimbFsmTest, EarlyTouchdownThatBouncesOffReachesDownOnceContactIsDesired) {
  TouchDown(kNo);
  ASSERT_EQ(StepFor(0.005, kNo, kSw), LimbState::kEarlyTouchdown);
  EXPECT_EQ(StepFor(0.010, kDes, kNo), LimbState::kLateTouchdown);
}
TEST_F(LimbFsmTest, TheBounceWindowRunsFromTheTouchdownNotFromEtdToSt) {
  TouchDown(kNo);
  ASSERT_EQ(StepFor(0.005, kNo, kSw), LimbState::kEarlyTouchdown);   // landed at t = 6 ms
  ASSERT_EQ(StepFor(0.040, kNo, kSw), LimbState::kEarlyTouchdown);
  ASSERT_EQ(Step(kDes, kSw), LimbState::kStance);                    // t = 47 ms, same contact
  EXPECT_EQ(StepFor(0.010, kDes, kSw), LimbState::kStance);
  // Lost at 58 ms, confirmed at 63 ms: 57 ms after landing (not 16 ms after ST): a real loss.
  EXPECT_EQ(StepFor(0.006, kDes, kNo), LimbState::kEarlyLiftoff);
}
TEST_F(LimbFsmTest, WithoutTheBounceWindowALossAfterTouchdownIsAnEarlyLiftoff) {
  LimbStateMachineConfig c;
  c.bounce_window_s = 0.0;   // D's behaviour
  fsm_ = LimbStateMachine(c);
  TouchDown(kDes);
  ASSERT_EQ(StepFor(0.005, kDes, kSw), LimbState::kStance);
  EXPECT_EQ(StepFor(0.006, kDes, kNo), LimbState::kEarlyLiftoff);
}

// --- LTD ---
TEST_F(LimbFsmTest, LateTouchdownHoldsXYAndReachesDown) {
  Start(LimbState::kSwing);
  p_ = Vec3(0.5, 0.25, 0.03);
  ASSERT_EQ(Step(kDes, kNo), LimbState::kLateTouchdown);   // entered at t = 1 ms at p_
  EXPECT_EQ(StepFor(0.1, kDes, kNo), LimbState::kLateTouchdown);
  const SwingSample& tgt = fsm_.output().target_W;
  EXPECT_NEAR(tgt.p_m.x(), 0.5, test::kExactTol);
  EXPECT_NEAR(tgt.p_m.y(), 0.25, test::kExactTol);
  EXPECT_NEAR(tgt.p_m.z(), 0.03 - 0.3 * 0.1, 1e-9);        // 0.3 m/s for 0.1 s
  EXPECT_NEAR(tgt.v_mps.z(), -0.3, test::kExactTol);
  EXPECT_EQ(StepFor(0.5, kDes, kNo), LimbState::kLateTouchdown);
  EXPECT_NEAR(fsm_.output().target_W.p_m.z(), 0.03 - 0.1, 1e-9);   // at most 0.1 m down
  EXPECT_EQ(fsm_.output().target_W.v_mps.z(), 0.0);
}
TEST_F(LimbFsmTest, LateTouchdownGoesToTouchdownOnS1) {
  Start(LimbState::kLateTouchdown);
  EXPECT_EQ(Step(kDes, kSw), LimbState::kTouchdown);
}
TEST_F(LimbFsmTest, LateTouchdownGoesToLiftoffOnS2AndS4) {
  Start(LimbState::kLateTouchdown);
  EXPECT_EQ(Step(kNo, kNo), LimbState::kLiftoff);
  Start(LimbState::kLateTouchdown);
  EXPECT_EQ(Step(kNo, kSw), LimbState::kLiftoff);
}

// --- ELO ---
TEST_F(LimbFsmTest, EarlyLiftoffHoldsWhileContactIsDesiredEvenOnATouchdown) {
  Start(LimbState::kEarlyLiftoff);
  const Vec3 entry = p_;
  EXPECT_EQ(StepFor(0.02, kDes, kNo), LimbState::kEarlyLiftoff);
  p_ += Vec3(0.02, 0.0, -0.01);
  EXPECT_EQ(StepFor(0.02, kDes, kSw), LimbState::kEarlyLiftoff);   // touchdown ignored
  EXPECT_FALSE(fsm_.output().stance_owned);
  EXPECT_LE((fsm_.output().target_W.p_m - entry).norm(), test::kExactTol);   // entry point held
  EXPECT_EQ(fsm_.output().target_W.v_mps.norm(), 0.0);
}
TEST_F(LimbFsmTest, EarlyLiftoffGoesToLiftoffWhenTheScheduleSaysSwing) {
  Start(LimbState::kEarlyLiftoff);
  EXPECT_EQ(Step(kNo, kSw), LimbState::kLiftoff);
  Start(LimbState::kEarlyLiftoff);
  EXPECT_EQ(Step(kNo, kNo), LimbState::kLiftoff);
}

// --- targets ---
TEST_F(LimbFsmTest, HoldPointIs1_5cmBelowTheTouchdownPoint) {
  Start(LimbState::kSwing);
  p_ = Vec3(0.61, -0.22, 0.035);
  ASSERT_EQ(Step(kDes, kSw), LimbState::kTouchdown);
  const Vec3 hold = p_ - Vec3(0.0, 0.0, 0.015);
  EXPECT_LE((fsm_.output().target_W.p_m - hold).norm(), test::kExactTol);
  EXPECT_LE((fsm_.output().p_touchdown_W_m - p_).norm(), test::kExactTol);
  p_ += Vec3(0.0, 0.0, -0.01);   // the foot sinks in: the hold point stays with the touchdown
  EXPECT_EQ(StepFor(0.005, kDes, kSw), LimbState::kStance);
  EXPECT_LE((fsm_.output().target_W.p_m - hold).norm(), test::kExactTol);
}
TEST_F(LimbFsmTest, SwingTargetRunsFromTheLiftoffPointToTheFootholdByTheScheduledTouchdown) {
  Start(LimbState::kStance);
  in_.foothold_W_m = Vec3(0.55, 0.2, 0.02);
  in_.time_to_touchdown_s = 0.2;
  ASSERT_EQ(Step(kNo, kNo), LimbState::kLiftoff);   // t = 1 ms
  SwingTrajectory expected;
  expected.p_initial_m = p_;
  expected.p_final_m = in_.foothold_W_m;
  expected.duration_s = 0.2;
  expected.step_height_m = fsm_.config().step_height_m;
  in_.time_to_touchdown_s = 0.1;   // later schedule values do not re-time this swing
  StepFor(0.08, kNo, kNo);
  const SwingSample want = expected.Evaluate(0.08);
  EXPECT_LE((fsm_.output().target_W.p_m - want.p_m).norm(), 1e-9);
  EXPECT_LE((fsm_.output().target_W.v_mps - want.v_mps).norm(), 1e-9);
  EXPECT_LE((fsm_.output().target_W.a_mps2 - want.a_mps2).norm(), 1e-6);
  // A re-planned foothold moves the end point.
  in_.foothold_W_m = Vec3(0.6, 0.21, 0.02);
  EXPECT_EQ(StepFor(0.12, kNo, kNo), LimbState::kSwing);
  EXPECT_LE((fsm_.output().target_W.p_m - in_.foothold_W_m).norm(), test::kExactTol);
}

TEST_F(LimbFsmTest, ANominalStepGoesThroughStLoSwTdSt) {
  Start(LimbState::kStance);
  in_.time_to_touchdown_s = 0.25;
  EXPECT_EQ(Step(kNo, kSw), LimbState::kLiftoff);   // scheduled liftoff, switch still high
  EXPECT_EQ(StepFor(0.01, kNo, kNo), LimbState::kLiftoff);
  EXPECT_EQ(StepFor(0.20, kNo, kNo), LimbState::kSwing);
  EXPECT_EQ(StepFor(0.04, kDes, kNo), LimbState::kLateTouchdown);   // schedule says down before the foot is
  EXPECT_EQ(Step(kDes, kSw), LimbState::kTouchdown);
  EXPECT_EQ(StepFor(0.005, kDes, kSw), LimbState::kStance);
}

}  // namespace
}  // namespace alphred

// RepositionSequence's legs on a kinematic plant: the joints are where FootReposition commands
// them, the body where its reference puts it, and a foot reads contact when its centre is on
// the ground (z = 0, or nothing inside a hole). So each expectation is the sequence's rule
// (behavior/reposition_sequence.h) on top of the primitive's geometry, without physics: the
// feet end where the target pose puts them, a hole under a target foothold fails the step
// ("the foot found no ground"), the foot goes back, and the leg that follows is the one the
// rule names. The primitive in closed loop on MuJoCo: quasi_static_transition_test.cc.
#include "behavior/reposition_sequence.h"

#include <cmath>

#include <gtest/gtest.h>

#include "../testing/default_robot.h"
#include "core/so3.h"

namespace alphred {
namespace {

class KinematicPlant {
 public:
  explicit KinematicPlant(const RobotModel& model) : kin_(model.kinematics()) {
    const ModePose& omni = model.mode_pose(ModePoseId::kOmni);
    state_.p_WB_m = Vec3(0.0, 0.0, omni.base_height_m);
    state_.valid = true;
    for (int i = 0; i < kNumLimbs; ++i) {
      Vec3 q;
      kin_.InverseKinematics(i, omni.foot_pos_B_m[i], &q);
      sensors_.q_rad.segment<3>(3 * i) = q;
    }
    ground_z_m_ = FootW(0).z();   // every omni foot centre is on the ground
    Sense();
  }
  // A hole of radius r around (x, y) in the world: no ground there.
  void AddHole(const Vec2& xy, double r) {
    hole_xy_ = xy;
    hole_r_m_ = r;
  }
  ControlInput Input() const {
    ControlInput in;
    in.t_s = t_s_;
    in.sensors = &sensors_;
    in.state = &state_;
    in.contacts = &contacts_;
    return in;
  }
  // The command takes effect: joints at q_des, the body at the primitive's reference.
  void Apply(const hal::JointCommand& out, const BodyReference& ref) {
    t_s_ += 0.001;
    sensors_.q_rad = out.q_des_rad;
    state_.p_WB_m = ref.p_WB_m;
    state_.q_WB = Quat(RotationFromRollPitchYaw(ref.rpy_rad.x(), ref.rpy_rad.y(), ref.rpy_rad.z()));
    Sense();
  }
  Vec3 FootW(int i) const {
    return state_.p_WB_m + state_.q_WB.toRotationMatrix() * kin_.FootPosition(i, sensors_.q_rad.segment<3>(3 * i));
  }
  double t_s() const { return t_s_; }

 private:
  void Sense() {
    for (int i = 0; i < kNumLimbs; ++i) {
      const Vec3 p = FootW(i);
      const bool over_hole = hole_r_m_ > 0.0 && (p.head<2>() - hole_xy_).norm() < hole_r_m_;
      const bool down = !over_hole && p.z() <= ground_z_m_ + 1e-4;
      sensors_.contact[i] = down;
      contacts_.contact[i] = down;
      contacts_.switch_closed[i] = down;
    }
    state_.t_s = t_s_;
    sensors_.t_s = t_s_;
  }

  const LegKinematics& kin_;
  double t_s_ = 0.0;
  hal::SensorFrame sensors_;
  BodyState state_;
  ContactReport contacts_;
  double ground_z_m_ = 0.0;
  Vec2 hole_xy_ = Vec2::Zero();
  double hole_r_m_ = 0.0;
};

struct Rig {
  Rig() : model(testing::DefaultRobot()), plant(model), sequence(model) {}
  // Runs until the leg is one of the end legs or `max_s` passes; returns the last leg.
  RepositionLeg RunToEnd(double max_s = 30.0) {
    const double t_end = plant.t_s() + max_s;
    RepositionLeg leg = sequence.leg();
    while (plant.t_s() < t_end) {
      leg = sequence.Update(plant.Input(), out);
      seen[static_cast<int>(leg)] = true;
      if (leg == RepositionLeg::kEntered || leg == RepositionLeg::kExited || leg == RepositionLeg::kReturned ||
          leg == RepositionLeg::kSafe)
        return leg;
      plant.Apply(out, sequence.reposition().reference());
    }
    return leg;
  }
  // Every foot within `tol` of where `pose` puts it about the body, in the horizontal.
  void ExpectFeetAt(const ModePose& pose, double tol) const {
    for (int i = 0; i < kNumLimbs; ++i) {   // the body keeps its heading (yaw 0) throughout
      if (!pose.stance[i]) continue;
      const Vec3 p_B = plant.FootW(i) - plant.Input().state->p_WB_m;
      EXPECT_NEAR(p_B.x(), pose.foot_pos_B_m[i].x(), tol) << "foot " << i;
      EXPECT_NEAR(p_B.y(), pose.foot_pos_B_m[i].y(), tol) << "foot " << i;
    }
  }
  const RobotModel& model;
  KinematicPlant plant;
  RepositionSequence sequence;
  hal::JointCommand out;
  bool seen[9] = {};
};

TEST(RepositionSequence, EntersAndExitsThroughItsLegsAndEndsInEachPose) {
  Rig r;
  const ModePose& omni = r.model.mode_pose(ModePoseId::kOmni);
  const ModePose& dynamic = r.model.mode_pose(ModePoseId::kDynamic);
  EXPECT_EQ(r.sequence.leg(), RepositionLeg::kIdle);
  EXPECT_FALSE(r.sequence.repositioning());
  r.sequence.Enter(r.plant.Input(), dynamic, omni);
  EXPECT_EQ(r.sequence.leg(), RepositionLeg::kEnter);
  EXPECT_EQ(PhaseOf(r.sequence.leg()), ModePhase::kEntering);
  EXPECT_EQ(r.RunToEnd(), RepositionLeg::kEntered);
  EXPECT_FALSE(r.sequence.repositioning());
  EXPECT_STREQ(r.sequence.reason(), "");
  r.ExpectFeetAt(dynamic, 0.01);   // FootReposition's skip distance
  EXPECT_GT(r.sequence.reposition().min_support_margin_m(), 0.0);
  r.sequence.Exit(r.plant.Input(), omni);
  EXPECT_EQ(PhaseOf(r.sequence.leg()), ModePhase::kExiting);
  EXPECT_EQ(r.RunToEnd(), RepositionLeg::kExited);
  EXPECT_EQ(PhaseOf(r.sequence.leg()), ModePhase::kDone);
  r.ExpectFeetAt(omni, 0.01);
  EXPECT_FALSE(r.seen[static_cast<int>(RepositionLeg::kReturn)]);
  EXPECT_FALSE(r.seen[static_cast<int>(RepositionLeg::kExitRetry)]);
}

// The first foot to step finds no ground at its dynamic foothold: the step fails, the foot
// goes back onto the ground it came from, and the sequence returns to the home pose and ends
// failed, with the step's reason.
TEST(RepositionSequence, AFailedEntryStepReturnsHomeAndFailsSayingWhy) {
  Rig r;
  const ModePose& omni = r.model.mode_pose(ModePoseId::kOmni);
  const ModePose& dynamic = r.model.mode_pose(ModePoseId::kDynamic);
  r.plant.AddHole(dynamic.foot_pos_B_m[0].head<2>(), 0.03);
  r.sequence.Enter(r.plant.Input(), dynamic, omni);
  EXPECT_EQ(r.RunToEnd(), RepositionLeg::kReturned);
  EXPECT_TRUE(r.seen[static_cast<int>(RepositionLeg::kReturn)]);
  EXPECT_STREQ(r.sequence.reason(), "the foot found no ground");
  EXPECT_EQ(PhaseOf(r.sequence.leg()), ModePhase::kFailed);
  r.ExpectFeetAt(omni, 0.01);
  for (int i = 0; i < kNumLimbs; ++i) EXPECT_TRUE(r.plant.Input().contacts->contact[i]) << "foot " << i;
}

// A hole under an omni foothold on the way back: the exit fails, is retried once from the
// recovered stance, fails again at the same hole, and holds the recovered stand (kSafe).
TEST(RepositionSequence, AnExitThatFailsTwiceHoldsItsRecoveredStand) {
  Rig r;
  const ModePose& omni = r.model.mode_pose(ModePoseId::kOmni);
  const ModePose& dynamic = r.model.mode_pose(ModePoseId::kDynamic);
  r.sequence.Enter(r.plant.Input(), dynamic, omni);
  ASSERT_EQ(r.RunToEnd(), RepositionLeg::kEntered);
  r.plant.AddHole(omni.foot_pos_B_m[0].head<2>(), 0.03);
  r.sequence.Exit(r.plant.Input(), omni);
  EXPECT_EQ(r.RunToEnd(), RepositionLeg::kSafe);
  EXPECT_TRUE(r.seen[static_cast<int>(RepositionLeg::kExitRetry)]);
  EXPECT_STREQ(r.sequence.reason(), "the foot found no ground");
  EXPECT_EQ(PhaseOf(r.sequence.leg()), ModePhase::kFailed);
  // kSafe holds: further cycles stay there, four feet down.
  for (int k = 0; k < 500; ++k) {
    EXPECT_EQ(r.sequence.Update(r.plant.Input(), r.out), RepositionLeg::kSafe);
    r.plant.Apply(r.out, r.sequence.reposition().reference());
  }
  for (int i = 0; i < kNumLimbs; ++i) EXPECT_TRUE(r.plant.Input().contacts->contact[i]) << "foot " << i;
}

TEST(RepositionSequence, EveryLegHasANameAndAMachinePhase) {
  EXPECT_STREQ(ToString(RepositionLeg::kExitRetry), "exit_retry");
  EXPECT_EQ(PhaseOf(RepositionLeg::kEntered), ModePhase::kActive);
  EXPECT_EQ(PhaseOf(RepositionLeg::kReturn), ModePhase::kExiting);
  EXPECT_EQ(PhaseOf(RepositionLeg::kReturned), ModePhase::kFailed);
  EXPECT_EQ(PhaseOf(RepositionLeg::kSafe), ModePhase::kFailed);
}

}  // namespace
}  // namespace alphred

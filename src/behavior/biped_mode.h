// BipedMode: D 2.1's bipedal mode, "the structural wings on two opposing limbs are commanded
// into the down position, creating a large enough support polygon for the robot to balance
// on the two limbs. The remaining two limbs are then lifted off the ground and can be used
// for dual manipulation tasks" (D 2.1, D 5.1: with the wings down "the foot acts like a
// 24.5 cm bar"). A ModeBehavior (behavior/mode_behavior.h), entered from omni's stance:
//
//   entering  wings down on the biped stance pair (RobotModel roles.biped_stance), still on
//             four feet; then each stance foot in turn steps from omni's stance to the biped
//             pose's, quasi-statically: the CoM first moves over the triangle of the three
//             other feet (to its centroid), the foot is unloaded in the balance QP, lifted,
//             carried and lowered until its switch closes, and loaded again; then the CoM
//             moves to the middle of the two bars, the free pair is unloaded and lifted to
//             the biped pose.
//   active    balance on the two bars (bar_balance.h: each bar's line contact as its two end
//             points in a balance QP, with a CoM / attitude PD); the free limbs move through
//             their workspace on smooth periodic targets (their dynamics reach the body as
//             disturbances, as D 4.3 treats swing legs without (4.26)); the body height
//             follows SetBodyHeight() within the legs' range, rate-limited.
//   exiting   the free limbs come down to omni's footholds and are loaded, each stance foot
//             steps back to omni's stance (the same quasi-static step), wings up, and the
//             body settles at omni's height: kDone.
// Every cycle reports the CoM's margin inside the support polygon (the contact points of the
// loaded feet, behavior/support_polygon.h). A step that cannot find its foothold (no switch
// closing within reach) fails the mode: it holds the stance it has and says why.
//
// The stance legs hold the foot targets that put the body at its reference pose (IK, joint
// PD) and add the QP's contact wrench through J^T; the free and swinging legs track their
// targets with joint PD plus the feedforward of D (4.10). Update() allocates nothing.
//
// While it balances the mode takes the scenario's `pick` (D 5.3's box on a shelf:
// behavior/biped_pick_desk.h): the geometry and placement checks before any contact, each
// request's record in task(k).
#pragma once

#include <array>

#include "behavior/bar_balance.h"
#include "behavior/biped_pick_desk.h"
#include "behavior/mode_behavior.h"
#include "behavior/support_polygon.h"
#include "model/leg_dynamics.h"
#include "model/robot_model.h"

namespace alphred {

struct BipedConfig {
  double height_m = 0.40;            // body height in the mode (SetBodyHeight changes it)
  double min_height_m = 0.28;        // the legs' range with the stance feet at the biped pose
  double max_height_m = 0.56;
  double height_rate_mps = 0.05;     // how fast the body follows a new height
  double wings_s = 1.0;              // wings down / up
  double shift_s = 1.5;              // CoM moves between supports
  double load_s = 0.4;               // a foot's share of the weight ramps in / out
  double swing_s = 1.2;              // a step's lift-carry-lower
  double step_height_m = 0.06;
  double place_speed_mps = 0.05;     // the final descent until the switch closes
  double place_depth_m = 0.03;       // below the expected ground: no contact means failure
  double lift_s = 1.5;               // free limbs up to / down from the biped pose
  // The free limbs' workspace motion about the biped pose (B frame, metres, hertz).
  Vec3 free_amplitude_m = Vec3(0.08, 0.08, 0.06);
  Vec3 free_frequency_hz = Vec3(0.35, 0.25, 0.45);
  bool move_free_limbs = true;
  double min_entry_margin_m = 0.03;  // CanEnter: CoM this far inside the four feet's hull
  // A step's CoM shift stops short where a stance foot would come nearer than this to its
  // hip-yaw axis (behavior/hip_yaw_clearance.h): there the hip yaw's IK goes singular and a
  // bar foot is twisted on the ground. 90 % of the way to the three feet's centroid put the
  // hind bar 1.1 cm from its hip in the exit's first step (and the front one 0.5 cm behind
  // its hip in the entry's second). 6 cm: a 1.2 cm error across the leg's plane (the EKF's
  // heading drift over 36 s of balance, 0.04 rad at 0.3 m) is then 0.2 rad of hip yaw.
  double min_hip_radial_m = 0.06;
  double kp_stance = 40.0, kd_stance = 1.0;   // joint PD, N m/rad, N m s/rad (motor level)
  double kp_free = 60.0, kd_free = 1.5;
  BarBalanceConfig balance;
};

class BipedMode final : public ModeBehavior {
 public:
  // Throws ConfigError (robot.yaml, extras.wings) when the robot has no wings on its biped
  // stance pair.
  BipedMode(const RobotModel& model, const BipedConfig& config = {});

  const char* name() const override { return "biped"; }
  LocomotionMode mode() const override { return LocomotionMode::kBiped; }
  bool CanEnter(const ControlInput& in, const char** why) const override;
  void Activate(const ControlInput& in) override;
  void ActivateInMode(const ControlInput& in) override;
  void RequestExit() override;
  ModeProgress progress() const override { return progress_; }
  void Expect(double t_s, ContactExpectation* out) const override;
  void Reset() override;
  ControlStatus Update(const ControlInput& in, hal::JointCommand& out) override;
  const BodyReference& reference() const override { return reference_; }
  ControllerStats stats() const override;
  int task_count() const override { return picks_.count(); }
  const TaskRecord& task(int k) const override { return picks_.record(k); }
  void SaveTasks(ModeTaskState* out) const override { picks_.SaveResults(out); }
  void LoadTasks(const ModeTaskState& in) override { picks_.LoadResults(in); }
  const BipedPickDesk& picks() const { return picks_; }

  // The body height to hold in the mode, clamped to [min_height_m, max_height_m].
  void SetBodyHeight(double height_m);
  double body_height_ref_m() const { return height_ref_m_; }
  // Lowest support margin since Activate (m), and the CoM now (world).
  double min_support_margin_m() const { return min_margin_m_; }
  const Vec3& com_W_m() const { return com_W_m_; }
  const Vec3& com_ref_W_m() const { return c_ref_W_m_; }
  // The foot stepping now (-1: none yet) and whether the steps go to the biped pose.
  int step_limb() const { return step_limb_; }
  bool stepping_to_biped() const { return stepping_to_biped_; }

  enum class Phase {
    kWingsDown, kStepShift, kStepUnload, kStepSwing, kStepPlace, kStepLoad,
    kCenter, kFreeUnload, kFreeLift, kBalance,
    kFreeLower, kFreePlace, kFreeLoad, kWingsUp, kSettle, kDone, kFailed,
  };
  Phase phase() const { return phase_; }

 private:
  enum class LegRole { kStance, kSwing, kFree };
  void Enter(Phase p, double t_s);
  void BeginStep(int limb, bool to_biped, double t_s);
  void AfterSteps(double t_s);
  void Fail(const char* why, double t_s);
  void UpdatePhase(const ControlInput& in);
  void BuildContacts(const Mat3& R_WB, const JointVector& q, const std::array<double, kNumLimbs>& wing_rad);
  // Mean of the stance feet's contact centres (world), without skip_limb (-1: none).
  Vec3 ContactPointsCentroid(int skip_limb) const;
  Vec3 FootContactCentre(int limb) const;

  const RobotModel& model_;
  const LegKinematics& kin_;
  LegDynamics dynamics_;
  BipedConfig config_;
  BarBalance balance_;
  BipedPickDesk picks_;
  const ModePose& omni_;
  const ModePose& biped_;
  std::array<int, 2> stance_pair_{};
  std::array<int, 2> free_pair_{};

  Phase phase_ = Phase::kDone;
  bool exit_requested_ = false;
  double t_phase_s_ = 0.0;
  ModeProgress progress_;
  BodyReference reference_;
  int solver_failures_ = 0;

  // The reference: CoM and yaw; the phase's start and goal for smooth moves.
  Vec3 c_ref_W_m_ = Vec3::Zero(), c_from_W_m_ = Vec3::Zero(), c_to_W_m_ = Vec3::Zero();
  double yaw_ref_rad_ = 0.0;
  double height_ref_m_ = 0.40;      // SetBodyHeight's, for the balance
  double height_target_m_ = 0.40;   // the phase's goal
  double height_now_m_ = 0.40, height_from_m_ = 0.40;   // rate-limited, above ground_z_m_
  double ground_z_m_ = 0.0;         // under the feet at Activate (world z)
  double t_last_s_ = 0.0;
  double wing_ref_rad_ = 0.0;

  std::array<LegRole, kNumLimbs> role_{};
  std::array<double, kNumLimbs> load_{};         // fraction of fz_max in the balance QP
  std::array<double, kNumLimbs> load_from_{};
  LimbArray3 p_WF_hold_m_ = ZeroLimbArray3();                     // stance foot centres, world, latched
  LimbArray3 p_WF_from_m_ = ZeroLimbArray3(), p_WF_to_m_ = ZeroLimbArray3();       // a step's start and goal
  LimbArray3 p_BF_free_from_m_ = ZeroLimbArray3();                // free-limb moves' start, body frame
  LimbArray3 p_BF_free_target_m_ = ZeroLimbArray3(), a_BF_free_mps2_ = ZeroLimbArray3();
  LimbArray3 p_BF_now_m_ = ZeroLimbArray3(), p_WF_now_m_ = ZeroLimbArray3();       // measured feet this cycle
  LimbArray3 p_WF_target_m_ = ZeroLimbArray3();                   // this cycle's foot targets, world
  std::array<bool, kNumLimbs> in_support_{};     // counts in the support polygon now
  int step_limb_ = -1;
  int steps_done_ = 0;
  bool stepping_to_biped_ = true;
  double place_z_m_ = 0.0;

  Vec3 com_W_m_ = Vec3::Zero();
  double min_margin_m_ = 0.0;
  BalanceContacts contacts_;
  SupportPoints support_;
  double t_balance_start_s_ = 0.0;
};

const char* ToString(BipedMode::Phase phase);

}  // namespace alphred

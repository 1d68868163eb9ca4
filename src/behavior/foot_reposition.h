// FootReposition: the quasi-static support change of D 2.1's transitions. It takes the robot
// from the stance it stands in to a target stance (a ModePose: body-frame feet of a level
// body), one foot at a time:
//   shift   the body moves so that the CoM lies inside the triangle of the three other feet
//           with at least `margin_m` (SupportMargin, behavior/support_polygon.h);
//   lift    the foot unloads (its vertical share goes to the three others) and rises;
//   move    it travels over to its target at step height;
//   place   it descends until the foot switch or the contact stage says it is down (or fails
//           past `max_place_depth_m` below the stance feet);
//   load    its share of the weight comes back;
// then the next foot; last the body centres over the new stance at the target's height. A
// foot whose target is within `skip_distance_m` of where it stands does not step; a foot the
// target takes off the ground (stance[i] false, at most one: a tripod) lifts last and stays up;
// a foot that is up at the start is placed first.
//
// The stance is held by joint PD on inverse kinematics (as the stand controller does) in the
// support frame S latched at Start(): origin at the body's x-y and the stance feet's mean
// foot-centre height, x along the body's heading. The stance feet stay where they stood in S;
// the body's desired position c_S(t) moves; each foot's body-frame target is
// p_BF = p_SF - c_S for a level body. The feed-forward carries the weight: tau = G(q) +
// J^T R_WB^T (0, 0, -f_i), f_i the vertical shares that balance m g about the CoM (D 4.2's
// static balance: barycentric on three feet, least-norm on four).
//
// The support margin is measured every cycle from the estimate: the body origin (the MPC's
// CoM, D 4.3) against the feet that hold the ground, from the leg kinematics. A failed
// check (tilt, margin, a foot that finds no ground, a stance foot that loses the ground)
// ends the primitive with a reason; it then puts the lifted foot back where it stood (ground
// it knows) and centres the body over the four feet (recovered() once done), the safe
// four-foot stand the mode falls back on. Start() may allocate nothing either: everything is fixed size.
#pragma once

#include <array>
#include <limits>

#include "behavior/support_polygon.h"
#include "control/controller.h"
#include "model/leg_dynamics.h"
#include "model/robot_model.h"

namespace alphred {

struct FootRepositionConfig {
  double margin_m = 0.05;            // CoM inside the three-foot triangle by at least this before a lift
  // ... and by this fraction of the triangle's inradius when that is more: the foot across
  // the triangle then keeps a load its contact switch (~10 N, D 4.3.5) still reads.
  double inradius_fraction = 0.5;
  double min_margin_m = 0.0;         // fail when the measured margin drops below this with a foot up
  double shift_s = 0.8;              // body shift towards the next triangle (cosine profile)
  double lift_s = 0.3;               // unload and rise
  double move_s = 0.3;               // over to the target, at step height
  double place_speed_mps = 0.3;      // descent speed until contact
  double load_s = 0.2;               // weight back onto the placed foot
  double centre_s = 0.5;             // final centring over the new stance
  double step_height_m = 0.05;       // foot lift above the stance feet
  double max_place_depth_m = 0.04;   // below the stance feet before "no ground"
  double skip_distance_m = 0.01;     // a foot closer than this to its target stays
  double max_tilt_rad = 0.25;        // |roll|, |pitch| limit (estimate)
  double max_shift_wait_s = 0.5;     // after the shift, for the measured margin to reach margin_m / 2
  double contact_loss_s = 0.05;      // a stance foot off the ground this long fails the step ...
  double lift_off_m = 0.015;         // ... off: risen this far above where it stood,
  double slip_m = 0.03;              // or slid this far, with neither contact source reading it
  double kp_nm_per_rad = 150.0;      // motor-level PD, per module (the stand controller's)
  double kd_nms_per_rad = 6.0;
};

enum class RepositionStatus : std::uint8_t { kRunning, kDone, kFailed };

// The support frame S of a change (see the top) and where it takes each foot, as Start()
// latches them from the robot's state and the target.
struct RepositionFrame {
  Vec3 o_W_m = Vec3::Zero();    // S's origin, world
  double yaw_rad = 0.0;         // S's heading (the body's at the start)
  std::array<Vec3, kNumLimbs> foot_S_m{};     // where each foot stands now, S
  std::array<bool, kNumLimbs> stance{};       // down now
  std::array<Vec3, kNumLimbs> target_S_m{};   // where each foot goes, S
  std::array<bool, kNumLimbs> target_stance{};
  std::array<bool, kNumLimbs> done{};         // needs no step
  double height_start_m = 0.38;   // body origin above S's origin now
  double height_target_m = 0.38;  // ... in the target
};

// One stop of the body on the planned way (FootReposition::Preview): the body level with
// S's heading at (c_S_m, h_S_m) in S while the feet in `stance` stand at feet_S_m.
struct RepositionStop {
  Vec2 c_S_m = Vec2::Zero();
  double h_S_m = 0.38;
  std::array<Vec3, kNumLimbs> feet_S_m{};
  std::array<bool, kNumLimbs> stance{};
};
inline constexpr int kMaxRepositionStops = 2 * kNumLimbs + 1;

class FootReposition {
 public:
  FootReposition(const RobotModel& model, const FootRepositionConfig& config = {});
  FootReposition(RobotModel&&, const FootRepositionConfig& = {}) = delete;   // keeps a reference

  // Begins the change from the robot's state now to `target` (its foot_pos_B_m, base_height_m
  // and stance). Feet down now are those in->contacts says are; at least three must be.
  // Allocates nothing.
  void Start(const ControlInput& in, const ModePose& target);
  // One control cycle: writes the four limbs' joint commands (position PD, finite).
  RepositionStatus Update(const ControlInput& in, hal::JointCommand& out);

  RepositionStatus status() const { return status_; }
  // kFailed: why (a string literal); "" otherwise.
  const char* reason() const { return reason_; }
  // After a failure: the lifted foot is down again and the body centred over four feet.
  bool recovered() const { return recovered_; }
  // Nothing moves any more: done, recovered, or holding after a failure while recovering.
  bool finished() const { return phase_ == Phase::kDone; }
  // The measured margin of this cycle and its minimum since Start() (NaN before any cycle).
  double support_margin_m() const { return margin_m_; }
  double min_support_margin_m() const { return min_margin_m_; }
  // The feet that hold the body now (the support report's stance_owned).
  const std::array<bool, kNumLimbs>& stance() const { return stance_; }
  // The contact stage's prior: the stepping foot is scheduled in swing from its lift until
  // it is placed; the others stand.
  void Expect(double t_s, ContactExpectation* out) const;
  const BodyReference& reference() const { return reference_; }

  // Vertical shares f_i (N, >= 0, sum m g) of the feet in `use` that balance the weight about
  // com_xy: least-norm over the feet used (barycentric with three). Public for the tests.
  static std::array<double, kNumLimbs> LoadShares(const std::array<Vec2, kNumLimbs>& feet_xy,
                                                  const std::array<bool, kNumLimbs>& use, const Vec2& com_xy,
                                                  double weight_n);
  // The frame Start() would latch for `target` from the robot's state now.
  RepositionFrame Frame(const ControlInput& in, const ModePose& target) const;
  // The body's stops on the way Start() would take from `frame`, in order: for each step the
  // shift before the lift (the stepping foot still down where it stood), then the same body
  // with that foot placed on its target; last the centring over the new stance at the
  // target's height. Returns how many (0: a step would fail for its margin or support).
  int Preview(const RepositionFrame& frame, std::array<RepositionStop, kMaxRepositionStops>* out) const;

  // The point on the segment from `from` towards the incentre of the triangle `tri` where the
  // margin first reaches `margin_m` (the incentre itself if it never does: then false).
  static bool ShiftTarget(const std::array<Vec2, 3>& tri, const Vec2& from, double margin_m, Vec2* out);

 private:
  enum class Phase : std::uint8_t { kShift, kLift, kMove, kPlace, kLoad, kCentre, kDone };
  // Picks the next foot to step (or the centring); sets the shift target.
  void NextStep(double t_s);
  // The next foot to step: first the feet that are up (more support), then the stance feet
  // that move, last a foot that leaves the ground for good; -1 when every foot stepped.
  static int NextFoot(const std::array<bool, kNumLimbs>& done, const std::array<bool, kNumLimbs>& stance,
                      const std::array<bool, kNumLimbs>& target_stance);
  // The standing feet but `foot` (-1: none): the first three's x-y into tri; returns how many.
  static int OtherFeet(const std::array<Vec3, kNumLimbs>& feet_S, const std::array<bool, kNumLimbs>& stance, int foot,
                       std::array<Vec2, 3>* tri);
  // The final centring's target: the standing feet's mean, moved inside a three-foot stance's
  // triangle by margin_m; false (c_S the incentre) when the triangle is too small for it.
  // c_S is kept without standing feet.
  bool CentreTarget(const std::array<Vec3, kNumLimbs>& feet_S, const std::array<bool, kNumLimbs>& stance, Vec2* c_S) const;
  // The margin the CoM keeps inside the triangle `tri` before a lift.
  double LiftMargin(const std::array<Vec2, 3>& tri) const;
  void Fail(const char* why, double t_s);
  Vec3 FootInS(int i, const Vec3& q, const Vec3& p_WB, const Mat3& R_WB) const;

  const RobotModel& model_;
  const LegKinematics& kinematics_;
  LegDynamics dynamics_;
  FootRepositionConfig config_;

  // Support frame S (see the top).
  Vec3 o_W_m_ = Vec3::Zero();
  double yaw0_rad_ = 0.0;
  Mat3 R_WS_ = Mat3::Identity();

  std::array<Vec3, kNumLimbs> foot_S_m_{};      // where each foot stands (or is held) in S
  std::array<Vec3, kNumLimbs> target_S_m_{};    // where each foot goes
  std::array<bool, kNumLimbs> target_stance_{};
  std::array<bool, kNumLimbs> done_{};          // stepped (or needs no step)
  std::array<bool, kNumLimbs> stance_{};        // holding the ground now
  std::array<double, kNumLimbs> lost_s_{};      // how long each stance foot has been off the ground
  double height_start_m_ = 0.38, height_target_m_ = 0.38;

  Phase phase_ = Phase::kDone;
  int foot_ = -1;                 // the stepping foot
  double t_phase_s_ = 0.0;        // start of the phase
  double t_last_s_ = 0.0;
  Vec2 c_from_S_m_ = Vec2::Zero(), c_to_S_m_ = Vec2::Zero(), c_S_m_ = Vec2::Zero();
  double h_S_m_ = 0.38;           // body height above the stance feet in S
  double h_from_m_ = 0.38;        // body height at the start of the centring
  Vec3 swing_from_S_m_ = Vec3::Zero();
  Vec3 swing_S_m_ = Vec3::Zero(); // the stepping foot's target now
  Vec3 step_origin_S_m_ = Vec3::Zero();   // where the stepping foot stood before it lifted
  double place_z_S_m_ = 0.0;      // descending foot height
  double t_lift_s_ = 0.0;         // when the stepping foot began to lift (or move, if up)
  bool recovering_ = false;       // after a failure: putting feet down
  bool airborne_ = false;         // the stepping foot was up when its step began (no lift)
  double share_ = 1.0;            // the stepping foot's share of its four-foot load, [0, 1]

  RepositionStatus status_ = RepositionStatus::kDone;
  const char* reason_ = "";
  bool recovered_ = false;
  double margin_m_ = std::numeric_limits<double>::quiet_NaN();
  double min_margin_m_ = std::numeric_limits<double>::quiet_NaN();
  BodyReference reference_;
};

}  // namespace alphred

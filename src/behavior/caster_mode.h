// CasterMode: ALPHRED-2 rolling on its four belly casters, pushed by its feet like a
// skateboarder (D 2.1, Fig. 2.4d): "the robot lowers itself onto four caster wheels attached
// to its body ... uses its feet to push itself along ... the feet are always able to stay
// perpendicular to the ground allowing for the robot to maintain a sufficient normal force
// without slipping" (2.1 m/s at a cost of transport of 0.55 against the trot's 2.6).
//
// The phases (ModeBehavior, behavior/mode_behavior.h), all feet by joint PD at the HAL with
// a feed-forward tau = G(q) + J^T f_leg (D (4.6); f_leg the force the leg puts on the ground):
//   entering  sit: the feet stay where omni put them, the body descends along a cosine over
//             sit_time_s carrying its weight on the feet until it is 1-2 cm above the
//             casters, then hands it to them; tuck: the feet lift to their park points.
//   active    roll under in.command: vx_mps and yaw_rate_radps (vy is not a caster motion).
//   exiting   brake to a stop, put the feet down under omni's stance, rise along a cosine
//             over rise_time_s taking the weight back, settle: kDone in omni's stance.
//
// The stroke. Each foot pushes on a line through its stroke centre c_i, the point beside its
// hip where, on the casters, the tibia stands vertical (knee straight above the foot: the
// hip yaw turns the leg about a vertical axis without tilting the tibia, ALPHRED's kinematic
// design that D names). The stroke runs along the direction of travel, half_length either
// side of c_i, so the tibia stays within a few degrees of vertical. A foot in stance stays
// where it touched the ground: in the body frame it moves with v_F = -(v_ref + w_ref x p_F),
// the reference twist of the body (no slip), and the body follows the stance feet. The two
// diagonal pairs stroke in turn; while one pushes the other swings forward to its park point
// above the front of its stroke, and touches down with the ground's speed (v_F from the
// estimate) so that the touchdown neither brakes nor slips. The stance legs press down with
// press_force_n and carry m a_ref / n of the reference acceleration.
//
// The speed regulator is a skateboarder's: below vx - band_low the pairs stroke, the
// reference twist rising at accel_mps2 toward vx + band_high; reached, the feet park and
// the robot coasts on its casters (rolling resistance c_rr m g), which is where the energy
// is saved. A yaw-rate command keeps the pairs stroking: the body's velocity turns with its
// heading only while feet are on the ground (ball casters take no side force). A zero
// command brakes the same way at brake_mps2; below stop_speed_mps all four feet hold.
//
// Lying (a scenario's `start: lying`): ActivateInMode() takes over sitting on the casters
// with the feet wherever they are (the sim puts them on the ground under omni's stance);
// RequestExit() then rises to omni. The mode machine's lying -> omni is that pair of calls.
//
// Never allocates after construction; Update() never writes a non-finite command (a
// non-finite input or result falls back to a damping sit and kSafeStand).
#pragma once

#include <array>

#include <cstdint>
#include <limits>

#include "behavior/manip_task_desk.h"
#include "behavior/mode_behavior.h"
#include "model/leg_dynamics.h"
#include "model/leg_kinematics.h"
#include "model/robot_model.h"

namespace alphred {

struct CasterModeConfig {
  double sit_time_s = 1.5;          // omni height -> on the casters
  double settle_s = 0.3;            // holding after the sit and after the rise
  double tuck_time_s = 0.5;         // feet to their park points / back under omni's stance
  double rise_time_s = 1.5;         // casters -> omni height
  double stroke_half_length_m = 0.12;   // along the travel, either side of the stroke's middle
  double stroke_outward_m = 0.06;   // the middle, outward (front feet forward) of the tibia-upright point
  double lift_height_m = 0.04;      // park and swing apex above the ground
  double swing_time_s = 0.2;        // lift-off -> park
  double touchdown_time_s = 0.08;   // park -> ground, reaching the ground's speed
  double press_depth_m = 0.005;     // stance target below the ground: the foot stays down
  double fold_press_force_n = 12.0;  // the opposite foot's press while a pick folds the faced limb
  double press_force_n = 50.0;      // normal force per stance foot: mu N above the push
  double accel_mps2 = 1.5;          // reference twist's acceleration while pushing
  double brake_mps2 = 3.0;          // and while braking
  double brake_press_force_n = 70.0;   // normal force per stance foot while braking
  double yaw_accel_radps2 = 4.0;
  double steer_yaw_accel_radps2 = 12.0;   // steering: a stance pair has ~0.12 s to turn the body up
  double steer_start_rad = 0.1;     // heading error that starts a correction while coasting
  double steer_stop_rad = 0.03;     // and ends it
  double heading_gain_per_s = 2.0;  // heading: tracks the yaw-rate command's integral
  double band_low_mps = 0.03;       // stroke again below vx - band_low
  double band_high_mps = 0.12;      // push up to vx + band_high, then coast
  double stop_speed_mps = 0.05;     // zero command: hold all feet below this speed
  // At rest this long before the estimator is told the body is still (SupportState::body_still):
  // after the sit and after a brake the body settles on its casters and still turns (mode_tour,
  // 101.5-103 s: up to 0.067 rad/s on the truth at 0.04 m/s, under stop_speed_mps).
  double still_settle_s = 1.5;
  double max_speed_mps = 2.5;       // command clamp
  double max_yaw_rate_radps = 1.0;
  double kp_nm_per_rad = 150.0;     // motor-level PD, per BEAR module
  double kd_nms_per_rad = 3.0;
  double damping_kd_nms_per_rad = 2.0;   // the safe damping sit
  double rise_min_height_fraction = 0.8;  // of omni's height after the rise, or kFailed
  double stop_timeout_s = 6.0;      // braking longer than this: kFailed
};

class CasterMode final : public ModeBehavior {
 public:
  // Throws std::invalid_argument when the robot has no casters or the stroke centre is out
  // of the legs' reach. Keeps a reference to params.
  CasterMode(const RobotModel& params, const CasterModeConfig& config = {});
  CasterMode(RobotModel&&, const CasterModeConfig& = {}) = delete;

  const char* name() const override { return "caster"; }
  LocomotionMode mode() const override { return LocomotionMode::kCaster; }
  bool CanEnter(const ControlInput& in, const char** why) const override;
  void Activate(const ControlInput& in) override;
  void ActivateInMode(const ControlInput& in) override;
  void RequestExit() override;
  ModeProgress progress() const override;
  void Expect(double t_s, ContactExpectation* out) const override;
  void Reset() override;
  ControlStatus Update(const ControlInput& in, hal::JointCommand& out) override;
  const BodyReference& reference() const override { return reference_; }
  ControllerStats stats() const override;
  // The manipulation tasks taken while sitting on the casters (behavior/manip_task_desk.h).
  int task_count() const override { return desk_.count(); }
  const TaskRecord& task(int k) const override { return desk_.record(k); }
  void SaveTasks(ModeTaskState* out) const override { desk_.SaveResults(out); }
  void LoadTasks(const ModeTaskState& in) override { desk_.LoadResults(in); }
  const ManipTaskDesk& manipulation_tasks() const { return desk_; }

  // The centre-of-mass velocity the regulator saw last (body frame xy), m/s.
  const Vec2& com_velocity_B_mps() const { return last_v_com_B_mps_; }
  // A stroking leg's linear momentum relative to the body over its foot's speed, kg.
  double leg_effective_mass_kg() const { return leg_effective_mass_kg_; }
  // Where foot i pushes: its stroke centre on the ground, body frame, sitting on the casters.
  const Vec3& stroke_centre_B_m(int limb) const { return centre_B_m_[limb]; }
  // The foot-centre height in the body frame when on the casters on flat ground.
  double ground_z_B_m() const { return ground_z_B_m_; }

  enum class Stage : std::uint8_t {
    kSit, kSitSettle, kTuck,   // entering
    kRoll,                     // active
    kBrake, kUntuck, kRise, kRiseSettle,   // exiting
    kDone, kFailed, kSafeSit,
  };
  Stage stage() const { return stage_; }

 private:
  enum class FootPhase : std::uint8_t { kStance, kSwing, kParked, kTouchdown };
  struct Foot {
    FootPhase phase = FootPhase::kStance;
    double t0_s = 0.0, duration_s = 0.0;
    Vec3 p0_B_m = Vec3::Zero(), v0_B_mps = Vec3::Zero();   // at the phase's start
    Vec3 p1_B_m = Vec3::Zero(), v1_B_mps = Vec3::Zero();   // at its end (swing, touchdown)
    Vec3 p_B_m = Vec3::Zero(), v_B_mps = Vec3::Zero();     // the target now
    bool arc = false;                                      // swing z: an arc over the ends
  };

  void Begin(Stage stage, double t_s);
  void StartMove(int limb, double t_s, const Vec3& p1_B_m, const Vec3& v1_B_mps, double duration_s,
                 FootPhase phase, bool arc);
  void Track(Foot& f, double t_s) const;   // target of a timed phase (swing, touchdown)
  void Roll(const ControlInput& in, double dt_s, bool braking);
  void Fail(const char* reason, double t_s);
  Vec3 ParkPoint(int limb) const;
  Vec3 StanceVelocity(const Vec3& p_B_m, const Vec2& v_B_mps, double w_radps) const;
  bool Stopped() const;
  void WriteLimbs(const ControlInput& in, const std::array<double, kNumLimbs>& down_force_n,
                  const Vec3& accel_ff_B_mps2, hal::JointCommand& out);
  void WriteDamping(hal::JointCommand& out) const;
  void ReportSupport(double t_s);

  const RobotModel& params_;
  const LegKinematics& kinematics_;
  LegDynamics dynamics_;
  CasterModeConfig config_;
  double ground_z_B_m_ = 0.0;           // foot centre on the ground, body frame, on the casters
  double caster_height_m_ = 0.0, omni_height_m_ = 0.0;
  LimbArray3 centre_B_m_ = ZeroLimbArray3();             // where the tibia stands upright (on the ground)
  LimbArray3 stroke_mid_B_m_ = ZeroLimbArray3();         // the strokes' middles
  LimbArray3 omni_B_m_ = ZeroLimbArray3();               // omni's feet
  std::array<LimbPair, 2> pairs_{};     // the diagonals that stroke together

  Stage stage_ = Stage::kDone;
  double stage_t0_s_ = 0.0, t_prev_s_ = 0.0;
  bool exit_requested_ = false;
  bool failed_on_entry_ = false;
  const char* reason_ = "";
  std::array<Foot, kNumLimbs> feet_{};
  LimbArray3 start_B_m_ = ZeroLimbArray3();              // feet when a sit or rise began
  // The feet's mean sphere-centre height (world, the estimate's) when the sit began; NaN for
  // a start on the casters (the filter starts anchored on the feet there).
  double sit_feet_z_W_m_ = std::numeric_limits<double>::quiet_NaN();
  double start_height_m_ = 0.0;

  // Roll: the reference twist (body frame), the regulator's state, the stroke direction.
  Vec2 v_ref_B_mps_ = Vec2::Zero();
  double w_ref_radps_ = 0.0;
  Vec3 a_ref_B_mps2_ = Vec3::Zero();
  bool pushing_ = false;
  bool steering_ = false;              // stroking to bring the heading to its reference
  bool hold_lifted_ = false;           // the feet left a hold for this command
  int next_pair_ = 0;
  Vec2 travel_dir_B_ = Vec2(1.0, 0.0);  // unit, the body's direction of travel
  double yaw_des_rad_ = 0.0;            // the heading: the yaw-rate command's integral
  Vec2 last_v_com_B_mps_ = Vec2::Zero();
  double leg_effective_mass_kg_ = 0.0;  // a stroking leg's momentum over its foot's speed
  double brake_t0_s_ = 0.0;
  bool safe_ = false;
  bool manip_busy_ = false;             // the desk's pick held the manipulation pair last cycle
  bool still_ = false;                  // at rest on the casters (kRoll, nothing commanded, stopped)
  bool resting_ = false;                // still_, in kRoll, the pads not moving a box (ReportSupport)
  double resting_since_s_ = 0.0;        // resting_ since then
  bool faced_busy_ = false;             // the pick held the faced limb (folded) last cycle

  BodyReference reference_;
  ManipTaskDesk desk_;
};

const char* ToString(CasterMode::Stage stage);

}  // namespace alphred

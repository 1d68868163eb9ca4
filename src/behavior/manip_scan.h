// The auto-scan of D 5.2.3 on the belly: the manipulation pair's IR sensors (Sharp
// GP2Y0A21YK, hal::SensorFrame::ir_range_m) swept over the box's two clamped faces. "The
// end-effectors are moved to approximately 5 cm from the box ... the width is found from the
// two sides, the height by moving up until the box is no longer seen, then the length along
// X." The readings go through task/scan_geometry.h (window, face gate, edges).
//
// Frame K (task/scan_geometry.h): X along the faced limb's heading u, Y = z x X, Z up from the
// support; origin on the support under B. K is level: its Z is the world's vertical from the
// estimate's roll and pitch (the body on its casters pitches up to 0.013 rad, 8 mm over the
// legs' reach), and the support is the stance feet's ground (the faced limb and the one
// opposite stay down): ground z = mean foot-centre z - foot radius.
//
// The sequence, pad-face targets in K for each manipulation limb (task::SolvePadContact:
// the servo keeps the pad's hinge vertical, the pad flush with a face of normal -+Y):
//   reach    joint space from where the legs are to the pads `standoff_m` off the a-priori
//            faces at the box's a-priori centre, the IR ray at half the a-priori height
//   width    hold, both sensors read their faces: width from the two sides
//   rise     both up at rise_speed until the ray is `rise_above_m` over the a-priori top:
//            the top edge (leaving the face)
//   descend  back to the ray at half height, at the near end (X below the near face)
//   length   along +X at length_speed to the far end or the legs' reach: the near edge
//            (entering), the far edge (leaving) when it is reached
// Then the auto-clamp of D 5.2.1 (task/auto_clamp.h), targets in M at the scanned faces:
//   approach the pads `standoff_m` off the measured faces, their centres at the face centres
//   close    the targets 1 cm inside the faces (D 5.2.2) under the hip-yaw torque cap, 3 N m
//            first, raised until a pad's position error decreases (the face flexes); the
//            clamping force of each pad from that cap by D (5.1) (task/clamp_force.h)
//   hold     hold_s at the cap
//   release  the targets back out to the standoff (without `lift`, or after a set-down)
//   retreat  Cartesian back to the scan's start (clear of the box on the way in)
//   return   joint space back to where the legs started
// With `lift` (the pick of ManipTaskDesk), after the hold (D 5.2.2, D 5.3, task/lift_path.h):
//   regrip   the pads' torque limits ramp to the lift-off grip, through D (5.1) inverted
//   lift_off straight up, then weigh: the pause whose joint torques give the mass (D 5.2.4)
//   carry    away from the support; tuck: the faced limb folds out of the box's way; carry over
//            the folded leg and down onto the back over the magnet
//   latch    the magnet on (D 6.1); open: the pads off the faces; clear: the pair home; untuck:
//            the faced limb back down; a slip or a path out of reach sets the box down the way
//            it came (set_down, untuck on the way) and releases it
// The drop-off (StartDrop, behavior/manip_drop.cc), after a pick that latched the box: D 5.3
// "for the drop-off repeat in reverse with the parameters learned at the pick-up":
//   drop_tuck      the faced limb folds out of the box's way (the pair's feet stay where they stand)
//   drop_approach  joint space to the pads open beside the latched box (the pick's `open` pose)
//   drop_grip      the pads close to 1 cm inside the faces with the pick's carry grip
//   unlatch        the magnet off, the weighed box's weight fed forward to the pair
//   then the pick's own set-down: rest, above, over, away (the faced limb unfolds), lift-off,
//   the support; open, clear, done
// The readings are expressed in K as it stands once the pads are out (the body on its casters
// tilts by ~0.02 rad when the pair leaves the ground): the measurement frame M, taken at the
// width's start; the targets stay in K of the start.
// Readings are taken once per sensor period (the sensor holds its value in between), with
// the sensor's pose from the measured joint angles (forward kinematics of the tool frame T).
// A length whose far edge lies beyond the legs' reach is deduced from D Table 5.1's boxes
// (D 5.2.3: "a side that cannot be scanned is deduced from known package information").
//
// Fixed storage: Update() never allocates; every command it writes is finite.
//
// One function a phase (ManipScan::Step*), in files by purpose: manip_scan_sweep.cc (reach to
// length), manip_scan_clamp.cc (clamp_approach to release, retreat, return), manip_scan_lift.cc
// (regrip to latch, the slip watch, the pads on the path), manip_scan_set_down.cc (open, clear,
// untuck, set_down, Abort); manip_scan.cc the frame, Start, Update's dispatch and the command.
#pragma once

#include <array>
#include <cstdint>

#include "control/controller.h"
#include "hal/robot_io.h"
#include "model/leg_dynamics.h"
#include "model/robot_model.h"
#include "task/auto_clamp.h"
#include "task/clamp_force.h"
#include "task/grasp_feasibility.h"
#include "task/lift_path.h"
#include "task/mass_estimator.h"
#include "task/payload.h"
#include "task/scan_geometry.h"
#include "task/slip_detector.h"
#include "task/tip_margin.h"

namespace alphred {

struct ManipScanConfig {
  double standoff_m = 0.05;        // pad face to box face (D 5.2.3 "approximately 5 cm")
  double reach_time_s = 1.5;       // joint-space move to the scan's start, and back
  double width_hold_s = 0.8;       // ~20 readings per side at 26 Hz
  double rise_speed_mps = 0.03;    // 1.15 mm between readings: the edge to 0.6 mm
  double rise_above_m = 0.05;      // over the a-priori top
  double move_time_s = 1.0;        // rise's end -> the length sweep's start
  double length_speed_mps = 0.03;
  double length_before_m = 0.05;   // the length sweep starts this far before the near face
  double length_after_m = 0.04;    // and ends this far past the far face (or at the reach)
  double kp_nm_per_rad = 150.0;    // joint PD (as the caster's)
  double kd_nms_per_rad = 3.0;
  double known_size_tol_m = 0.01;  // a missing dimension from a Table 5.1 box within this
  double inside_m = 0.01;          // D 5.2.2: the pad commanded this far inside the face
  double close_time_s = 1.0;       // standoff -> inside
  double hold_s = 0.5;
  // A box the pads push along the heading (the levers' force has a component F sin(alpha) along
  // the face; a light box's ground friction cannot hold it) closes both pads as the levers swing
  // in, which reads as a flex: the feet's mean X in M moving this far while the cap rises fails
  // the clamp (docs/manipulation.md "The empty box").
  double clamp_slide_m = 0.0015;
  // The clamping module in position mode (the BEAR's): stiff enough that 1 cm inside the face
  // asks more than any cap (kp 0.01 m / L ~ 33 N m at L = 0.6 m), so the cap sets the force.
  double clamp_kp_nm_per_rad = 2000.0;
  double clamp_kd_nms_per_rad = 12.0;
  task::AutoClampConfig clamp;
  // The lift (D 5.2.2 pseudo force-position, D 5.3 Fig. 5.5), when `lift` is set: the grip
  // force per pad each cycle through the inverse of D (5.1), the pads 1 cm inside the faces,
  // along task::PlanLift's path (the faced limb folded out of the way on it).
  bool lift = false;
  task::LiftPathConfig lift_path;
  // The grip of the lift, D 5.2.1-5.2.2: the auto-clamp's flex force is "the appropriate
  // clamping force" for the box, held constant through the transfer. Just under it (this
  // fraction of the pads' mean D (5.1) force at the flex) the faces do not give: the box keeps
  // the width the back needs (docs/manipulation.md "The lift"). It is the lift-off's grip (the
  // mass not yet known) and the most the carry asks.
  double grip_of_flex = 0.95;
  double grip_margin = 1.5;          // over weight / (2 mu) once the mass is known
  double assumed_friction = 0.5;     // mu of that rule (the low end D's boxes met)
  double regrip_s = 0.6;             // the cap ramps to the new force, the face reference follows
  double lift_off_time_s = 1.0;
  double weigh_settle_s = 0.5;       // then averaged for weigh_s
  double weigh_s = 1.0;
  double path_speed_mps = 0.08;      // along the box's path
  double tuck_time_s = 1.5;          // the faced limb folding (and unfolding), joint space
  // The fold takes the faced foot off the front: only when the whole CoM (robot and weighed
  // box, task/tip_margin.h) stays this far inside the casters' polygon; else the box is set
  // down. What the check does not know: the body's tilt on its casters moves the CoM's ground
  // point ~2 mm, and the mass estimate's 10 % band the box's share of it by 2.7 mm (1 kg 0.6 m
  // out of 19.6 kg).
  double tip_margin_min_m = 0.005;
  double latch_wait_s = 0.6;         // the magnet holds: then the pads open
  double carry_kp_nm_per_rad = 800.0;   // hip pitch and knee while the box is held
  double lift_yaw_kp_nm_per_rad = 5000.0;
};

class ManipScan {
 public:
  enum class Phase : std::uint8_t {
    kIdle, kReach, kWidth, kRise, kDescend, kLength,   // the scan
    kClampApproach, kClose, kHold, kRelease,           // the auto-clamp
    kRegrip, kLiftOff, kWeigh, kCarry, kTuck, kLatch,  // the lift onto the back (config.lift)
    kOpen, kClear,                                     // the pads off the latched box
    kSetDown, kUntuck,                                 // an abort: back onto the support; the faced limb down
    kDropTuck, kDropApproach, kDropGrip, kUnlatch,     // the drop-off (StartDrop), then kSetDown
    kRetreat, kReturn, kDone, kFailed,
  };

  // Keeps a reference to params. Needs the tools and the IR sensors on the manipulation pair.
  explicit ManipScan(const RobotModel& params, const ManipScanConfig& config = {});
  ManipScan(RobotModel&&, const ManipScanConfig& = {}) = delete;

  // Begins at in.t_s. centre_K_m: the box's a-priori centre in K (x along u, y across,
  // z ignored); size_K_m its a-priori sizes along K (X, Y the clamped faces apart, Z).
  void Start(const ControlInput& in, const Vec3& centre_K_m, const Vec3& size_K_m);
  // One cycle: writes the manipulation limbs' joints and tools into out (the others are
  // the caller's). Returns the phase after the step.
  Phase Update(const ControlInput& in, hal::JointCommand& out);

  // The drop-off of the box the last pick latched (behavior/manip_drop.cc), from in.t_s: the
  // pick's path run backwards from the back to the support, in the pick's frame K (its ground
  // moved to the support the body sits on now), with the pick's grip and weighed mass. False,
  // with *why (a string literal) and nothing moved, when it cannot start: no box latched by a
  // pick, the support too far from the pick's, or the box held out in front with the faced limb
  // folded would tip the body (task/tip_margin.h). Ends kDone with the box on the support and
  // released, both manipulation legs home and the faced limb back down.
  bool StartDrop(const ControlInput& in, const char** why);
  bool dropping() const { return dropping_; }
  bool unlatched() const { return dropping_ && !latched_; }   // the drop has switched the magnet off
  // Where the drop sets the box down: its centre on the support at the path's start (where the
  // pick clamped it), B as the body sat at the pick (NaN before a path is planned).
  Vec3 SetDownCentreB() const;

  // Ends the pick early (why: a string literal, the failure reported), safely: a scan or a
  // clamp opens the pads and returns; a held box is set down the way it came, the faced limb
  // unfolded on the way, and released (as after a slip); a box already over the back goes on
  // to its latch (kLatch and later: the pads then open and the legs come home). The phase
  // reaches kFailed only with both manipulation legs home and the faced limb back down.
  void Abort(const ControlInput& in, const char* why);
  Phase phase() const { return phase_; }
  bool active() const { return phase_ != Phase::kIdle && phase_ != Phase::kDone && phase_ != Phase::kFailed; }
  const char* failure() const { return failure_; }   // string literal; "" unless kFailed
  // The scan's result (kDone): dimensions along K, centre in K; which were measured.
  const task::BoxScan& result() const { return result_; }
  const task::WidthScan& width() const { return width_; }
  const task::EdgeScan& top() const { return top_; }
  const task::EdgeScan& near_edge() const { return near_; }
  const task::EdgeScan& far_edge() const { return far_; }
  int samples(int side) const { return count_[side]; }   // side 0 left (+Y), 1 right
  // The auto-clamp: its state, the yaw torque cap at the flex (N m), each pad's clamping force
  // at that cap by D (5.1) (N; lever projection) and its lever geometry.
  const task::AutoClamp& clamp() const { return clamp_; }
  double clamp_force_n(int side) const { return clamp_force_n_[side]; }
  const task::ClampGeometry& clamp_geometry(int side) const { return clamp_geometry_[side]; }
  double clamp_x_m() const { return clamp_x_m_; }   // the pads' centres along X (M)
  // The largest move of the feet's mean X in M while the cap rose (the slide watch), m.
  double clamp_slide_m() const { return clamp_slide_max_m_; }

  // The lift (config.lift). The box on the back, latched (the pick's success).
  bool latched() const { return latched_; }
  // The mass from the pause after lift-off (D 5.2.4), hip pitch only with F from D (5.1) and
  // least squares over all joints (task/mass_estimator.h); status kInvalidInput until weighed.
  const task::MassEstimate& mass_hip_pitch() const { return mass_pitch_; }
  const task::MassEstimate& mass_least_squares() const { return mass_ls_; }
  double mass_kg() const { return mass_kg_; }          // the one the lift uses (least squares, else hip pitch)
  double grip_force_n() const { return grip_n_; }      // the grip force asked after the weighing
  // The box as it rides on the back (B): the scanned size, the mass estimate, its centre where
  // the pads set it down (task/payload.h, D (5.2) for its inertia).
  const task::PackageOnBody& payload() const { return payload_; }
  const task::SlipDetector& slip() const { return slip_; }
  double lift_off_time_s() const { return t_lift_off_s_; }
  double slip_time_s() const { return t_slip_s_; }   // when the slip watch tripped (-1: it did not)
  // The caster polygon's margin checked before the fold (m; NaN until checked).
  double tip_margin_m() const { return tip_margin_m_; }
  // The last drop's re-aim: the set-down moved this far along K's X toward the target (m, >= 0).
  double reaim_m() const { return reaim_m_; }
  // The faced limb is the scan's (folded out of the box's way, task/lift_path.h): its stance
  // foot is off the ground and commanded here.
  bool faced_limb_busy() const { return faced_busy_; }
  const task::LiftPlan& lift_plan() const { return plan_; }

  // The IR ray's origin and direction in B for limb at joints q and servo angle tool_rad
  // (IrSensors::OriginT through the tool frame T; T's x along the tibia at servo 0, y the
  // pitch axis z x e, rotated by the servo about y).
  void RayInBody(int limb, const Vec3& q_rad, double tool_rad, Vec3* p_BS_m, Vec3* d_B) const;

 private:
  static constexpr int kMaxSamples = 512;   // per side and sweep: 19 s at 26 Hz
  struct Sweep {
    std::array<task::RangeSample, kMaxSamples> s{};
    int n = 0;
  };
  // What a phase's step asks of the manipulation pair this cycle: joint space from q_from_ to
  // q_to_ at s; else the pads' Cartesian targets c_K_m_, or the held box's q_lift_ (lift_q_).
  struct PairMotion {
    bool joint_space = false;
    double s = 0.0;
  };
  void Begin(Phase p, double t_s);
  // The pair's joint-space move home (a PairMotion with joint_space): from the encoders now to
  // q_home_ (the joints at Start), the tools to 0. The way back of a return and of a clear.
  void BeginJointHome(const ControlInput& in);
  // K from the estimate's attitude and the stance feet: rotation R_KB and origin p_BK.
  void Frame(const ControlInput& in, Mat3* R_KB, Vec3* p_BK_m) const;
  bool PadJoints(int side, const Vec3& c_K_m, Vec3* q, double* tool) const;
  Vec3 PadFaceInK(int side, const ControlInput& in) const;   // measured, from the joints
  // The command of the pair (and of the faced limb while the scan holds it) from the step.
  void WritePairCommand(const ControlInput& in, const PairMotion& motion, bool lifting, const Vec3& g_B,
                        hal::JointCommand& out);
  void WriteFacedLimbCommand(const ControlInput& in, const Vec3& g_B, hal::JointCommand& out) const;

  // One function a phase: its step `elapsed` s after the phase began, and its way out (a
  // Begin). Update writes the cycle's command after the step, for the phase the step leaves.
  // The IR scan (manip_scan_sweep.cc).
  PairMotion StepReach(const ControlInput& in, double elapsed);
  PairMotion StepWidth(const ControlInput& in, double elapsed);
  PairMotion StepRise(const ControlInput& in, double elapsed);
  PairMotion StepDescend(const ControlInput& in, double elapsed);
  PairMotion StepLength(const ControlInput& in, double elapsed);
  double MidZ() const;           // the pads' centre with the IR ray at the box's half height, K
  double TopZ() const;           // with the ray rise_above_m over the a-priori top
  double LengthStartX() const;   // the length sweep's first pad centre X, K
  void Record(const ControlInput& in, std::array<Sweep, 2>& sweeps);
  void Finish();
  // The auto-clamp, and the way back without the box (manip_scan_clamp.cc).
  void BeginClamp(const ControlInput& in);
  PairMotion StepClampApproach(const ControlInput& in, double elapsed);
  PairMotion StepClose(const ControlInput& in, double elapsed);
  PairMotion StepHold(const ControlInput& in, double elapsed);
  PairMotion StepRelease(const ControlInput& in, double elapsed);
  void BeginReturn(const ControlInput& in);
  PairMotion StepRetreat(const ControlInput& in, double elapsed);
  PairMotion StepReturn(const ControlInput& in, double elapsed);
  double FeetMeanX(const ControlInput& in) const;
  // The lift onto the back (manip_scan_lift.cc). StepHeldBox runs every phase from kRegrip to
  // kSetDown: the phase's own step, then the slip watch and the pads' joints on the path.
  void BeginLift(const ControlInput& in);
  PairMotion StepHeldBox(const ControlInput& in, double elapsed);
  void StepRegrip(const ControlInput& in, double elapsed);
  void StepLiftOff(const ControlInput& in, double elapsed);
  void StepWeigh(const ControlInput& in, double elapsed);
  void StepCarry(const ControlInput& in, double elapsed);
  void StepTuck(const ControlInput& in, double elapsed);
  void StepLatch(const ControlInput& in, double elapsed);
  bool FollowPath(double elapsed);       // at_ along the leg from from_ to plan_.w[leg_]; true: arrived
  bool FoldFacedLimb(double elapsed);    // faced_s_ of the faced limb's move; true: arrived
  void WatchSlip(const ControlInput& in);
  void PadJointsOnThePath();             // q_lift_, tool_lift_, the caps for at_ and grip_n_
  // The lift (task/lift_path.h): the scene as the pads hold the box now; a leg's time to `to`.
  task::LiftScene Scene() const;
  double LegTime(const task::LiftWaypoint& to) const;
  void BeginFacedMove(const ControlInput& in, const Vec3& to_q_rad);
  // Before the fold: the casters' margin with the faced limb folded (sets tip_margin_m_).
  bool FoldKeepsTheBodyDown(const ControlInput& in);
  void EstimateMass();   // from the weighing's sums (D 5.2.4)
  // Letting go (manip_scan_set_down.cc): the pads open, the pair home, the faced limb down; the
  // set-down of an abort. StepUntuck and StepSetDown return false where the box has left the
  // pads this cycle (StepHeldBox then skips the slip watch and the path).
  void StepOpen(const ControlInput& in, double elapsed);
  PairMotion StepClear(const ControlInput& in, double elapsed);
  bool StepUntuck(const ControlInput& in, double elapsed);
  bool StepSetDown(const ControlInput& in, double elapsed);
  void BeginSetDown(const ControlInput& in, const char* why);
  // The drop-off's own phases (behavior/manip_drop.cc): drop_tuck and drop_approach in joint
  // space; drop_grip and unlatch hold the box (StepHeldBox runs them, then the pads on the path).
  PairMotion StepDropJoint(const ControlInput& in, double elapsed);
  void StepDropGrip(const ControlInput& in, double elapsed);
  // The box's centre in K at a point of the lift path.
  Vec3 BoxCentreK(const task::LiftWaypoint& w) const;

  const RobotModel& params_;
  ManipScanConfig config_;
  LegDynamics dynamics_;
  std::array<int, 2> limbs_{};         // left (+Y of K) and right manipulation limbs
  Phase phase_ = Phase::kIdle;
  const char* failure_ = "";
  double t0_s_ = 0.0;
  long last_tick_ = -1;
  Vec3 centre_K_m_ = Vec3::Zero(), size_K_m_ = Vec3::Zero();
  Mat3 R_KB_ = Mat3::Identity();
  Vec3 p_BK_m_ = Vec3::Zero();          // K's origin in B
  Mat3 R_MB_ = Mat3::Identity();        // the measurement frame (K after the reach)
  Vec3 p_BM_m_ = Vec3::Zero();
  double length_end_x_m_ = 0.0;         // the length sweep's last ray X (reach or past the far face)
  std::array<Vec3, 2> q_from_{}, q_to_{}, q_home_{};
  std::array<double, 2> tool_from_{}, tool_to_{};
  std::array<Vec3, 2> c_K_m_{};         // the pad targets now
  std::array<Vec3, 2> c_from_K_m_{}, c_start_K_m_{};
  std::array<Sweep, 2> width_sweep_{}, rise_sweep_{}, length_sweep_{};   // left, right
  std::array<int, 2> count_{};
  task::ScanParams scan_params_;
  task::WidthScan width_;
  task::EdgeScan top_, near_, far_;
  task::BoxScan result_;
  task::AutoClamp clamp_;
  std::array<double, 2> face_y_m_{}, clamp_force_n_{};
  std::array<task::ClampGeometry, 2> clamp_geometry_{};
  std::array<double, 2> yaw_cmd_rad_{};   // the hip yaw commanded last cycle
  double t_prev_s_ = 0.0;
  double clamp_x_m_ = 0.0;                // the pads' centres along X in M
  double clamp_x0_m_ = 0.0;               // the feet's mean X in M when the cap began to rise
  double clamp_slide_max_m_ = 0.0;
  bool clamp_judging_ = false;
  // The lift.
  task::PadPose pose_;                    // how PadJoints holds the pads (the scan's default)
  task::LiftScene scene_;
  task::LiftPlan plan_;
  int leg_ = 0;                           // the waypoint being reached (back to it, setting down)
  double leg_time_s_ = 0.0;
  task::LiftWaypoint at_{}, from_{};      // the pads' centres commanded now, and at the leg's start
  bool lift_q_ = false;                   // this cycle's pad joints come from the lift
  std::array<Vec3, 2> q_lift_{};
  std::array<double, 2> tool_lift_{}, cap_nm_{}, face_ref_y_m_{}, press_sign_{};
  std::array<task::ClampGeometry, 2> grip_geometry_{};
  double grip_n_ = 0.0, grip_from_n_ = 0.0, grip_to_n_ = 0.0;
  double lift_grip_n_ = 0.0;              // grip_of_flex of the flex force: the lift's grip
  double tip_margin_m_ = 0.0;
  double reaim_m_ = 0.0;

  double open_m_ = 0.0;                   // the pads' targets outside the faces (opening)
  double weight_ff_kg_ = 0.0;             // the box's weight fed forward to the legs
  // The faced limb, the scan's while it folds (kTuck) and unfolds (kUntuck): joint space.
  bool faced_busy_ = false, tucked_ = false;
  Vec3 faced_from_q_ = Vec3::Zero(), faced_to_q_ = Vec3::Zero(), faced_park_q_ = Vec3::Zero();
  double faced_s_ = 0.0;
  task::SlipDetector slip_;
  double t_lift_off_s_ = -1.0, t_slip_s_ = -1.0;
  std::array<Vec3, 2> sum_q_{}, sum_tau_{};
  Vec3 sum_g_B_ = Vec3::Zero();
  int n_weigh_ = 0;
  task::MassEstimate mass_pitch_, mass_ls_;
  double mass_kg_ = 0.0;
  task::PackageOnBody payload_;
  bool latched_ = false;
  bool set_down_ = false;                 // the path runs backwards to the support
  bool dropping_ = false;                 // a drop-off (StartDrop) is under way or ended
  Phase after_regrip_ = Phase::kLiftOff;
};

const char* ToString(ManipScan::Phase phase);

}  // namespace alphred

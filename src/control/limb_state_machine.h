// Limb finite state machine, D 4.1 and Fig. 4.1: one per limb, seven states.
//
// Inputs each update: the desired contact C_i(t) from the gait schedule and the measured
// contact (foot switch, D 4.3.5: ~10 N; or a contact estimate). Their combinations (D 4.1):
//   s1 desired contact, switch high     s2 desired swing, switch high
//   s3 desired contact, switch low      s4 desired swing, switch low
// plus the early-liftoff speed test (D 4.1.1) and time. Transitions (state --event--> state):
//   ST  --s2, s4------------------------------> LO   the scheduled liftoff
//   ST  --s3 for contact_loss_debounce_s------> ELO  the foot lost the ground
//                                                     (LTD if it bounced or drops, see below)
//   ST  --|v_WF| > 2.5 max(|v_d|, floor)------> ELO  slipping (D 4.1.1; ST only, and only
//                                                     when slip_liftoff_allowed; LTD if it
//                                                     drops off an edge, see below)
//   LO  --swing phase >= 60 %-----------------> SW   (D 4.1.6; s2 stays in LO: push through)
//   LO  --s1 / s3-----------------------------> TD / LTD  (the schedule ended the swing first)
//   SW  --s1, s2 (rising edge)----------------> TD
//   SW  --s3----------------------------------> LTD
//   TD  --switch steady high for 5 ms, s1-----> ST   (D 4.1.3)
//   TD  --switch steady high for 5 ms, s2-----> ETD
//   TD  --switch steady low for 5 ms----------> SW
//   ETD --s1----------------------------------> ST   (D 4.1.4: the schedule caught up)
//   ETD --s4 for contact_loss_debounce_s------> SW   (lifted again inside its swing time)
//   ETD --s3 for contact_loss_debounce_s------> ELO  (LTD if it bounced; no speed test:
//                                                     D 4.1.1 gives it to ST alone, and a
//                                                     foot that has just landed is still
//                                                     decelerating from its swing)
//   LTD --s1 (rising edge)--------------------> TD   (D 4.1.5)
//   LTD --s2, s4------------------------------> LO   (the whole stance was missed)
//   ELO --s2, s4------------------------------> LO   (D 4.1.7: holds while contact is
//                                                     desired, even on a touchdown)
// Targets (world frame W, foot-sphere centre, metres / m/s / m/s^2):
//   LO, SW  cycloid D (4.1)-(4.4) from the foot position at LO entry to the planned
//           foothold (updated every cycle), timed to end at the scheduled touchdown
//           (duration = max(time to touchdown at LO entry, min_swing_s));
//   TD, ST, ETD  hold point = touchdown point - (0, 0, 1.5 cm) (D 4.3.5); TD asks for low
//           impedance; ST and ETD are owned by the stance controller (MPC or PD);
//   LTD     hold x-y where it entered, move down at late_touchdown_speed_mps, at most
//           late_touchdown_max_depth_m (D 4.1.5);
//   ELO     hold the entry point, zero velocity: in W this is D 4.1.7's "inverse of the
//           desired velocity in x-y, z fixed" in B when the body tracks its command.
// The slip test (D 4.1.1) measures the foot's velocity over the ground, v_WF (world): D
// compares the foot's body-frame velocity with the desired body velocity, which is the same
// test while the body tracks its command (a planted foot moves in B at -v_d) but fires on
// every planted foot when the body does not: after a 0.7 m/s push (D 4.3.6.1) or while the
// body rolls, a planted foot moves in B at the body's own speed plus w x p_BF. A foot that
// moves over the ground is what slipping means, whatever the body does.
// The early-liftoff floor: standing (|v_d| = 0) the 2.5x rule alone would fire on any foot
// motion (and on estimation noise); the floor (0.4 m/s, threshold 1.0 m/s) keeps it quiet.
// Bounces (beyond D): D 4.1.7's early liftoff is for a foot that *unexpectedly loses* a
// contact it had; it then keeps the foot up for the rest of the stance. A foot that loses
// the switch within bounce_window_s of being accepted by TD (or a reset stance that never
// saw its switch) never had that contact: it bounced off on impact (the switch reports
// ~5 ms late, so TD's 5 ms debounce can pass on the impact alone). It goes to LTD, reaching
// down at its x-y to land again (then TD, ST), instead of leaving its diagonal without
// support for the whole stance.
// Edges (beyond D): on scattered blocks a stance foot slides off an edge and drops to the
// floor; the slip test fires, and an early liftoff would leave its diagonal on one leg for
// the rest of the stance. A foot that slips or loses contact while moving down faster than
// drop_speed_mps goes to LTD instead and lands again where it fell.
// The ST/ETD contact-loss debounce (to ELO, and ETD to SW) is ours (D switches at once): a single low reading of a
// 10 N switch under a lightly loaded stance foot should not drop it for the rest of the stance;
// set it to 0 for D's behaviour.
//
// Update() allocates nothing and throws nothing.
#pragma once

#include "control/swing_trajectory.h"
#include "core/types.h"

namespace alphred {

enum class LimbState {
  kStance,           // ST
  kSwing,            // SW
  kTouchdown,        // TD
  kEarlyTouchdown,   // ETD
  kLateTouchdown,    // LTD
  kLiftoff,          // LO
  kEarlyLiftoff,     // ELO
};

// "stance", "swing", "touchdown", "early_touchdown", "late_touchdown", "liftoff", "early_liftoff".
const char* ToString(LimbState state);
// D's abbreviations: "ST", "SW", "TD", "ETD", "LTD", "LO", "ELO".
const char* ShortName(LimbState state);

struct LimbStateMachineConfig {
  double touchdown_debounce_s = 0.005;      // D 4.1.3: steady switch reading before deciding
  double contact_loss_debounce_s = 0.005;   // ST/ETD -> ELO needs the switch low this long
  // A contact lost this soon after TD accepted it is a bounce (-> LTD, see above). At least
  // the switch delay (5 ms) + TD debounce (5 ms) + a short flight; 0 for D's behaviour.
  double bounce_window_s = 0.05;
  double early_touchdown_min_phase = 0.6;   // D 4.1.6: LO covers the first 60 % of the swing
  double early_liftoff_speed_ratio = 2.5;   // D 4.1.1
  double early_liftoff_min_speed_mps = 0.4; // floor on |v_d| in the ratio test (see above)
  double hold_depth_m = 0.015;              // D 4.3.5: hold point below the touchdown point
  double step_height_m = 0.08;              // h_step of D (4.4)
  double min_swing_s = 0.05;                // shortest swing a late liftoff is given
  double late_touchdown_speed_mps = 0.3;    // LTD reach-down speed
  double late_touchdown_max_depth_m = 0.1;  // LTD reaches at most this far below its entry
  // A stance foot that slips or loses contact while moving down faster than this slid off an
  // edge (beyond D): it reaches down (LTD) to land again instead of lifting off (ELO).
  double drop_speed_mps = 0.3;
};

struct LimbInput {
  double t_s = 0.0;
  bool desired_contact = true;          // C_i(t) of the gait schedule, D (3.2)
  double time_to_touchdown_s = 0.0;     // schedule: until the next scheduled touchdown
  bool contact = true;                  // measured: foot switch or contact estimate
  Vec3 p_WF_m = Vec3::Zero();           // measured foot-sphere centre, world
  // Foot velocity over the ground, world: v_WB + R_WB (w_B x p_BF + J qd); zero for a
  // planted foot, whatever the body does.
  Vec3 v_WF_mps = Vec3::Zero();
  double desired_speed_mps = 0.0;       // |v_d|, the commanded body speed
  // The slip test may lift this foot (ST -> ELO). The caller clears it while the other legs
  // could not carry the body without this one: on a slippery floor a loaded foot that
  // slides still holds the robot up, and lifting it drops the body.
  bool slip_liftoff_allowed = true;
  Vec3 foothold_W_m = Vec3::Zero();     // planned foothold of the coming touchdown
};

struct LimbOutput {
  LimbState state = LimbState::kStance;
  // ST, ETD: the stance controller (MPC / PD) computes this leg's torque.
  bool stance_owned = true;
  // TD: track the target with low-impedance gains.
  bool low_impedance = false;
  SwingSample target_W;            // foot target for the states the stance controller does not own
  double swing_phase = 0.0;        // LO/SW: elapsed fraction of this limb's swing, [0, 1]
  Vec3 p_touchdown_W_m = Vec3::Zero();   // where the last touchdown was detected
};

class LimbStateMachine {
 public:
  explicit LimbStateMachine(const LimbStateMachineConfig& config = {});

  // Starts in `state` at time t_s with the foot at p_WF_m (taken as the touchdown point
  // for stance-like states and as the liftoff point for LO/SW).
  void Reset(LimbState state, double t_s, const Vec3& p_WF_m, double swing_duration_s = 0.25);
  const LimbOutput& Update(const LimbInput& in);

  LimbState state() const { return out_.state; }
  const LimbOutput& output() const { return out_; }
  const LimbStateMachineConfig& config() const { return config_; }
  const SwingTrajectory& swing() const { return swing_; }

 private:
  void Enter(LimbState next, const LimbInput& in);
  LimbState Next(const LimbInput& in);
  bool SpeedTrips(const LimbInput& in) const;
  bool Dropping(const LimbInput& in) const;
  void FillTarget(const LimbInput& in);

  LimbStateMachineConfig config_;
  LimbOutput out_;
  SwingTrajectory swing_;
  double t_enter_s_ = 0.0;        // when the current state was entered
  double swing_start_s_ = 0.0;    // LO entry time
  Vec3 p_enter_W_m_ = Vec3::Zero();   // foot position at entry (LTD, ELO)
  bool last_contact_ = true;      // previous switch reading
  bool had_contact_ = true;       // the switch has read high in the current stance
  double t_landed_s_ = 0.0;       // when TD (or Reset) handed the foot to ST / ETD
  double reading_since_s_ = 0.0;  // when the switch last changed
};

}  // namespace alphred

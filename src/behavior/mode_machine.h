// ModeMachine: the modes of D 2.1 as states, with omni as the hub (D 2.1: "all transitions
// go through the omni-directional stance"): lying, omni, dynamic, caster, tripod, biped,
// pronk. Every change goes through omni, so a request for biped while in caster runs
// caster -> omni -> biped by itself.
//
// In omni the hub controller (the scenario's `controller:` in omni's pose) runs. Every other
// mode is a ModeBehavior (behavior/mode_behavior.h) that enters from omni's stance and
// returns to it. A request (ControlCommand::mode, an edge) sets the goal; then each cycle:
//   - in a mode that is not the goal: the velocity command is zeroed, the gait set to stand,
//     and the mode asked to leave (RequestExit); kDone hands the limbs back to omni;
//   - in omni with a goal: the common preconditions (estimator settled, four feet in
//     contact, body near rest, `settle_s` in omni) and then the mode's CanEnter(); met: the
//     mode is activated (its entry transition); not met within `request_timeout_s`: the
//     request is refused with the reason, and the robot stays in omni under the user's
//     command (with the gait it walked before the request), limited to what omni's stance
//     can do (omni_velocity_limit.h: zero on the stand gait);
//   - a mode that reports kFailed has brought the robot to a safe state: omni's stance (the
//     hub takes over) or, when its Update says kSafeStand, its own safe stand, which the
//     machine then keeps (later requests are refused: "in a safe stand").
// `start: lying` begins in lying: lying -> omni is the rise (the caster mode's rise when this
// build has a caster mode, else the stand controller's stand-up from the casters).
//
// Every change of state is kept in the mode timeline and every transition (completed,
// failed or refused) with its minimum support margin, in storage sized at construction
// (`capacity`, at most kMaxModeRecords): the control cycle allocates nothing. Records past
// the capacity are counted in dropped_records().
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "behavior/behavior.h"
#include "behavior/mode_behavior.h"
#include "behavior/omni_velocity_limit.h"
#include "control/controller.h"

namespace alphred {

// The machine's states: the locomotion modes plus lying (on the belly casters, D 2.1).
enum class MachineState : std::uint8_t { kLying, kOmni, kDynamic, kCaster, kTripod, kBiped, kPronk };
inline constexpr int kNumMachineStates = 7;
inline constexpr int kNumLocomotionModes = 6;   // LocomotionMode's enumerators

const char* ToString(MachineState s);   // "lying", "omni", ...
MachineState StateOf(LocomotionMode m);

// Largest number of timeline or transition records a machine keeps.
inline constexpr int kMaxModeRecords = 100000;

struct ModeInterval {
  MachineState mode = MachineState::kOmni;
  double t_enter_s = 0.0;
  double t_exit_s = std::numeric_limits<double>::quiet_NaN();   // NaN: still in it
};

struct TransitionRecord {
  MachineState from = MachineState::kOmni;
  MachineState to = MachineState::kOmni;
  double t_start_s = 0.0;
  double t_end_s = std::numeric_limits<double>::quiet_NaN();   // NaN: not finished
  bool ok = false;
  const char* reason = "";   // failed or refused: why (a string literal)
  // Smallest CoM margin inside the support polygon during it; NaN when it held no
  // quasi-static support (the mode reported none).
  double min_support_margin_m = std::numeric_limits<double>::quiet_NaN();
};

struct ModeMachineConfig {
  double request_timeout_s = 3.0;      // a request waits this long in omni for its preconditions
  double settle_s = 0.3;               // in omni at least this long before the next entry
  double rest_speed_mps = 0.08;        // body near rest: |v_WB| below this ...
  double rest_yaw_rate_radps = 0.25;   // ... and |w_B| below this
  double gait_lead_s = 0.3;            // a new gait starts this long after its request (every foot lands first)
  double rise_settle_s = 0.5;          // the stand-up rise is done this long after its profile ends
  double rise_time_s = 1.5;            // the stand controller's rise (control/stand_controller.h)
  OmniVelocityLimit omni_limit;        // what the hub is asked to do (omni_velocity_limit.h)
};

// The modes a build has, by role (mode_factory.h builds them).
struct ModeSet {
  std::unique_ptr<Controller> omni;   // the hub: the scenario's controller in omni's pose
  // lying -> omni without a caster mode: the stand-up. nullptr when the hub itself rises
  // from lying (controller: stand) or when there is a caster mode.
  std::unique_ptr<Controller> rise;
  // By LocomotionMode; omni's slot is empty (the hub); nullptr: not in this build.
  std::array<std::unique_ptr<ModeBehavior>, kNumLocomotionModes> modes;
  // A mode whose active phase runs on the behaviour's contact schedule (and its plan): the
  // contact stage then reads the behaviour's expectation, as in omni.
  std::array<bool, kNumLocomotionModes> on_schedule{};
};

class DynamicMode;   // behavior/dynamic_mode.h

// What the machine needs besides the control input.
struct MachineInput {
  ControlInput control;          // this cycle's; control.command carries the requests
  bool estimator_settled = false;
};

struct ModeMachineStart {
  MachineState state = MachineState::kOmni;   // lying, or the scenario's `mode:`
  std::size_t capacity = 16;                  // records of each kind (clamped to kMaxModeRecords)
};

class ModeMachine {
 public:
  // Configures every controller of `modes` with `context`; `behavior` owns the schedule the
  // machine restarts on gait changes. Allocates everything here.
  ModeMachine(ModeSet modes, Behavior* behavior, const ControllerContext& context, const ModeMachineStart& start,
              const ModeMachineConfig& config = {});
  ModeMachine(const ModeMachine&) = delete;
  ModeMachine& operator=(const ModeMachine&) = delete;

  // One control cycle: acts on the requests, runs the controller of the state and writes
  // its joint command. Never allocates, never throws.
  ControlStatus Update(const MachineInput& in, hal::JointCommand& out);
  // The contact stage's prior now: the behaviour's schedule (and plan) in omni and in modes
  // on it, the mode's own otherwise. Call before Update() each cycle.
  void Expect(double t_s, ContactExpectation* out) const;

  MachineState state() const { return state_; }
  bool in_transition() const { return open_ >= 0; }
  // The controller the machine runs now (the hub, a ModeBehavior, the rise).
  const Controller& controller() const { return *current_; }
  // The build's ModeBehavior of `mode` (nullptr for omni and for a mode not in this build),
  // e.g. for the tasks it performed (ModeBehavior::task).
  const ModeBehavior* mode_behavior(LocomotionMode mode) const { return modes_.modes[static_cast<int>(mode)].get(); }
  ModeBehavior* mode_behavior(LocomotionMode mode) { return modes_.modes[static_cast<int>(mode)].get(); }
  // The one commanding the limbs now, for its reference, name and stats: as controller(),
  // but the legged controller itself while the dynamic mode runs it (a scenario that starts
  // in dynamic sees its LocomotionController, as before the machine).
  const Controller& commanding() const;
  // omni's hub controller, to reconfigure between cycles (e.g. the MPC's payload, behavior/manip_carry.h).
  Controller& hub() { return *modes_.omni; }
  const std::vector<ModeInterval>& timeline() const { return timeline_; }
  int timeline_size() const { return timeline_count_; }
  const std::vector<TransitionRecord>& transitions() const { return transitions_; }
  int transitions_size() const { return transition_count_; }
  int dropped_records() const { return dropped_; }
  // How often a mode has asked, so far, for the estimator's height to be re-anchored on the
  // legs (ModeProgress::legs_anchor_height, counted on its rising edges); the Stack acts on
  // each new one.
  int height_anchor_requests() const { return height_anchor_requests_; }
  double height_anchor_feet_z_W_m() const { return height_anchor_z_W_m_; }   // the last one's
  // The records as they stand at t_end_s, closed (outside the cycle: allocates): the last
  // mode's t_exit_s, an unfinished transition "not completed by the end of the run", a goal
  // still waiting for its preconditions "the run ended before its preconditions held".
  void Report(double t_end_s, std::vector<ModeInterval>* timeline, std::vector<TransitionRecord>* transitions) const;

 private:
  ModeBehavior* Mode(MachineState s) const;
  void Enter(MachineState s, double t_s);
  int Open(MachineState from, MachineState to, double t_s);
  void Close(bool ok, const char* reason, double t_s);
  void Refuse(MachineState to, double t_start_s, double t_s, const char* reason);
  void StopGait(double t_s);
  bool AtRest(const ControlInput& in) const;
  void ActivateHub(const ControlInput& in);
  // The common preconditions of an entry from omni; false: *why.
  bool CanLeaveOmni(const MachineInput& in, const char** why) const;
  void TakeRequests(const MachineInput& in);

  ModeSet modes_;
  const DynamicMode* dynamic_ = nullptr;   // modes_'s dynamic mode, if built
  Behavior* behavior_;
  ModeMachineConfig config_;

  MachineState state_ = MachineState::kOmni;
  Controller* current_ = nullptr;
  ModeBehavior* mode_ = nullptr;   // the ModeBehavior running now, nullptr in omni and rising
  bool rising_ = false;            // lying -> omni
  bool safe_ = false;              // holding a failed mode's safe stand
  ControlStatus last_status_ = ControlStatus::kInactive;
  bool activated_ = false;         // the first cycle has activated the start state's controller
  double t_omni_s_ = 0.0;          // when omni was entered
  double t_rise_s_ = 0.0;

  bool has_goal_ = false;
  MachineState goal_ = MachineState::kOmni;
  double t_goal_s_ = 0.0;          // when the goal was requested (or omni reached on the way)
  bool gait_pending_ = false;      // a gait to start on reaching the goal
  GaitRequest gait_;
  GaitRequest resume_;             // the gait stood down for a request (back if it is refused in omni)

  std::vector<ModeInterval> timeline_;
  std::vector<TransitionRecord> transitions_;
  int timeline_count_ = 0, transition_count_ = 0, dropped_ = 0;
  int open_ = -1;                  // the transition in progress (index), -1: none
  bool anchoring_ = false;         // the mode's legs_anchor_height last cycle
  int height_anchor_requests_ = 0;
  double height_anchor_z_W_m_ = 0.0;
};

}  // namespace alphred

// Motion controllers share one interface with a lifecycle, so that the behaviour layer can
// switch between them (modes, transitions, tasks) and give each only the limbs it claims:
//
//   Configure(context)  once, at start-up: binds the shared inputs (contact schedule, plan,
//                       support mailbox); may allocate and throw.
//   Activate(in)        takes over the claimed limbs from the robot's state now (the stance
//                       controller latches the measured feet, the locomotion controller its
//                       references); allocates nothing.
//   Update(in, out)     at the controller's rate: writes the joint commands of the claimed
//                       limbs (leaves the others untouched) and says how it went. Never
//                       allocates, never throws, never writes a non-finite value.
//   Deactivate()        hands the limbs back; Update() then writes nothing until Activate().
//   Reset()             back to the configured state: a latched safe stand is left, the next
//                       Activate() starts afresh.
//
// Diagnostics come in one ControllerStats; the contact estimate is not the controller's
// (estimate/contact_stage.h) and reaches it in ControlInput.
#pragma once

#include <array>

#include "control/control_command.h"
#include "core/mailbox.h"
#include "core/timing_buffer.h"
#include "core/types.h"
#include "estimate/body_state.h"
#include "estimate/contact_stage.h"
#include "hal/robot_io.h"

namespace alphred {

class GaitSchedule;
class PlanTracker;

// What the controller is trying to achieve now, for logs and plots (D Fig. 4.9-4.12).
struct BodyReference {
  Vec3 p_WB_m = Vec3::Zero();
  Vec3 rpy_rad = Vec3::Zero();       // ZYX Euler angles (roll, pitch, yaw)
  Vec3 v_WB_mps = Vec3::Zero();
  Vec3 w_B_radps = Vec3::Zero();
  std::array<bool, kNumLimbs> contact{};   // desired contact per limb
  // Limb state machine state per limb (LimbState as an integer: 0 ST, 1 SW, 2 TD, 3 ETD,
  // 4 LTD, 5 LO, 6 ELO), -1 for controllers without one.
  std::array<int, kNumLimbs> limb_state{-1, -1, -1, -1};
};

struct ControlInput {
  double t_s = 0.0;
  const hal::SensorFrame* sensors = nullptr;
  const BodyState* state = nullptr;
  const ContactReport* contacts = nullptr;   // this cycle's contact stage
  ControlCommand command;
};

// The limbs a controller commands (true: claimed).
using LimbSet = std::array<bool, kNumLimbs>;
inline constexpr LimbSet kAllLimbs{true, true, true, true};

enum class ControlStatus {
  kRunning,     // commanding its limbs as designed
  kSafeStand,   // gave up (e.g. the MPC failed too often) and holds a damping stand until Reset()
  kInactive,    // not activated: wrote nothing
};

struct ControllerStats {
  int solver_failures = 0;
  // Wall-clock time of the optimizer's own cycles (formulate + solve), nullptr without one.
  const TimingBuffer* solve_timings = nullptr;
  bool safe_stand = false;   // in the safe damping stand now
};

// What a controller is wired to (the behaviour layer's shared state). Null entries: not
// available (no schedule for the stand controller, no plan on the straight line).
struct ControllerContext {
  const GaitSchedule* schedule = nullptr;   // the one contact schedule (behavior/)
  const PlanTracker* plan = nullptr;         // the plan being executed (planner: zmp_qp | nlp)
  Mailbox<SupportState>* support = nullptr;  // the controller's report to the contact stage and estimator
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual const char* name() const = 0;
  virtual LimbSet claimed_limbs() const { return kAllLimbs; }

  virtual void Configure(const ControllerContext& context) { context_ = context; }
  virtual void Activate(const ControlInput& in) = 0;
  virtual void Deactivate() { active_ = false; }
  virtual void Reset() = 0;
  // Never allocates, never throws; writes a finite command for the claimed limbs.
  virtual ControlStatus Update(const ControlInput& in, hal::JointCommand& out) = 0;

  virtual const BodyReference& reference() const = 0;
  virtual ControllerStats stats() const { return {}; }
  bool active() const { return active_; }

 protected:
  ControllerContext context_;
  bool active_ = false;
};

}  // namespace alphred

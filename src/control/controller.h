// Motion controllers share one interface: at their own rate they turn the state estimate,
// the sensors and the user's command into a joint command for the HAL.
#pragma once

#include "core/timing_buffer.h"
#include "core/types.h"
#include "estimate/body_state.h"
#include "hal/robot_io.h"

namespace alphred {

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

// Desired body velocity from the user (body frame, D 2.3).
struct VelocityCommand {
  double vx_mps = 0.0;
  double vy_mps = 0.0;
  double yaw_rate_radps = 0.0;
};

struct ControlInput {
  double t_s = 0.0;
  const hal::SensorFrame* sensors = nullptr;
  const BodyState* state = nullptr;
  VelocityCommand command;
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual const char* name() const = 0;
  // Never allocates, never throws; writes a finite command.
  virtual void Update(const ControlInput& in, hal::JointCommand& out) = 0;
  virtual const BodyReference& reference() const = 0;
  virtual int solver_failures() const { return 0; }
  // Wall-clock time of the optimizer's own cycles (formulate + solve), if it has one.
  virtual const TimingBuffer* solve_timings() const { return nullptr; }
  // True once the controller has given up and holds a safe damping stand.
  virtual bool in_safe_stand() const { return false; }
  // Probability that each foot is on the ground, for the state estimator. Controllers
  // without a contact estimator report the switches of their last input (1 or 0).
  virtual std::array<double, kNumLimbs> contact_probability() const { return last_switches_; }

 protected:
  // Call at the start of Update() so the default contact_probability() has something to say.
  void RememberSwitches(const hal::SensorFrame& s) {
    for (int i = 0; i < kNumLimbs; ++i) last_switches_[i] = s.contact[i] ? 1.0 : 0.0;
  }

 private:
  std::array<double, kNumLimbs> last_switches_{};
};

}  // namespace alphred

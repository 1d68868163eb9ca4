// Periodic contact schedule per leg (D 3.1): each leg alternates a stance of T_stance and a
// swing of T_swing, shifted by a per-leg phase offset; C_i(t) is the contact indicator of
// D (3.2). Times are in seconds of the controller clock (the same clock as SensorFrame::t_s).
//
// Timing. T = T_stance + T_swing is the gait period and beta = T_stance / T the duty factor.
// Leg i touches down at t_start + (k + o_i) T (k integer), o_i in [0, 1) its phase offset,
// so its cycle phase is
//   theta_i(t) = frac((t - t_start) / T - o_i),
// and it is in stance (C_i = 1) for theta_i in [0, beta), in swing (C_i = 0) for theta_i in
// [beta, 1). D (3.1)'s time vectors T_i are the liftoff/touchdown instants of this function.
//
// Phase offsets by limb role (LimbRole: the corner a limb serves in the default heading,
// robot.yaml `limbs[].role`), so a robot numbered otherwise trots on the same pairs
// (GaitPhaseOffsetsByRole(); FL front-left, FR front-right, HL hind-left, HR hind-right):
//   stand        always in stance (timing ignored)
//   trot         FL: 0, HR: 0, FR: 1/2, HL: 1/2   the diagonal pairs (LimbRoles::TrotPairs)
//   flying_trot  as trot; with T_stance < T_swing both pairs are airborne for
//                (T_swing - T_stance) / 2 after each pair's liftoff (D 4.3.6.2: 0.12/0.16 s)
//   pace         FL: 0, HL: 0, FR: 1/2, HR: 1/2   same-side pairs
//   bound        FL: 0, FR: 0, HL: 1/2, HR: 1/2   front pair, hind pair
//   walk, amble  HL: 0, FL: 1/4, HR: 1/2, FR: 3/4 lateral sequence: LH, LF, RH, RF touch down a
//                quarter period apart. Walk and amble differ only in the timing the scenario
//                gives: T_swing <= T/4 (beta >= 3/4) lifts one foot at a time (a walk), a
//                shorter stance overlaps swings (an amble, two or three feet down).
//   pronk        all 0: all four together.
//
// Evaluation functions allocate nothing and throw nothing (ALPHRED_CHECK guards the leg
// index and the prediction size, programming errors).
#pragma once

#include <array>
#include <string>

#include "core/types.h"
#include "model/robot_parts.h"

namespace alphred {

// The gait, the one enum for the scenario (`gait:`), the commands and the schedules.
enum class GaitType { kStand, kWalk, kTrot, kPace, kBound, kAmble, kPronk, kFlyingTrot };

inline constexpr int kNumGaitTypes = 8;

// The scenario spelling: "stand", "walk", "trot", "pace", "bound", "amble", "pronk", "flying_trot".
// Its inverse is the reader's (gait/gait_config.h ReadGaitType): a gait is a GaitType
// everywhere past the file.
const char* ToString(GaitType gait);

// Phase offsets o in [0, 1) per role, indexed by LimbRole (see the table above).
std::array<double, kNumLimbRoles> GaitPhaseOffsetsByRole(GaitType gait);
// Per-leg phase offsets o_i = GaitPhaseOffsetsByRole(gait)[role of limb i].
std::array<double, kNumLimbs> GaitPhaseOffsets(GaitType gait, const LimbRoles& roles);

// Where one leg is in its cycle at one time.
struct LegPhase {
  bool in_stance = true;          // C_i(t), D (3.2)
  double phase = 0.0;             // elapsed fraction of the current stance or swing, [0, 1)
  double elapsed_s = 0.0;         // time since the current sub-phase began
  double remaining_s = 0.0;       // time left in the current sub-phase
  double duration_s = 0.0;        // T_stance or T_swing
  double time_to_touchdown_s = 0.0;   // until the next touchdown (after the coming swing if in stance)
  double time_to_liftoff_s = 0.0;     // until the next liftoff (after the coming stance if in swing)
};
// For the stand gait: in_stance, phase 0 and every time infinite (no liftoff ever comes).

using ContactPattern = std::array<bool, kNumLimbs>;

// Maximum number of stages a prediction holds (the MPC's horizon is at most this).
inline constexpr int kMaxGaitHorizon = 32;

// The schedule at t + k dt, k = 0 .. num_stages-1: C_i at each MPC stage (stages[k][i].in_stance)
// and, for swing legs, the swing phase at which the planned swing trajectory is evaluated.
struct GaitPrediction {
  int num_stages = 0;
  double t0_s = 0.0;
  double dt_s = 0.0;
  std::array<std::array<LegPhase, kNumLimbs>, kMaxGaitHorizon> stages{};

  bool contact(int k, int leg) const { return stages[k][leg].in_stance; }
};

class GaitSchedule {
 public:
  // stance_s, swing_s > 0 (throws ConfigError naming gait.stance_s / gait.swing_s otherwise;
  // ignored for stand). t_start_s: the time at which every leg's cycle phase is -o_i.
  // `roles` (the robot model's) gives each limb its offset; ALPHRED_CHECK that every limb
  // has a role of its own.
  GaitSchedule(GaitType gait, const LimbRoles& roles, double stance_s, double swing_s, double t_start_s = 0.0);

  // C_i(t), D (3.2).
  bool Contact(int leg, double t_s) const;
  ContactPattern Contacts(double t_s) const;
  LegPhase Phase(int leg, double t_s) const;
  // Fills out->stages[k][i] = Phase(i, t_s + k dt_s); ALPHRED_CHECK 0 < num_stages <= kMaxGaitHorizon.
  void Predict(double t_s, double dt_s, int num_stages, GaitPrediction* out) const;

  GaitType gait() const { return gait_; }
  double stance_s() const { return stance_s_; }
  double swing_s() const { return swing_s_; }
  double period_s() const { return stance_s_ + swing_s_; }
  // The phase origin: every leg's cycle phase is -o_i then (the gait starts).
  double start_s() const { return t_start_s_; }
  // beta = T_stance / T (1 for stand).
  double duty_factor() const;
  const std::array<double, kNumLimbs>& offsets() const { return offsets_; }

 private:
  // theta_i(t) in [0, 1).
  double CyclePhase(int leg, double t_s) const;

  GaitType gait_;
  double stance_s_, swing_s_, t_start_s_;
  std::array<double, kNumLimbs> offsets_;
};

}  // namespace alphred

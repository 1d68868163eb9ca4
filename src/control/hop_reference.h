// The vertical reference of a pronk (D Fig. 2.4e): all four feet push together, then the
// body flies. D gives no numbers for the pronk; this is the profile we design so that the
// MPC's reference is one the single rigid body can follow through its flight stages (where
// the MPC has no force at all, mpc_problem.h: zero inputs, the ballistic body).
//
// One hop of the schedule is a stance of T_s (every foot down) and a flight of T_f (every
// foot up). Over the flight the CoM is ballistic; a symmetric arc that lifts off and lands at
// the same height z_td needs the take-off speed
//   v0 = g T_f / 2,   apex z_td + g T_f^2 / 8.
// Over the stance, tau in [0, T_s] since touchdown, the vertical velocity turns from -v0 to
// +v0 along a half cosine, so the legs take the landing and give the push with no jump in
// force (the acceleration is zero at touchdown and liftoff):
//   vz(tau) = -v0 cos(pi tau / T_s),
//   z(tau)  = z_td - (v0 T_s / pi) sin(pi tau / T_s),
//   az(tau) = (pi v0 / T_s) sin(pi tau / T_s) >= 0.
// Impulse over a hop: the mean of m (g + az) over the stance is m g (1 + T_f / T_s), exactly
// the weight carried over the whole period T_s + T_f (the push pays for the flight).
// Flight, tau in [0, T_f] since liftoff:
//   vz(tau) = v0 - g tau,   z(tau) = z_td + v0 tau - g tau^2 / 2.
// z_td is the stance's nominal height (the mode pose's base height over the ground): the
// legs touch down at the nominal stance and dip by v0 T_s / pi during the stance.
//
// Pure functions; no allocation, no exceptions.
#pragma once

#include "gait/gait_schedule.h"

namespace alphred {

struct HopVertical {
  double dz_m = 0.0;     // z - z_td, world
  double vz_mps = 0.0;   // world
  double az_mps2 = 0.0;  // world, the reference's vertical acceleration
};

// v0 = g T_f / 2.
double HopTakeoffSpeed(double flight_s, double gravity_mps2);

// The profile above at one phase of the hop: `phase` is the pronk's common leg phase (every
// leg has the same, GaitSchedule offsets all 0): in stance, elapsed_s is tau since
// touchdown; in swing (flight), tau since liftoff. stance_s = T_s, flight_s = T_f > 0.
HopVertical HopVerticalAt(const LegPhase& phase, double stance_s, double flight_s, double gravity_mps2);

}  // namespace alphred

// Random stagewise QPs shaped like the MPC's (D 4.3): nx = 13 (state [Theta, p, omega, v, g]),
// 3 forces per stance foot, the friction pyramid D (4.36) as D rows and f_z bounds as input
// bounds. Used by the conformance tests and qp_bench until recorded MPC problems exist.
#pragma once

#include <cstdint>

#include "qp/stagewise_qp.h"

namespace alphred::qp {

struct RandomQpOptions {
  // The rigid body whose dynamics the stages linearize: a robot's mass (kg) and body-frame
  // principal inertia (kg m^2), from its model (MakeRandomMpcQp checks both are > 0).
  double mass_kg = 0.0;
  Eigen::Vector3d inertia_kgm2 = Eigen::Vector3d::Zero();
  int horizon = 10;
  int stance_feet = 2;       // 2 (trot pairs alternating every 3 stages) or 4
  double mu = 0.4;           // friction coefficient, D Table 4.1
  double fz_min = 10.0;      // N, D Table 4.1
  double fz_max = 200.0;     // N
  // Scale of the initial velocity error (m/s, rad/s): larger makes friction rows active.
  double disturbance = 0.3;
  int flight_first = -1;     // stages [flight_first, flight_first + flight_count): no stance
  int flight_count = 0;
  // Scale of the random perturbation of A's top-left 12 x 12 block (every entry). 0 keeps
  // the SRB structure exactly (A = I + 14 entries, the same on every stage), which the
  // Riccati backend's sparse products exploit.
  double a_perturbation = 1e-3;
};

// Deterministic in `seed`. Dynamics: the single-rigid-body model linearized about a random
// yaw with dt = 0.03 s (options.mass_kg, options.inertia_kgm2) and random footholds, plus a random perturbation of A
// (options.a_perturbation) and of B (1e-4) so no structure is assumed; Q symmetric positive definite (diagonal weights plus a random
// low-rank part), q = -Q x_ref; R positive definite around 1e-4.
void MakeRandomMpcQp(std::uint64_t seed, const RandomQpOptions& options, StagewiseQp& qp);

}  // namespace alphred::qp

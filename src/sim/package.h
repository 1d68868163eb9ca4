// Packages (scenario `packages:`, DESIGN.md; D 5): free boxes on the ground or on a terrain
// box (a shelf), with a mass, a friction coefficient and faces that yield to a clamp.
//
// Package frame P: origin at the box's centre, x along its length, y across its width (the two
// faces the pads clamp, D 5.2), z up; turned by yaw_deg about the world z. Each ±y face is a
// thin plate (kFacePlateThicknessM, kFacePlateMassFraction of the mass each) on a slide joint
// along its outward normal with a preloaded spring: it stays flush until the inward force
// exceeds face_yield_n, then gives way with face_stiffness_npm, at most kFaceTravelM:
//   deflection x(F) = 0 for F <= F_y,  (F - F_y) / k for F_y < F < F_y + k x_max.
// That is the "flex" auto-clamp waits for (D 5.2.1): the pad's position error stops shrinking
// until F_y, then shrinks again. The core's inertia is chosen so that the whole package (core
// and both plates at rest) has the uniform box's mass and inertia, D (5.2), about its centre.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/types.h"

namespace alphred::sim {

inline constexpr double kFacePlateThicknessM = 0.004;
inline constexpr double kFacePlateMassFraction = 0.1;   // of the package's mass, each
inline constexpr double kFaceTravelM = 0.02;            // how far a face can be pushed in
inline constexpr double kFaceDampingRatio = 0.5;        // of the plate's spring-mass
inline constexpr double kFacePlateGapM = 0.001;         // plates stop this short of the box's top and bottom
inline constexpr double kPackageTorsionArmM = 0.015;    // torsional friction mu * this (a pad's 2/3 r)
// The faces' travel limit holds the spring's preload: MuJoCo's default (0.02 s) would let it
// sink centimetres into the limit; 2 ms (two steps, the stiffest MuJoCo advises) a fraction of a mm.
inline constexpr double kFaceLimitTimeConstantS = 0.002;
// MuJoCo's limit force scales with the plate's mass: with the default impedance (dmax 0.95) an
// empty box's 0.01 kg plate rested 0.5 mm out past its travel's end under the 15 N preload and
// came back as the pads pressed, 1 mm of the pair below the yield, which auto-clamp read as the
// flex (at 13.1 N). dmax 0.995 keeps it to a third of that: the flex is the yield's. The same
// impedance from the limit's first micrometre on (dmin = dmax; with dmin 0.95 over the first mm
// of penetration the empty box with 32.7 N faces, scenarios/pick_box4_stiff.yaml's, had its
// plates 2.5 mm out past the limit while clamped).
inline constexpr double kFaceLimitImpedanceMin = 0.995;
inline constexpr double kFaceLimitImpedanceMax = 0.995;
// The package's contacts (with the pads above all): MuJoCo's soft friction lets a held box
// creep down through a grip well inside the cone (1 kg between two 14 N pads at mu 0.6 slid
// 1.4 cm in 1.5 s with MuJoCo's default solimp, dmin 0.9 / dmax 0.95): the creep scales with
// (1 - d) / d, so the package's geoms take d 0.99-0.999 (docs/manipulation.md "The grip's creep").
inline constexpr double kPackageImpedanceMin = 0.99, kPackageImpedanceMax = 0.999;

struct PackageConfig {
  std::string name;                            // [A-Za-z0-9_]+, unique
  std::array<double, 3> size_m{0.31, 0.215, 0.14};   // full length (x), width (y), height (z) in P
  double mass_kg = 1.0;
  std::array<double, 3> pos_W_m{0.0, 0.0, 0.07};     // centre, world
  double yaw_deg = 0.0;
  double friction = 0.6;                       // against everything it touches (pads, ground, back)
  double face_stiffness_npm = 2000.0;          // k of each face's spring, N/m
  double face_yield_n = 15.0;                  // F_y: the spring's preload, N
};

// Mass properties of the parts, P frame at rest: the core box and one plate (the other is its
// mirror). inertia about each part's own CoM, principal axes along P.
struct PackageParts {
  double core_mass_kg = 0.0, plate_mass_kg = 0.0;
  Vec3 core_half_size_m = Vec3::Zero(), plate_half_size_m = Vec3::Zero();
  double plate_centre_y_m = 0.0;                 // +y plate's centre; the other at -y
  Vec3 core_inertia_kgm2 = Vec3::Zero(), plate_inertia_kgm2 = Vec3::Zero();
  double face_damping_nspm = 0.0;
};

// D (5.2): the uniform box's principal moments about its centre.
Vec3 BoxInertia(double mass_kg, const std::array<double, 3>& size_m);
// The parts of `p`; throws std::invalid_argument when no physical core inertia fits (the
// loader's limits keep every accepted package away from that).
PackageParts PackagePartsOf(const PackageConfig& p);
// Empty when `p` can be simulated with physics step dt_s; else the problem, naming the key
// (the face's spring-mass must stay well inside the explicit integrator's stability: w dt <= 0.5).
std::string PackageProblem(const PackageConfig& p, double dt_s);

// MJCF names: body (with its free joint and core geom) `package_<name>`; plates and their
// joints `package_<name>_face_p` (+y) and `_face_n` (-y).
std::string PackageBodyName(const std::string& name);
// The worldbody MJCF of one package. `ground_solref`: the terrain's, so it sits the same.
std::string PackageXml(const PackageConfig& p, double contact_time_constant_s, double contact_damping_ratio);

}  // namespace alphred::sim

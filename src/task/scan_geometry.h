// The package's dimensions from the two side IR sensors (Sharp GP2Y0A21YK) swept over it,
// D 5.2.3: width from the two sides, height by moving up until the box is no longer seen,
// length by the two edges along X; the CoM assumed at the geometric centre; a side that
// cannot be scanned deduced from known packages. Pure functions over a recorded series.
//
// Frame K, the package frame of D Fig. 5.3 (P is a plan's frame in docs/notation.md): X along
// the box's length (the approach direction), Y across it from the right face (-Y) to the left face (+Y), Z up from the
// support the box rests on (z = 0 the ground or the shelf). The caller expresses every sensor
// pose in K (forward kinematics of the end-effectors). The left sensor looks along -Y at the
// left face, the right one along +Y at the right face.
//
// A reading is a face hit when the sensor flags it valid, its range lies in the window
// [min_m, max_m] (the GP2Y0A21YK folds back below 10 cm: a closer face reads as farther, so
// the scan is planned to keep every beam on the face beyond min_m + margin, see
// EndEffectorStandoff), and its hit point h = p + r d lies within gate_m of the face plane
// (the beam may see the other limb or the background once it has cleared the box).
// An edge lies between the last hit and the first of min_miss_run misses: at the midpoint of
// the hit point and the miss's beam crossing of the face plane, less the beam's half-width at
// the face (the sensor keeps seeing the face while any of its spot is on it; 0 for a ray
// model such as MuJoCo's rangefinder).
// No allocation (std::span over the caller's samples).
#pragma once

#include <array>
#include <span>

#include "core/types.h"

namespace alphred::task {

// One reading of one sensor.
struct RangeSample {
  Vec3 p_KS_m = Vec3::Zero();   // sensor point in K
  Vec3 d_K = Vec3::UnitX();     // unit beam direction in K
  double range_m = 0.0;         // along the beam
  bool valid = false;           // the sensor's own flag (a fresh reading)
};

struct ScanParams {
  double min_range_m = 0.10;        // GP2Y0A21YK datasheet window 10-80 cm
  double max_range_m = 0.80;
  double gate_m = 0.02;             // |hit - face plane| accepted as the face
  double beam_half_width_m = 0.0;   // of the spot at the face (0: a ray)
  int min_miss_run = 3;             // consecutive misses that end the face
  int min_hits = 5;                 // readings needed for a width
};

enum class ScanStatus {
  kOk,
  kTooFewHits,   // not enough face readings (out of the window, or the beams missed the box)
  kNoEdge,       // the sweep never left (or never reached) the face
};
const char* ToString(ScanStatus status);

// The face hit of one reading against nothing (window and flag only): h = p + r d.
bool InWindow(const RangeSample& s, const ScanParams& params);
Vec3 HitPoint(const RangeSample& s);

struct WidthScan {
  ScanStatus status = ScanStatus::kTooFewHits;
  double left_face_y_m = 0.0;    // mean hit y of the left sensor
  double right_face_y_m = 0.0;
  double width_m = 0.0;          // left - right
  double centre_y_m = 0.0;
  double left_std_m = 0.0, right_std_m = 0.0;   // spread of the hits
};

// Width: the two sides' mean face planes (in-window readings only).
WidthScan EstimateWidth(std::span<const RangeSample> left, std::span<const RangeSample> right,
                        const ScanParams& params);

struct EdgeScan {
  ScanStatus status = ScanStatus::kNoEdge;
  double edge_m = 0.0;           // the edge's coordinate along the swept axis
  double half_step_m = 0.0;      // half the distance between the last hit and the first miss
  int last_hit = -1, first_miss = -1;   // sample indices
};

// The first end of the face along `axis` (0 x, 1 y, 2 z) in a sweep, face plane y = face_y_m:
// leaving: the sweep starts on the face and the edge is where it leaves it (the top in an
// upward sweep, the far end along X); entering: the sweep starts off the box and the edge is
// where it first meets it (then min_miss_run reads as the hits needed to confirm).
EdgeScan FindFaceEdge(std::span<const RangeSample> sweep, double face_y_m, int axis, bool leaving,
                      const ScanParams& params);

struct BoxScan {
  Vec3 size_m = Vec3::Zero();        // length (X), width (Y), height (Z)
  Vec3 centre_K_m = Vec3::Zero();    // geometric centre: the CoM assumed by D 5.2.3
  std::array<bool, 3> measured{};    // which of size_m came from the scan
  std::array<bool, 3> deduced{};     // which came from a known package (DeduceFromKnownSizes)
};

// Combines the parts: width and the face planes, the top's height above the support z = 0
// (from the upward sweep of either sensor), and the front and back edges along X (a sweep
// along +X that enters the face and leaves it). A part whose status is not kOk leaves its
// dimension unmeasured (measured[] false, size 0).
BoxScan CombineScan(const WidthScan& width, const EdgeScan& top, const EdgeScan& front, const EdgeScan& back);

// D 5.2.3's last paragraph: with exactly two dimensions measured, the third from the known
// package whose other two edges match them best (the smallest larger deviation of the two, in
// any order), within tol_m. False when none matches (or not exactly two were measured); scan
// unchanged then.
bool DeduceFromKnownSizes(std::span<const Vec3> known_sizes_m, double tol_m, BoxScan* scan);

// The scan's standoff: the end-effector's distance from the face (m) that puts the beam's
// range at min_range_m + margin_m, for a sensor set back `setback_m` behind the end-effector
// along its beam (robot_parts.h IrSensors: 5 cm up the tibia).
double EndEffectorStandoff(const ScanParams& params, double setback_m, double margin_m);

}  // namespace alphred::task

// Vision footstep adjuster (D 3.4.2, which the dissertation leaves unwritten; design in
// docs/perception.md): moves a nominal foothold to the closest safe cell of the elevation
// map within reach and scores how much the exact spot matters.
//
// A cell c (centre x_c, height h_c) is safe when
//   known:      every cell of the patch (disk of patch_radius around c) has been seen
//               (unknown ground is never safe);
//   slope:      the least-squares plane h = a + b dx + c dy over the patch tilts at most
//               max_slope: atan(sqrt(b^2 + c^2)) <= max_slope;
//   roughness:  the rms residual of that plane is at most max_roughness;
//   edges:      no edge cell lies within min_edge_distance of c, an edge cell being a known
//               cell whose height differs from a known 4-neighbour's by more than edge_height
//               (both sides of a step are edges: the top rim and the floor at its foot), or
//               an unknown cell (the unseen floor behind a block is its shadow: a drop);
//   step:       |h_c - z_liftoff| <= max_step_height (when the liftoff height is given).
// A candidate must also be within reach, |p_c - p_hip| <= reach (p_c = (x_c, h_c + r_foot),
// the foot-sphere centre), and within search_radius of the nominal foothold.
// Result: the nominal itself (x, y kept, z from the map) when its cell is a safe candidate;
// else the centre of the safe candidate closest to it in x-y (kMoved); else kNoSafeCell, or
// kUnseen when nothing near has been seen to step (the caller may then assume it is level).
// Score, from the clearance C of the result (x-y distance from its cell to the nearest
// unsafe cell, >= one cell):
//   alpha = clamp(1 - (C - res) / (alpha_radius - res), 0, 1)
// so alpha = 0 where the ground is safe for alpha_radius around (anywhere near is fine) and
// alpha = 1 next to unsafe ground (this exact spot is needed). It weighs the foothold cost of
// the NLP, D (3.30). kNoSafeCell returns alpha = 1.
// Adjust() allocates nothing and throws nothing.
#pragma once

#include <vector>

#include "core/types.h"
#include "model/robot_model.h"
#include "perception/elevation_map.h"

namespace alphred::perception {

struct FootholdAdjusterConfig {
  double foot_radius_m = 0.02;          // footholds are foot-sphere centres (gait/footstep_planner.h)
  double search_radius_m = 0.15;        // farthest a foothold moves; also the NLP's reach disc
  double patch_radius_m = 0.04;         // plane-fit patch: the foot sphere's contact area and margin
  double max_slope_deg = 25.0;          // mu = 0.4 (D Table 4.1) holds a foot up to atan(0.4) = 22 deg
                                        // without the normal force's help; ours adds some margin
                                        // for the leg's push being along the slope
  double max_roughness_m = 0.008;       // rms residual: a foot of radius 2 cm rocks on more
  double edge_height_m = 0.02;          // jump between neighbour cells (2 cm over 2 cm: 45 deg)
  double min_edge_distance_m = 0.05;    // foot radius + 3 cm: map error and touchdown error
  double max_step_height_m = 0.16;      // the 0.14 m cinder block of D 3.3.1, with margin
  double alpha_radius_m = 0.10;         // clearance at which alpha reaches 0
};

// Config with the robot's foot radius.
FootholdAdjusterConfig MakeFootholdAdjusterConfig(const RobotModel& robot);

// Upper bound on the hip-yaw-origin to foot-centre distance, l0 + l1 + l2 (the leg straight
// out along its yaw link; ALPHRED-2: 0.665 m). A request's reach should keep a margin below it.
double LegLengthM(const RobotModel& robot);

struct FootholdRequest {
  Vec3 p_nominal_W_m = Vec3::Zero();    // nominal foothold (foot-sphere centre); z is not used
  Vec3 p_hip_W_m = Vec3::Zero();        // hip-yaw axis origin of the leg at touchdown
  double reach_m = 0.0;                 // largest hip-to-foot-centre distance allowed
  double z_liftoff_W_m = 0.0;           // foot-centre height it steps from; NaN: no step limit
};

enum class FootholdStatus {
  kKept,         // the nominal is safe: x, y unchanged
  kMoved,        // moved to the closest safe cell
  kNoSafeCell,   // nothing safe within reach and search radius: nominal returned, alpha 1
  kUnseen,       // as kNoSafeCell, but the nominal's cell is unknown and the known cells
                 // within the search radius span less than edge_height: ground not seen yet
                 // (under the robot at the start), not a drop; nominal returned, alpha 1
  kBadInput,     // non-finite request, reach <= 0, or a map of another resolution
};
const char* ToString(FootholdStatus s);

struct FootholdResult {
  FootholdStatus status = FootholdStatus::kNoSafeCell;
  Vec3 p_W_m = Vec3::Zero();       // adjusted foothold, foot-sphere centre (z = map height + r)
  double alpha = 1.0;              // in [0, 1]
  double moved_m = 0.0;            // x-y distance from the nominal
  // The terrain at the result (NaN for kNoSafeCell): for plots and logs.
  double slope_rad = 0.0;
  double roughness_m = 0.0;
  double clearance_m = 0.0;        // C above (capped at alpha_radius)
};

class FootholdAdjuster {
 public:
  // Sizes the workspace for the config's radii at the map's resolution (allocates).
  FootholdAdjuster(const FootholdAdjusterConfig& config, double map_resolution_m);

  FootholdResult Adjust(const ElevationMap& map, const FootholdRequest& request);
  // Adjusts `n` requests into `out` (e.g. the 8 footholds of a plan, D 3.4).
  void AdjustAll(const ElevationMap& map, const FootholdRequest* requests, int n, FootholdResult* out);

  const FootholdAdjusterConfig& config() const { return config_; }

 private:
  struct Offset {
    int dx, dy;
    double dist_m;
  };
  int Slot(int dx, int dy) const { return (dx + r_h_) + w_ * (dy + r_h_); }
  // Safety and plane of the cell at offset (dx, dy) from the window centre.
  bool TerrainSafe(int dx, int dy, double* slope_rad, double* roughness_m) const;

  FootholdAdjusterConfig config_;
  double res_;
  int r_safe_, r_edge_, r_h_, w_;     // window radii (cells) and width
  std::vector<Offset> patch_, edge_disk_, search_disk_, alpha_disk_;   // sorted by distance
  std::vector<float> h_;              // w x w heights around the nominal cell
  std::vector<char> known_, edge_;    // w x w
  std::vector<signed char> safe_;     // w x w: -1 not evaluated, 0 unsafe, 1 safe (terrain + step)
};

}  // namespace alphred::perception

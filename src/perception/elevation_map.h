// Robot-centric 2.5D elevation map (after Fankhauser et al. 2014, "Robot-centric elevation
// mapping with uncertainty estimates"): a square grid of cells aligned with the world axes,
// centred on the robot and recentred as it moves by shifting a circular buffer, each cell a
// height h (m, world z of the terrain surface) with a variance sigma^2 (m^2), unknown until a
// depth point falls in it.
//
// Cells: world cell (ix, iy) = (floor(x / res), floor(y / res)) covers
// [ix res, (ix + 1) res) x [iy res, (iy + 1) res); the map holds the N x N world cells
// origin + [0, N), stored at buffer slot (ix mod N, iy mod N), so a recentre clears only the
// rows and columns that enter (O(N) per cell of motion) and never moves data.
//
// Fusion of one depth point p_W = p_WC + d R_WC r_C (depth_image.h) into its cell:
//   measurement variance  sigma_p^2 = (k d^2 |(R_WC r_C)_z|)^2 + sigma_min^2
//     (the depth noise sigma_d = k d^2 of the sensor moves the point along its ray, of
//      which (R_WC r_C)_z per unit depth is vertical; sigma_min covers pose error and
//      the cell's extent),
//   Mahalanobis gate      m = |z - h| / sqrt(sigma^2 + sigma_p^2),
//   m <= gate:            Kalman update (a 1D filter with no process model):
//                           h <- (sigma_p^2 h + sigma^2 z) / (sigma^2 + sigma_p^2),
//                           sigma^2 <- sigma^2 sigma_p^2 / (sigma^2 + sigma_p^2);
//   m > gate, z above h:  the point wins (h <- z, sigma^2 <- sigma_p^2): the top of what is
//                         in the cell is what a foot lands on, and the terrain may have changed;
//   m > gate, z below h:  same frame: ignored (the side face of a box under its top edge);
//                         a later frame: sigma^2 += multi_height_noise, so that a height no
//                         longer seen from there eventually yields.
// Allocation-free after construction; nothing throws after construction.
#pragma once

#include <cstdint>
#include <vector>

#include "core/types.h"
#include "estimate/body_state.h"
#include "hal/depth_image.h"

namespace alphred::perception {

inline constexpr int kMaxMapCells = 512;   // per side

struct ElevationMapConfig {
  double resolution_m = 0.02;      // cell edge
  int size_cells = 150;            // cells per side (3 m at 2 cm), at most kMaxMapCells
  // Sensor model of the depth points: sigma_d = noise_frac_at_2m d^2 / 2 m (the D435's 2 %
  // at 2 m, hal/depth_camera_config.h). Set to the camera's figure.
  double noise_frac_at_2m = 0.02;
  double min_sigma_m = 0.002;      // sigma_min above
  double gate = 3.0;               // Mahalanobis gate, in standard deviations
  double multi_height_noise_m2 = 1e-4;   // (1 cm)^2 added per disagreeing lower point
  int pixel_stride = 1;            // use every k-th column and row of a frame (1: all)
};

enum class MapUpdateStatus {
  kOk,
  kNoFrame,        // the image has no frame yet (t_s < 0)
  kInvalidFrame,   // intrinsics outside the image's capacity, or non-positive focal lengths
  kInvalidPose,    // non-finite or non-unit pose
};
const char* ToString(MapUpdateStatus s);

struct MapUpdateResult {
  MapUpdateStatus status = MapUpdateStatus::kOk;
  int points_fused = 0;        // Kalman updates
  int points_replaced = 0;     // cells taken over by a higher point
  int points_rejected = 0;     // lower points outside the gate
  int points_outside = 0;      // valid returns outside the map
};

struct MapCell {
  float height_m = 0.0f;
  float variance_m2 = 0.0f;    // +inf: unknown
  std::int32_t frame = -1;     // sequence of the frame that last touched the cell
};

class ElevationMap {
 public:
  explicit ElevationMap(const ElevationMapConfig& config = {});   // ALPHRED_CHECKs the sizes

  // Moves the map's centre to the cell holding p_xy_W (x, y, metres): cells that leave the
  // map are forgotten, cells that enter are unknown, the others keep their values.
  void Recentre(const Vec2& p_xy_W_m);
  // Recentres on the body and fuses every valid pixel of `image` (depth in (0, max_depth_m]),
  // seen from `body` (the pose at image.t_s). The frame's own sequence number separates frames for the gate rule.
  MapUpdateResult Update(const hal::DepthImage& image, const BodyState& body);
  // Forgets everything (all cells unknown).
  void Clear();

  // World cell holding (x, y); and the centre of world cell (ix, iy).
  int CellX(double x_W_m) const;
  int CellY(double y_W_m) const;
  Vec2 CellCentre(int ix, int iy) const;
  // True when world cell (ix, iy) is inside the map's window.
  bool Inside(int ix, int iy) const {
    return ix >= origin_x_ && ix < origin_x_ + n_ && iy >= origin_y_ && iy < origin_y_ + n_;
  }
  // True when the cell is inside and has been seen.
  bool Known(int ix, int iy) const;
  // The cell's data (ALPHRED_CHECK that it is inside).
  const MapCell& Cell(int ix, int iy) const;
  // Height of the cell holding (x, y), or NaN when it is unknown or outside.
  double HeightAt(double x_W_m, double y_W_m) const;

  const ElevationMapConfig& config() const { return config_; }
  double resolution_m() const { return res_; }
  int size_cells() const { return n_; }
  int origin_x() const { return origin_x_; }   // world cell of the window's low corner
  int origin_y() const { return origin_y_; }

 private:
  MapCell& MutableCell(int ix, int iy);
  void ClearColumn(int ix);
  void ClearRow(int iy);
  void Fuse(MapCell& cell, float z, float var, std::int32_t frame, MapUpdateResult* r) const;

  ElevationMapConfig config_;
  double res_;
  int n_;
  int origin_x_ = 0, origin_y_ = 0;
  std::vector<MapCell> cells_;   // n x n, slot (ix mod n) + n (iy mod n)
};

}  // namespace alphred::perception

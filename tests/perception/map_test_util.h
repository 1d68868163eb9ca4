// Test helpers: write exact heights into an elevation map through its public Update(), with
// one-pixel frames from a camera looking straight down above each cell.
#pragma once

#include <functional>
#include <memory>

#include "estimate/body_state.h"
#include "hal/depth_image.h"
#include "perception/elevation_map.h"

namespace alphred::perception::testing {

// R_BC of a camera looking straight down (z_C = -z_B, x_C = -y_B, y_C = -x_B).
inline Quat StraightDown() {
  Mat3 R;
  R << 0, -1, 0, -1, 0, 0, 0, 0, -1;
  return Quat(R);
}

// Fills world cells whose centres lie in [x0, x1] x [y0, y1] with height h(x, y) at the cell
// centre, exactly (the map must have a noise-free sensor model: noise_frac_at_2m = 0). The
// body stays at `centre`, so the map does not move.
inline void FillMap(ElevationMap* map, const Vec2& centre, double x0, double x1, double y0, double y1,
                    const std::function<double(double, double)>& h) {
  auto img = std::make_unique<hal::DepthImage>();
  img->intrinsics = {1, 1, 1.0, 1.0, 0.5, 0.5, 0.0, 100.0};
  img->q_BC = StraightDown();
  img->t_s = 0.0;
  BodyState body;
  body.p_WB_m = Vec3(centre.x(), centre.y(), 0.0);
  body.valid = true;
  constexpr double kCameraHeightM = 2.0;
  for (int iy = map->CellY(y0); iy <= map->CellY(y1); ++iy) {
    for (int ix = map->CellX(x0); ix <= map->CellX(x1); ++ix) {
      const Vec2 c = map->CellCentre(ix, iy);
      if (c.x() < x0 - 1e-9 || c.x() > x1 + 1e-9 || c.y() < y0 - 1e-9 || c.y() > y1 + 1e-9) continue;
      img->p_BC_m = Vec3(c.x() - centre.x(), c.y() - centre.y(), kCameraHeightM);
      img->depth_m[0] = static_cast<float>(kCameraHeightM - h(c.x(), c.y()));
      ++img->sequence;
      map->Update(*img, body);
    }
  }
}

}  // namespace alphred::perception::testing

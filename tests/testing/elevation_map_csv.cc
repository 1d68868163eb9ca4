#include "elevation_map_csv.h"

#include <cmath>
#include <cstdio>

namespace alphred::perception {

std::string ElevationMapCsv(const ElevationMap& map) {
  std::string out = "x_m,y_m,height_m,sigma_m\n";
  char row[96];
  for (int iy = map.origin_y(); iy < map.origin_y() + map.size_cells(); ++iy) {
    for (int ix = map.origin_x(); ix < map.origin_x() + map.size_cells(); ++ix) {
      if (!map.Known(ix, iy)) continue;
      const Vec2 c = map.CellCentre(ix, iy);
      const MapCell& cell = map.Cell(ix, iy);
      std::snprintf(row, sizeof(row), "%.3f,%.3f,%.5f,%.5f\n", c.x(), c.y(), cell.height_m,
                    std::sqrt(cell.variance_m2));
      out += row;
    }
  }
  return out;
}

}  // namespace alphred::perception

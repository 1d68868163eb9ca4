// The elevation map as text, for the perception tests that compare maps by eye and by value:
// one row per known cell, "x_m,y_m,height_m,sigma_m" (cell centre, world frame; sigma the
// standard deviation), after a header row. Allocates: not for the control cycle.
#pragma once

#include <string>

#include "perception/elevation_map.h"

namespace alphred::perception {

std::string ElevationMapCsv(const ElevationMap& map);

}  // namespace alphred::perception

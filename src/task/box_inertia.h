// Inertia of a uniform box about its centre, D (5.2): the package's, assumed of uniform density
// with its CoM at the geometric centre (D 5.2.3-5.2.4).
//   I = diag( m (y^2 + z^2) / 12,  m (x^2 + z^2) / 12,  m (x^2 + y^2) / 12 )
// with x, y, z the full edge lengths (m) along the box's own axes and m its mass (kg);
// kg m^2, about the centre, box axes.
#pragma once

#include "core/types.h"

namespace alphred::task {

// D (5.2). size_m: full edge lengths (x, y, z), m. Returns the diagonal (Ixx, Iyy, Izz).
Vec3 BoxInertia(double mass_kg, const Vec3& size_m);

}  // namespace alphred::task

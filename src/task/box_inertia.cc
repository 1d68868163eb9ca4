#include "task/box_inertia.h"

namespace alphred::task {

Vec3 BoxInertia(double mass_kg, const Vec3& size_m) {
  const Vec3 s2 = size_m.cwiseAbs2();
  return (mass_kg / 12.0) * Vec3(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y());   // D (5.2)
}

}  // namespace alphred::task

#include "task/payload.h"

#include "task/box_inertia.h"

namespace alphred::task {

Mat3 ParallelAxisTerm(const Vec3& d) { return d.squaredNorm() * Mat3::Identity() - d * d.transpose(); }

mpc::SrbBody AddPackage(const mpc::SrbBody& robot, const PackageOnBody& box) {
  const double m_R = robot.params.mass_kg, m_K = box.mass_kg;
  const double m = m_R + m_K;
  const Vec3 c = (m_R * robot.p_BC_m + m_K * box.p_BK_m) / m;
  const Mat3 I_K = box.R_BK * BoxInertia(m_K, box.size_m).asDiagonal() * box.R_BK.transpose();   // D (5.2)
  const Mat3 I = robot.params.InertiaMatrix() + m_R * ParallelAxisTerm(robot.p_BC_m - c) + I_K +
                 m_K * ParallelAxisTerm(box.p_BK_m - c);
  mpc::SrbBody out;
  out.params.mass_kg = m;
  out.params.gravity_mps2 = robot.params.gravity_mps2;
  // Symmetrized: the products are read from the upper triangle.
  out.params.inertia_kgm2 = I.diagonal();
  out.params.inertia_products_kgm2 = Vec3(0.5 * (I(0, 1) + I(1, 0)), 0.5 * (I(0, 2) + I(2, 0)), 0.5 * (I(1, 2) + I(2, 1)));
  out.p_BC_m = c;
  return out;
}

}  // namespace alphred::task

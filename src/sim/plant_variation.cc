#include "sim/plant_variation.h"

#include <Eigen/Geometry>

#include "core/yaml_values.h"

namespace alphred::sim {
namespace {

// Inertia of a point mass `mass_kg` at `r_m` about the origin: m (|r|² E - r rᵀ).
Mat3 PointInertia(double mass_kg, const Vec3& r_m) {
  return mass_kg * (r_m.squaredNorm() * Mat3::Identity() - r_m * r_m.transpose());
}

}  // namespace

PayloadConfig ReadPayloadConfig(const YamlMap& m) {
  PayloadConfig p;
  p.mass_kg = yaml::NonNegative(m, "mass_kg", p.mass_kg, kMaxPayloadKg);
  if (m.Has("offset")) {
    const std::array<double, 3> o = yaml::RequiredDoubles<3>(m, "offset");
    yaml::CheckEach(m, "offset", o, kMaxPayloadOffsetM);
    p.offset_B_m = Vec3(o[0], o[1], o[2]);
  }
  m.Finish();
  return p;
}

void AddPointMassToBody(mjModel* m, int body_id, double mass_kg, const Vec3& offset_B_m) {
  if (mass_kg <= 0.0) return;
  const double m_body = m->body_mass[body_id];
  const Vec3 com_body_B(m->body_ipos[3 * body_id], m->body_ipos[3 * body_id + 1], m->body_ipos[3 * body_id + 2]);
  const mjtNum* q = m->body_iquat + 4 * body_id;
  const Mat3 R_BI = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
  const Vec3 principal(m->body_inertia[3 * body_id], m->body_inertia[3 * body_id + 1], m->body_inertia[3 * body_id + 2]);
  const Mat3 I_body_B = R_BI * principal.asDiagonal() * R_BI.transpose();   // about the body's own CoM

  const double m_total = m_body + mass_kg;
  const Vec3 com_B = (m_body * com_body_B + mass_kg * offset_B_m) / m_total;
  const Mat3 I_B = I_body_B + PointInertia(m_body, com_body_B - com_B) + PointInertia(mass_kg, offset_B_m - com_B);

  // Principal axes: MuJoCo stores the inertia diagonal in a frame given by body_iquat.
  mjtNum I_rowmajor[9], eigval[3], eigvec[9], quat[4];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) I_rowmajor[3 * r + c] = 0.5 * (I_B(r, c) + I_B(c, r));
  mju_eig3(eigval, eigvec, quat, I_rowmajor);

  m->body_mass[body_id] = m_total;
  for (int k = 0; k < 3; ++k) {
    m->body_ipos[3 * body_id + k] = com_B[k];
    m->body_inertia[3 * body_id + k] = eigval[k];
  }
  for (int k = 0; k < 4; ++k) m->body_iquat[4 * body_id + k] = quat[k];
}

}  // namespace alphred::sim

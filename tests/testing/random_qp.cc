#include "testing/random_qp.h"

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "core/check.h"

namespace alphred::qp {

void MakeRandomMpcQp(std::uint64_t seed, const RandomQpOptions& o, StagewiseQp& qp) {
  ALPHRED_CHECK(o.stance_feet == 2 || o.stance_feet == 4, "stance_feet must be 2 or 4");
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const int nx = 13;
  ALPHRED_CHECK(o.mass_kg > 0.0 && (o.inertia_kgm2.array() > 0.0).all(), "mass and inertia must be > 0");
  const double dt = 0.03, mass = o.mass_kg, g = 9.81;
  const Eigen::Vector3d inertia = o.inertia_kgm2;
  qp.Resize(nx, o.horizon);

  const double yaw = 2.0 * M_PI * uni(rng);
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Matrix3d inv_inertia_w = Rz * inertia.cwiseInverse().asDiagonal() * Rz.transpose();

  Eigen::Matrix<double, 13, 1> x_ref = Eigen::Matrix<double, 13, 1>::Zero();
  x_ref[5] = 0.45;               // base height
  x_ref[9] = 0.4 * std::cos(yaw);
  x_ref[10] = 0.4 * std::sin(yaw);
  x_ref[12] = g;
  StateVector x0 = x_ref;
  for (int i = 0; i < 12; ++i) x0[i] += o.disturbance * (i < 6 ? 0.2 : 1.0) * normal(rng);
  qp.x0 = x0;

  // Nominal footholds (hip offsets 0.3 m, 0.45 m below the base) plus noise.
  std::array<Eigen::Vector3d, 4> feet;
  const double sx[4] = {1, 1, -1, -1}, sy[4] = {1, -1, 1, -1};
  for (int i = 0; i < 4; ++i) {
    feet[i] = Rz * Eigen::Vector3d(0.3 * sx[i] + 0.03 * normal(rng), 0.3 * sy[i] + 0.03 * normal(rng),
                                   -0.45 + 0.01 * normal(rng));
  }
  Eigen::Matrix<double, 13, 13> W = Eigen::Matrix<double, 13, 13>::Zero();
  const double w_diag[13] = {25, 25, 10, 1, 1, 50, 1, 1, 1, 1, 1, 1, 0};   // D Table 4.1-like
  for (int i = 0; i < 13; ++i) W(i, i) = w_diag[i] * (0.5 + uni(rng));
  Eigen::Matrix<double, 13, 2> L = Eigen::Matrix<double, 13, 2>::Random();
  L.row(12).setZero();
  W += 0.5 * L * L.transpose();
  W(12, 12) += 1e-6;   // the gravity state is constant: a tiny weight keeps Q definite

  for (int k = 0; k < o.horizon; ++k) {
    const bool flight = k >= o.flight_first && k < o.flight_first + o.flight_count;
    int stance[4];
    int ns = 0;
    if (!flight) {
      if (o.stance_feet == 4) {
        for (int i = 0; i < 4; ++i) stance[ns++] = i;
      } else if ((k / 3) % 2 == 0) {
        stance[ns++] = 0;
        stance[ns++] = 3;
      } else {
        stance[ns++] = 1;
        stance[ns++] = 2;
      }
    }
    qp.ResizeStage(k, 3 * ns, 4 * ns);
    QpStage& s = qp.stages[k];
    s.A.setIdentity();
    s.A.block<3, 3>(0, 6) = dt * Rz.transpose();   // Theta' = Rz' omega
    s.A.block<3, 3>(3, 9) = dt * Eigen::Matrix3d::Identity();
    s.A(11, 12) = -dt;                            // v_z' = -g
    for (int i = 0; i < 12; ++i) {
      for (int j = 0; j < 12; ++j) s.A(i, j) += o.a_perturbation * normal(rng);
    }
    for (int f = 0; f < ns; ++f) {
      const Eigen::Vector3d r = feet[stance[f]];
      Eigen::Matrix3d rx;
      rx << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
      s.B.block<3, 3>(6, 3 * f) = dt * inv_inertia_w * rx;
      s.B.block<3, 3>(9, 3 * f) = (dt / mass) * Eigen::Matrix3d::Identity();
      for (int i = 0; i < 12; ++i) {
        for (int j = 0; j < 3; ++j) s.B(i, 3 * f + j) += 1e-4 * normal(rng);
      }
      // Friction pyramid D (4.36): +-f_x - mu f_z <= 0, +-f_y - mu f_z <= 0 (world axes).
      for (int row = 0; row < 4; ++row) {
        const int axis = row / 2;
        const double sign = row % 2 == 0 ? 1.0 : -1.0;
        s.D(4 * f + row, 3 * f + axis) = sign;
        s.D(4 * f + row, 3 * f + 2) = -o.mu;
      }
      s.lbu[3 * f + 2] = o.fz_min;
      s.ubu[3 * f + 2] = o.fz_max;
    }
    s.Q = W;
    s.q = -(W * x_ref);
    for (int i = 0; i < s.nu(); ++i) s.R(i, i) = 1e-4 * (0.5 + uni(rng));
    if (s.nu() > 1) {
      s.R(0, 1) = s.R(1, 0) = 0.2 * std::min(s.R(0, 0), s.R(1, 1));
    }
  }
}

}  // namespace alphred::qp

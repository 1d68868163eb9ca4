#include "mpc/condensing.h"

#include <array>

#include "core/check.h"
#include "mpc/srb_model.h"

namespace alphred::mpc {

namespace {

using ColMat = Eigen::Matrix<double, kNx, Eigen::Dynamic, 0, kNx, kMaxNu>;

// The nonzero off-identity entries of A_d (discretization.h), read from the QP.
struct Transition {
  Mat3 TRzT;        // A_d(Theta, w) = T Rz^T
  double T = 0.0;   // A_d(p, v) = T I,  A_d(v_z, g) = -T
  double h = 0.0;   // A_d(p_z, g) = -T^2 / 2
};

// X <- A_d X. Rows p read v before v_z is updated (A_d is applied to the old X).
template <class M>
void ApplyA(const Transition& tr, M& X) {
  X.template middleRows<3>(kTheta).noalias() += tr.TRzT * X.template middleRows<3>(kOmega);
  X.template middleRows<3>(kPos) += tr.T * X.template middleRows<3>(kVel);
  X.row(kPos + 2) -= tr.h * X.row(kGrav);
  X.row(kVel + 2) -= tr.T * X.row(kGrav);
}

// Y <- A_d' Y. Row g first: it reads v_z, which the v rows then update.
template <class M>
void ApplyAT(const Transition& tr, M& Y) {
  Y.row(kGrav) -= tr.T * Y.row(kVel + 2) + tr.h * Y.row(kPos + 2);
  Y.template middleRows<3>(kOmega).noalias() += tr.TRzT.transpose() * Y.template middleRows<3>(kTheta);
  Y.template middleRows<3>(kVel) += tr.T * Y.template middleRows<3>(kPos);
}

}  // namespace

void CondenseSrbQp(const qp::StagewiseQp& qp, qp::DenseQp* dense) {
  ALPHRED_CHECK(qp.nx == kNx, "CondenseSrbQp needs the MPC's 13 states");
  const int N = qp.horizon;
  std::array<int, qp::kMaxHorizon + 1> u_begin{}, row_begin{};
  for (int k = 0; k < N; ++k) {
    u_begin[k + 1] = u_begin[k] + qp.stages[k].nu();
    row_begin[k + 1] = row_begin[k] + qp.stages[k].ng();
  }
  dense->Resize(u_begin[N], row_begin[N]);
  if (N == 0) return;

  Transition tr;
  const qp::StateMatrix& A0 = qp.stages[0].A;
  tr.TRzT = A0.block<3, 3>(kTheta, kOmega);
  tr.T = A0(kPos, kVel);
  tr.h = -A0(kPos + 2, kGrav);

  std::array<StateVec, qp::kMaxHorizon + 1> Qd;   // diagonals of Q_{k+1}
  for (int k = 0; k < N; ++k) Qd[k] = qp.stages[k].Q.diagonal();

  // Free response c and the constant.
  std::array<StateVec, qp::kMaxHorizon + 1> c;
  c[0] = qp.x0;
  for (int k = 0; k < N; ++k) {
    c[k + 1] = c[k];
    ApplyA(tr, c[k + 1]);
    c[k + 1] += qp.stages[k].b;
    const StateVec qk = qp.stages[k].q;
    dense->constant += 0.5 * c[k + 1].dot(Qd[k].cwiseProduct(c[k + 1])) + qk.dot(c[k + 1]);
  }
  // Gradient: y_k = Q c_{k+1} + q_{k+1} + A' y_{k+1},  g_k = r_k + B_k' y_k.
  StateVec y = StateVec::Zero();
  for (int k = N - 1; k >= 0; --k) {
    const qp::QpStage& s = qp.stages[k];
    ApplyAT(tr, y);
    y += Qd[k].cwiseProduct(c[k + 1]) + StateVec(s.q);
    auto gk = dense->g.segment(u_begin[k], s.nu());
    gk = s.r;
    gk.noalias() += s.B.transpose() * y;
  }
  // Hessian column block j: Gamma forward, Y_k = Q Gamma_{k+1} + A' Y_{k+1} backward,
  // H_kj = B_k' Y_k (k >= j) and its transpose.
  std::array<ColMat, qp::kMaxHorizon + 1> gamma;
  ColMat Y;
  auto H = dense->H();
  for (int j = 0; j < N; ++j) {
    const int nuj = qp.stages[j].nu();
    if (nuj == 0) continue;
    gamma[j + 1] = qp.stages[j].B;
    for (int k = j + 1; k < N; ++k) {
      gamma[k + 1] = gamma[k];
      ApplyA(tr, gamma[k + 1]);
    }
    Y.setZero(kNx, nuj);
    for (int k = N - 1; k >= j; --k) {
      const qp::QpStage& s = qp.stages[k];
      ApplyAT(tr, Y);
      Y.noalias() += Qd[k].asDiagonal() * gamma[k + 1];
      if (s.nu() == 0) continue;
      auto block = H.block(u_begin[k], u_begin[j], s.nu(), nuj);
      block.noalias() = s.B.transpose() * Y;
      if (k > j) H.block(u_begin[j], u_begin[k], nuj, s.nu()) = block.transpose();
    }
    H.block(u_begin[j], u_begin[j], nuj, nuj) += qp.stages[j].R;
  }
  for (int k = 0; k < N; ++k) {
    const qp::QpStage& s = qp.stages[k];
    dense->lb.segment(u_begin[k], s.nu()) = s.lbu;
    dense->ub.segment(u_begin[k], s.nu()) = s.ubu;
    dense->A().block(row_begin[k], u_begin[k], s.ng(), s.nu()) = s.D;
    dense->ubA.segment(row_begin[k], s.ng()) = s.d;
  }
}

}  // namespace alphred::mpc

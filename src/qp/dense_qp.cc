#include "qp/dense_qp.h"

#include <array>

#include "core/check.h"

namespace alphred::qp {

DenseQp::DenseQp() : H_(kMaxDenseVars, kMaxDenseVars), A_(kMaxDenseRows, kMaxDenseVars) {}

void DenseQp::Resize(int n, int mA) {
  ALPHRED_CHECK(n >= 0 && n <= kMaxDenseVars && mA >= 0 && mA <= kMaxDenseRows,
                "dense QP size above capacity");
  n_ = n;
  mA_ = mA;
  H().setZero();
  g.setZero(n);
  constant = 0.0;
  lb.setConstant(n, -kInf);
  ub.setConstant(n, kInf);
  A().setZero();
  lbA.setConstant(mA, -kInf);
  ubA.setConstant(mA, kInf);
}

double DenseObjective(const DenseQp& qp, const DenseVector& z) {
  // A fixed-capacity temporary: H() * z alone would be a heap-allocated VectorXd.
  DenseVector hz(qp.n());
  hz.noalias() = qp.H() * z;
  return 0.5 * z.dot(hz) + qp.g.dot(z) + qp.constant;
}

void Condense(const StagewiseQp& qp, DenseQp& dense) {
  const int N = qp.horizon;
  std::array<int, kMaxHorizon + 1> u_begin{}, row_begin{};
  for (int k = 0; k < N; ++k) {
    u_begin[k + 1] = u_begin[k] + qp.stages[k].nu();
    row_begin[k + 1] = row_begin[k] + qp.stages[k].ng();
  }
  dense.Resize(u_begin[N], row_begin[N]);

  // Free response c_k and the constant.
  std::array<StateVector, kMaxHorizon + 1> c;
  c[0] = qp.x0;
  for (int k = 0; k < N; ++k) {
    const QpStage& s = qp.stages[k];
    c[k + 1].noalias() = s.A * c[k];
    c[k + 1] += s.b;
    dense.constant += 0.5 * c[k + 1].dot(s.Q * c[k + 1]) + s.q.dot(c[k + 1]);
  }
  // Gradient by the adjoint of the free response: y_k = Q_{k+1} c_{k+1} + q_{k+1} + A_{k+1}' y_{k+1}.
  StateVector y, y_next;
  for (int k = N - 1; k >= 0; --k) {
    const QpStage& s = qp.stages[k];
    y.noalias() = s.Q * c[k + 1];
    y += s.q;
    if (k + 1 < N) y.noalias() += qp.stages[k + 1].A.transpose() * y_next;
    auto gk = dense.g.segment(u_begin[k], s.nu());
    gk = s.r;
    gk.noalias() += s.B.transpose() * y;
    y_next = y;
  }
  // Hessian column block j: Gamma_{k+1,j} forward, then Y_k = Q_{k+1} Gamma_{k+1,j} +
  // A_{k+1}' Y_{k+1} backward gives H_{kj} = B_k' Y_k (k >= j).
  std::array<InputMatrix, kMaxHorizon + 1> gamma;
  InputMatrix Y, Y_next;
  for (int j = 0; j < N; ++j) {
    const int nuj = qp.stages[j].nu();
    if (nuj == 0) continue;
    gamma[j + 1] = qp.stages[j].B;
    for (int k = j + 1; k < N; ++k) gamma[k + 1].noalias() = qp.stages[k].A * gamma[k];
    for (int k = N - 1; k >= j; --k) {
      const QpStage& s = qp.stages[k];
      Y.noalias() = s.Q * gamma[k + 1];
      if (k + 1 < N) Y.noalias() += qp.stages[k + 1].A.transpose() * Y_next;
      if (s.nu() > 0) {
        auto block = dense.H().block(u_begin[k], u_begin[j], s.nu(), nuj);
        block.noalias() = s.B.transpose() * Y;
        if (k > j) dense.H().block(u_begin[j], u_begin[k], nuj, s.nu()) = block.transpose();
      }
      Y_next = Y;
    }
    dense.H().block(u_begin[j], u_begin[j], nuj, nuj) += qp.stages[j].R;
  }
  for (int k = 0; k < N; ++k) {
    const QpStage& s = qp.stages[k];
    dense.lb.segment(u_begin[k], s.nu()) = s.lbu;
    dense.ub.segment(u_begin[k], s.nu()) = s.ubu;
    dense.A().block(row_begin[k], u_begin[k], s.ng(), s.nu()) = s.D;
    dense.ubA.segment(row_begin[k], s.ng()) = s.d;
  }
}

void ExpandDenseSolution(const StagewiseQp& qp, const DenseSolution& dense_sol,
                         StagewiseSolution& sol) {
  sol.Resize(qp);
  int ub = 0, rb = 0;
  for (int k = 0; k < qp.horizon; ++k) {
    const QpStage& s = qp.stages[k];
    sol.u[k] = dense_sol.z.segment(ub, s.nu());
    sol.lam_lbu[k] = dense_sol.lam_lb.segment(ub, s.nu());
    sol.lam_ubu[k] = dense_sol.lam_ub.segment(ub, s.nu());
    sol.lam_d[k] = dense_sol.lam_ubA.segment(rb, s.ng());
    ub += s.nu();
    rb += s.ng();
  }
  Rollout(qp, sol);
  ComputeCostates(qp, sol);
}

}  // namespace alphred::qp

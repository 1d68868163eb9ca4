// The dense (indirect, condensed, D (4.47)-(4.55)) QP and the condensing of a stagewise one.
//
//   min  1/2 z' H z + g' z + constant
//   s.t. lb <= z <= ub,   lbA <= A z <= ubA        (entries may be infinite)
//
// with n <= kMaxDenseVars variables and mA <= kMaxDenseRows rows. The struct is ~1.4 MB of
// preallocated storage: build it once and refill it.
#pragma once

#include "qp/qp_types.h"
#include "qp/stagewise_qp.h"

namespace alphred::qp {

using DenseVector = CappedVector<kMaxDenseVars>;
using DenseRowsVector = CappedVector<kMaxDenseRows>;

// H and A live in heap buffers of full capacity allocated by the constructor (Eigen refuses
// fixed-capacity storage this large); H() and A() are views of their n x n and mA x n parts,
// so Resize() and refilling never allocate.
class DenseQp {
 public:
  DenseQp();

  // Sizes for n variables and mA rows: zero H, g, A; bounds -inf/+inf. No allocation.
  void Resize(int n, int mA);
  int n() const { return n_; }
  int mA() const { return mA_; }

  Eigen::Block<Eigen::MatrixXd> H() { return H_.topLeftCorner(n_, n_); }   // symmetric PD
  Eigen::Block<const Eigen::MatrixXd> H() const { return H_.topLeftCorner(n_, n_); }
  Eigen::Block<Eigen::MatrixXd> A() { return A_.topLeftCorner(mA_, n_); }
  Eigen::Block<const Eigen::MatrixXd> A() const { return A_.topLeftCorner(mA_, n_); }

  DenseVector g;              // n
  double constant = 0.0;      // objective offset (the stagewise cost of the zero-input rollout)
  DenseVector lb, ub;         // n
  DenseRowsVector lbA, ubA;   // mA

 private:
  Eigen::MatrixXd H_, A_;
  int n_ = 0, mA_ = 0;
};

// Multipliers of L = f + lam_ub'(z - ub) + lam_lb'(lb - z) + lam_ubA'(Az - ubA)
// + lam_lbA'(lbA - Az), all >= 0.
struct DenseSolution {
  DenseVector z;
  DenseVector lam_lb, lam_ub;
  DenseRowsVector lam_lbA, lam_ubA;
};

// 1/2 z'Hz + g'z + constant.
double DenseObjective(const DenseQp& qp, const DenseVector& z);

// z = [u_0; ...; u_{N-1}] (nu_k entries each). With the free response c_0 = x0,
// c_{k+1} = A_k c_k + b_k, and Gamma_{k+1,j} = A_k ... A_{j+1} B_j, x_{k+1} = c_{k+1} +
// sum_{j<=k} Gamma_{k+1,j} u_j (D (4.47)-(4.48), here with stage-varying A_k, b_k), so
//   H = blockdiag(R_k) + Gamma' blockdiag(Q) Gamma          (D (4.54); D prints R for Q)
//   g = r + Gamma' (blockdiag(Q) c + q)                      (D (4.55), same correction)
//   constant = sum_k 1/2 c_{k+1}' Q_{k+1} c_{k+1} + q_{k+1}' c_{k+1}.
// Both sums are formed by backward recursions, O(N^2 nx^2 nu). The bounds are lbu/ubu
// stacked; A is blockdiag(D_k) with lbA = -inf, ubA = d. No allocation.
void Condense(const StagewiseQp& qp, DenseQp& dense);

// Fills sol.u from z, x by simulation, pi by the adjoint recursion and the multipliers from
// the dense ones (the inverse of Condense's mapping).
void ExpandDenseSolution(const StagewiseQp& qp, const DenseSolution& dense_sol,
                         StagewiseSolution& sol);

}  // namespace alphred::qp

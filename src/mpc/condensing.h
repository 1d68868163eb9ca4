// Condensing of the MPC's own stagewise QP (indirect form, D (4.47)-(4.55)), exploiting what
// qp::Condense cannot assume: every stage has the same A_d with the SRB sparsity of
// discretization.h (Theta <- w: T Rz^T, p <- v: T I, v_z <- g: -T, p_z <- g: -T^2/2, plus
// the identity) and a diagonal Q. A_d X then costs ~20 flops per column instead of 169,
// which makes the O(N^2) Hessian recursion several times cheaper. Same output as
// qp::Condense (checked by test):
//   H = blockdiag(R_k) + Gamma' blockdiag(Q) Gamma,   g = r + Gamma' (blockdiag(Q) c + q),
//   Gamma_{k+1,j} = A^{k-j} B_j,  c the free response with the affine terms b_k.
#pragma once

#include "qp/dense_qp.h"
#include "qp/stagewise_qp.h"

namespace alphred::mpc {

// `qp` must come from FormulateDirect (nx = 13, that A_d on every stage, diagonal Q).
// No allocation.
void CondenseSrbQp(const qp::StagewiseQp& qp, qp::DenseQp* dense);

}  // namespace alphred::mpc

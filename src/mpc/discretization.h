// Exact zero-order-hold discretization of the SRB model, D (4.29)-(4.34).
//
// With the inputs held over a step T, [x; u]' = M [x; u], M = [A_c B_c; 0 0] (D (4.29)),
// and [x_{k+1}; u] = e^{MT} [x_k; u] (D (4.30)). For the model of srb_model.h
//   M^2 = [A^2, AB; 0, 0],   M^3 = [A^3, A^2 B; 0, 0] = 0,
// because A^3 = 0 and A^2 B = 0 (A^2 maps only g to p_z, and B never drives g). So the
// series D (4.31) stops after three terms (D (4.32)) and is exact, not a truncation:
//   A_d = I + A T + A^2 T^2 / 2,     B_d = B T + A B T^2 / 2                    (D (4.33)).
// The swing-leg affine column of D (4.28) is one more column of B: b_d = c T + A c T^2/2.
//
// No general matrix exponential, no allocation.
#pragma once

#include "mpc/srb_model.h"

namespace alphred::mpc {

// The closed form above with dense products, for any A_c, B_c whose M is nilpotent of
// index <= 3 (the caller's responsibility: the result is e^{MT} only then).
void DiscretizeClosedForm(const StateMat& A_c, const InputMat& B_c, double T, StateMat* A_d,
                          InputMat* B_d);

// The same for the SRB model, using the sparsity of A_c (only Theta <- w, p <- v, v_z <- g
// are nonzero): A_d is
//   Theta <- w: T Rz^T,  p <- v: T I,  v_z <- g: -T,  p_z <- g: -T^2/2,
// and A_c X for any X is rows Theta: Rz^T X_w, rows p: X_v, row v_z: -X_g. This is what the
// MPC runs every cycle.
StateMat DiscreteA(const SrbLinearization& lin, double T);
void DiscreteB(const SrbLinearization& lin, const InputMat& B_c, double T, InputMat* B_d);
StateVec DiscreteAffine(const SrbLinearization& lin, const StateVec& c, double T);

}  // namespace alphred::mpc

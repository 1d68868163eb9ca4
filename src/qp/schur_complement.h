// Internal: the small dense Schur-complement system of the active-set method's working-set
// steps against a kept factorization (active_set_solver.cc, issue 17). With K0 the KKT matrix
// of the base working set W0 and B the columns of the rows that entered ([g_j; 0]) or left
// ([0; e_j]) W0 since, the KKT system of the current working set reduces to
//   S s = B' z0 - c,   S = B' K0^{-1} B   (symmetric, indefinite: >= 0 on entered rows,
//                                          <= 0 on left ones),
// one column of S per change. Columns are appended and removed one at a time as W changes;
// Solve eliminates anew each time (at most kMaxSchurColumns: a few hundred flops). Fixed
// capacity, no allocation.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace alphred::qp::internal {

inline constexpr int kMaxSchurColumns = 16;

class SchurSystem {
 public:
  int size() const { return n_; }
  bool full() const { return n_ == kMaxSchurColumns; }
  void Clear() { n_ = 0; }

  // Appends column n = size(): col[i] = S(i, n) for i < n, diag = S(n, n).
  void Append(const double* col, double diag) {
    for (int i = 0; i < n_; ++i) {
      At(i, n_) = col[i];
      At(n_, i) = col[i];
    }
    At(n_, n_) = diag;
    ++n_;
  }

  // Removes column (and row) j; the later ones move up by one.
  void Remove(int j) {
    for (int i = 0; i < n_; ++i) {
      for (int c = j; c + 1 < n_; ++c) At(i, c) = At(i, c + 1);
    }
    for (int r = j; r + 1 < n_; ++r) {
      for (int c = 0; c + 1 < n_; ++c) At(r, c) = At(r + 1, c);
    }
    --n_;
  }

  // x = S^{-1} rhs by Gaussian elimination with partial pivoting on D S D (D = diag of
  // 1 / sqrt(max_j |S_ij|): an entered row's entries scale as 1 / R, a left row's as R, so
  // without it the two kinds differ by the weights' range squared). False when a pivot of
  // D S D is at most pivot_tolerance (numerically singular): the caller then factorizes the
  // working set itself.
  bool Solve(const double* rhs, double* x, double pivot_tolerance) const {
    std::array<double, kMaxSchurColumns * kMaxSchurColumns> a;
    std::array<double, kMaxSchurColumns> b, d;
    for (int i = 0; i < n_; ++i) {
      double rmax = 0.0;
      for (int j = 0; j < n_; ++j) rmax = std::max(rmax, std::abs(At(i, j)));
      if (!(rmax > 0.0) || !std::isfinite(rmax)) return false;
      d[i] = 1.0 / std::sqrt(rmax);
    }
    for (int i = 0; i < n_; ++i) {
      b[i] = d[i] * rhs[i];
      for (int j = 0; j < n_; ++j) a[i * kMaxSchurColumns + j] = d[i] * At(i, j) * d[j];
    }
    for (int c = 0; c < n_; ++c) {
      int p = c;
      for (int r = c + 1; r < n_; ++r) {
        if (std::abs(a[r * kMaxSchurColumns + c]) > std::abs(a[p * kMaxSchurColumns + c])) p = r;
      }
      if (!(std::abs(a[p * kMaxSchurColumns + c]) > pivot_tolerance)) return false;
      if (p != c) {
        for (int j = 0; j < n_; ++j) std::swap(a[p * kMaxSchurColumns + j], a[c * kMaxSchurColumns + j]);
        std::swap(b[p], b[c]);
      }
      const double inv = 1.0 / a[c * kMaxSchurColumns + c];
      for (int r = c + 1; r < n_; ++r) {
        const double f = a[r * kMaxSchurColumns + c] * inv;
        if (f == 0.0) continue;
        for (int j = c + 1; j < n_; ++j) a[r * kMaxSchurColumns + j] -= f * a[c * kMaxSchurColumns + j];
        b[r] -= f * b[c];
      }
    }
    for (int i = n_ - 1; i >= 0; --i) {
      double v = b[i];
      for (int j = i + 1; j < n_; ++j) v -= a[i * kMaxSchurColumns + j] * x[j];
      x[i] = v / a[i * kMaxSchurColumns + i];
    }
    for (int i = 0; i < n_; ++i) {
      x[i] *= d[i];
      if (!std::isfinite(x[i])) return false;
    }
    return true;
  }

 private:
  double& At(int i, int j) { return s_[i * kMaxSchurColumns + j]; }
  double At(int i, int j) const { return s_[i * kMaxSchurColumns + j]; }

  std::array<double, kMaxSchurColumns * kMaxSchurColumns> s_{};
  int n_ = 0;
};

}  // namespace alphred::qp::internal

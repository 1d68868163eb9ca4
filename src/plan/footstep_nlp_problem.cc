#include "plan/footstep_nlp_problem.h"

#include <algorithm>
#include <cmath>

namespace alphred::plan {

TimelineStatus FootstepNlpProblem::Configure(const PlanProblem& pb) {
  pb_ = pb;
  const TimelineStatus st = BuildSupportTimeline(pb_, &tl_);
  if (st != TimelineStatus::kOk) return st;
  N_ = tl_.num_segments;
  n_ = kVarsPerSegment * N_;
  for (int f = 0; f < kNumLimbs; ++f) {
    const FootSchedule& foot = pb_.feet[f];
    p_var_[f] = -1;
    p_weight_[f] = 0.0;
    if (foot.num_steps > 0 && foot.steps[0].alpha < 1.0) {
      p_var_[f] = n_;
      p_weight_[f] = FootholdWeight(pb_.weights.theta_p, foot.steps[0].alpha);
      n_ += 2;
    }
  }
  for (int k = 0; k < N_; ++k) {
    const Segment& s = tl_.segments[k];
    const std::array<double, 3> tc = CollocationTimes(s.duration_s);
    for (int c = 0; c < 3; ++c) dyn_row_[k][c] = BasisAccelAt(tc[c]) - s.omega2[c] * BasisAt(tc[c]);
    end_b_[k] = BasisAt(s.duration_s);
    end_bd_[k] = BasisRateAt(s.duration_s);
    G2_[k] = 2.0 * pb_.weights.theta_a * AccelGram(s.duration_s);
  }
  // Rows.
  cont_at_ = 4;
  term_at_ = cont_at_ + 4 * (N_ - 1);
  dyn_at_ = term_at_ + 4;
  sum_at_ = dyn_at_ + 6 * N_;
  int r = sum_at_;
  for (int k = 0; k < N_; ++k) sum_row_[k] = tl_.segments[k].num_contacts > 0 ? r++ : -1;
  kin_at_ = r;
  num_kin_ = 0;
  for (int k = 1; k < N_; ++k) {
    const Segment& prev = tl_.segments[k - 1];
    const Segment& cur = tl_.segments[k];
    for (int f = 0; f < kNumLimbs; ++f) {
      if (!cur.contact[f] && !prev.contact[f]) continue;
      kin_[num_kin_++] = {k, f, cur.contact[f] ? cur.foothold[f] : prev.foothold[f]};
    }
  }
  m_ = kin_at_ + 2 * num_kin_;
  // Entry counts, from the emitters themselves.
  nnz_jac_ = Jacobian(nullptr, nullptr, nullptr, nullptr);
  nnz_hess_ = Hessian(nullptr, 0.0, nullptr, nullptr, nullptr, nullptr);
  return TimelineStatus::kOk;
}

double FootstepNlpProblem::FootXY(const double* x, int f, int idx, int d) const {
  const int v = FootVar(f, idx);
  return v >= 0 ? x[v + d] : pb_.feet[f].Foothold(idx)[d];
}

void FootstepNlpProblem::Bounds(double* x_l, double* x_u, double* g_l, double* g_u) const {
  constexpr double kInf = 1e20;
  for (int i = 0; i < n_; ++i) {
    x_l[i] = -kInf;
    x_u[i] = kInf;
  }
  for (int k = 0; k < N_; ++k) {
    for (int f = 0; f < kNumLimbs; ++f) {
      x_l[L(k, f)] = 0.0;
      x_u[L(k, f)] = tl_.segments[k].contact[f] ? 1.0 : 0.0;   // D (3.18)
    }
  }
  for (int i = 0; i < m_; ++i) g_l[i] = g_u[i] = 0.0;
  const double init[4] = {pb_.r0_P_m.x(), pb_.v0_P_mps.x(), pb_.r0_P_m.y(), pb_.v0_P_mps.y()};
  const double fin[4] = {pb_.rf_P_m.x(), pb_.vf_P_mps.x(), pb_.rf_P_m.y(), pb_.vf_P_mps.y()};
  for (int i = 0; i < 4; ++i) {
    g_l[i] = g_u[i] = init[i];
    g_l[term_at_ + i] = g_u[term_at_ + i] = fin[i];
  }
  for (int k = 0; k < N_; ++k) {
    if (sum_row_[k] >= 0) g_l[sum_row_[k]] = g_u[sum_row_[k]] = 1.0;
  }
  for (int i = 0; i < num_kin_; ++i) {
    for (int d = 0; d < 2; ++d) {
      const double v = pb_.v_nominal_P_m[kin_[i].foot][d], h = pb_.kinematic_half_box_m[d];
      g_l[kin_at_ + 2 * i + d] = v - h;
      g_u[kin_at_ + 2 * i + d] = v + h;
    }
  }
}

double FootstepNlpProblem::Objective(const double* x) const {
  double f = 0.0;
  for (int k = 0; k < N_; ++k) {
    for (int d = 0; d < 2; ++d) {
      const Eigen::Map<const Eigen::Vector3d> a(x + A(k, d, 2));
      f += 0.5 * a.dot(G2_[k] * a);
    }
    const Segment& s = tl_.segments[k];
    for (int j = 0; j < kNumLimbs; ++j) {
      const double e = x[L(k, j)] - s.lambda_star[j];
      f += pb_.weights.theta_l * s.duration_s * e * e;
    }
  }
  for (int j = 0; j < kNumLimbs; ++j) {
    if (p_var_[j] < 0) continue;
    const Vec3& t = pb_.feet[j].steps[0].p_P_m;
    const double ex = x[p_var_[j]] - t.x(), ey = x[p_var_[j] + 1] - t.y();
    f += p_weight_[j] * (ex * ex + ey * ey);
  }
  return f;
}

void FootstepNlpProblem::Gradient(const double* x, double* grad) const {
  std::fill(grad, grad + n_, 0.0);
  for (int k = 0; k < N_; ++k) {
    for (int d = 0; d < 2; ++d) {
      const Eigen::Map<const Eigen::Vector3d> a(x + A(k, d, 2));
      Eigen::Map<Eigen::Vector3d>(grad + A(k, d, 2)) = G2_[k] * a;
    }
    const Segment& s = tl_.segments[k];
    for (int j = 0; j < kNumLimbs; ++j) {
      grad[L(k, j)] = 2.0 * pb_.weights.theta_l * s.duration_s * (x[L(k, j)] - s.lambda_star[j]);
    }
  }
  for (int j = 0; j < kNumLimbs; ++j) {
    if (p_var_[j] < 0) continue;
    const Vec3& t = pb_.feet[j].steps[0].p_P_m;
    grad[p_var_[j]] = 2.0 * p_weight_[j] * (x[p_var_[j]] - t.x());
    grad[p_var_[j] + 1] = 2.0 * p_weight_[j] * (x[p_var_[j] + 1] - t.y());
  }
}

void FootstepNlpProblem::Constraints(const double* x, double* g) const {
  auto poly = [&](int k, int d, const Basis& b) {
    double v = 0.0;
    for (int j = 0; j < kNumCoeffs; ++j) v += b[j] * x[A(k, d, j)];
    return v;
  };
  for (int d = 0; d < 2; ++d) {
    g[2 * d] = x[A(0, d, 0)];
    g[2 * d + 1] = x[A(0, d, 1)];
  }
  for (int k = 0; k + 1 < N_; ++k) {
    for (int d = 0; d < 2; ++d) {
      g[cont_at_ + 4 * k + 2 * d] = poly(k, d, end_b_[k]) - x[A(k + 1, d, 0)];
      g[cont_at_ + 4 * k + 2 * d + 1] = poly(k, d, end_bd_[k]) - x[A(k + 1, d, 1)];
    }
  }
  for (int d = 0; d < 2; ++d) {
    g[term_at_ + 2 * d] = poly(N_ - 1, d, end_b_[N_ - 1]);
    g[term_at_ + 2 * d + 1] = poly(N_ - 1, d, end_bd_[N_ - 1]);
  }
  for (int k = 0; k < N_; ++k) {
    const Segment& s = tl_.segments[k];
    for (int d = 0; d < 2; ++d) {
      double u = 0.0;   // sum_f lambda_f p_f,d over the stance feet
      for (int f = 0; f < kNumLimbs; ++f) {
        if (s.contact[f]) u += x[L(k, f)] * FootXY(x, f, s.foothold[f], d);
      }
      for (int c = 0; c < 3; ++c) g[dyn_at_ + 6 * k + 2 * c + d] = poly(k, d, dyn_row_[k][c]) + s.omega2[c] * u;
    }
    if (sum_row_[k] >= 0) {
      double sum = 0.0;
      for (int f = 0; f < kNumLimbs; ++f) sum += x[L(k, f)];
      g[sum_row_[k]] = sum;
    }
  }
  for (int i = 0; i < num_kin_; ++i) {
    const KinRow& kr = kin_[i];
    for (int d = 0; d < 2; ++d) g[kin_at_ + 2 * i + d] = FootXY(x, kr.foot, kr.foothold, d) - x[A(kr.k, d, 0)];
  }
}

int FootstepNlpProblem::Jacobian(const double* x, int* rows, int* cols, double* values) const {
  int e = 0;
  auto put = [&](int row, int col, double v) {
    if (rows != nullptr) {
      rows[e] = row;
      cols[e] = col;
    }
    if (values != nullptr) values[e] = v;
    ++e;
  };
  const bool vals = values != nullptr;
  for (int d = 0; d < 2; ++d) {
    put(2 * d, A(0, d, 0), 1.0);
    put(2 * d + 1, A(0, d, 1), 1.0);
  }
  for (int k = 0; k + 1 < N_; ++k) {
    for (int d = 0; d < 2; ++d) {
      const int r = cont_at_ + 4 * k + 2 * d;
      for (int j = 0; j < kNumCoeffs; ++j) put(r, A(k, d, j), end_b_[k][j]);
      put(r, A(k + 1, d, 0), -1.0);
      for (int j = 1; j < kNumCoeffs; ++j) put(r + 1, A(k, d, j), end_bd_[k][j]);
      put(r + 1, A(k + 1, d, 1), -1.0);
    }
  }
  for (int d = 0; d < 2; ++d) {
    for (int j = 0; j < kNumCoeffs; ++j) put(term_at_ + 2 * d, A(N_ - 1, d, j), end_b_[N_ - 1][j]);
    for (int j = 1; j < kNumCoeffs; ++j) put(term_at_ + 2 * d + 1, A(N_ - 1, d, j), end_bd_[N_ - 1][j]);
  }
  for (int k = 0; k < N_; ++k) {
    const Segment& s = tl_.segments[k];
    for (int c = 0; c < 3; ++c) {
      for (int d = 0; d < 2; ++d) {
        const int r = dyn_at_ + 6 * k + 2 * c + d;
        for (int j = 0; j < kNumCoeffs; ++j) put(r, A(k, d, j), dyn_row_[k][c][j]);
        for (int f = 0; f < kNumLimbs; ++f) {
          if (!s.contact[f]) continue;
          put(r, L(k, f), vals ? s.omega2[c] * FootXY(x, f, s.foothold[f], d) : 0.0);
          const int v = FootVar(f, s.foothold[f]);
          if (v >= 0) put(r, v + d, vals ? s.omega2[c] * x[L(k, f)] : 0.0);
        }
      }
    }
    if (sum_row_[k] >= 0) {
      for (int f = 0; f < kNumLimbs; ++f) put(sum_row_[k], L(k, f), 1.0);
    }
  }
  for (int i = 0; i < num_kin_; ++i) {
    const KinRow& kr = kin_[i];
    for (int d = 0; d < 2; ++d) {
      const int r = kin_at_ + 2 * i + d;
      put(r, A(kr.k, d, 0), -1.0);
      const int v = FootVar(kr.foot, kr.foothold);
      if (v >= 0) put(r, v + d, 1.0);
    }
  }
  return e;
}

int FootstepNlpProblem::Hessian(const double* x, double obj_factor, const double* mult, int* rows,
                                int* cols, double* values) const {
  (void)x;
  int e = 0;
  auto put = [&](int row, int col, double v) {
    if (rows != nullptr) {
      rows[e] = std::max(row, col);
      cols[e] = std::min(row, col);
    }
    if (values != nullptr) values[e] = v;
    ++e;
  };
  const bool vals = values != nullptr;
  for (int k = 0; k < N_; ++k) {
    for (int d = 0; d < 2; ++d) {
      for (int i = 0; i < 3; ++i) {
        for (int i2 = 0; i2 <= i; ++i2) put(A(k, d, 2 + i), A(k, d, 2 + i2), obj_factor * G2_[k](i, i2));
      }
    }
    for (int f = 0; f < kNumLimbs; ++f) {
      put(L(k, f), L(k, f), obj_factor * 2.0 * pb_.weights.theta_l * tl_.segments[k].duration_s);
    }
  }
  for (int f = 0; f < kNumLimbs; ++f) {
    if (p_var_[f] < 0) continue;
    put(p_var_[f], p_var_[f], obj_factor * 2.0 * p_weight_[f]);
    put(p_var_[f] + 1, p_var_[f] + 1, obj_factor * 2.0 * p_weight_[f]);
  }
  // The bilinear lambda * p terms of the dynamics rows.
  for (int k = 0; k < N_; ++k) {
    const Segment& s = tl_.segments[k];
    for (int f = 0; f < kNumLimbs; ++f) {
      if (!s.contact[f]) continue;
      const int v = FootVar(f, s.foothold[f]);
      if (v < 0) continue;
      for (int d = 0; d < 2; ++d) {
        double h = 0.0;
        if (vals) {
          for (int c = 0; c < 3; ++c) h += mult[dyn_at_ + 6 * k + 2 * c + d] * s.omega2[c];
        }
        put(v + d, L(k, f), h);
      }
    }
  }
  return e;
}

void FootstepNlpProblem::ColdStart(double* x) const {
  std::fill(x, x + n_, 0.0);
  const Vec2 v = (pb_.rf_P_m - pb_.r0_P_m) / pb_.duration_s;
  for (int k = 0; k < N_; ++k) {
    const Segment& s = tl_.segments[k];
    for (int d = 0; d < 2; ++d) {
      x[A(k, d, 0)] = pb_.r0_P_m[d] + v[d] * s.t0_s;
      x[A(k, d, 1)] = v[d];
    }
    for (int f = 0; f < kNumLimbs; ++f) x[L(k, f)] = s.lambda_star[f];
  }
  for (int f = 0; f < kNumLimbs; ++f) {
    if (p_var_[f] < 0) continue;
    x[p_var_[f]] = pb_.feet[f].steps[0].p_P_m.x();
    x[p_var_[f] + 1] = pb_.feet[f].steps[0].p_P_m.y();
  }
}

void FootstepNlpProblem::WarmStart(const ComPlan& prev, double* x) const {
  ColdStart(x);
  if (prev.num_segments == 0) return;
  static constexpr double kBinom[5][5] = {{1, 0, 0, 0, 0}, {1, 1, 0, 0, 0}, {1, 2, 1, 0, 0},
                                          {1, 3, 3, 1, 0}, {1, 4, 6, 4, 1}};
  const Vec2 r_end = prev.Sample(prev.duration_s).p_PC_m.head<2>();
  for (int k = 0; k < N_; ++k) {
    const Segment& s = tl_.segments[k];
    if (s.t0_s >= prev.duration_s) {
      for (int d = 0; d < 2; ++d) {
        x[A(k, d, 0)] = r_end[d];
        for (int j = 1; j < kNumCoeffs; ++j) x[A(k, d, j)] = 0.0;
      }
      continue;
    }
    const int pk = prev.SegmentAt(s.t0_s);
    const ComPlanSegment& ps = prev.segments[pk];
    const double t0 = s.t0_s - ps.t0_s;
    // The previous polynomial about tau = t0: a'_i = sum_{j >= i} C(j, i) a_j t0^(j - i).
    for (int d = 0; d < 2; ++d) {
      for (int i = 0; i < kNumCoeffs; ++i) {
        double c = 0.0;
        for (int j = i; j < kNumCoeffs; ++j) c += kBinom[j][i] * ps.a(d, j) * std::pow(t0, j - i);
        x[A(k, d, i)] = c;
      }
    }
    if (ps.contact == s.contact) {
      for (int f = 0; f < kNumLimbs; ++f) x[L(k, f)] = ps.lambda[f];
    }
  }
  for (int f = 0; f < kNumLimbs; ++f) {
    if (p_var_[f] < 0) continue;
    const double td = pb_.feet[f].steps[0].touchdown_s;
    const FootSchedule& pf = prev.feet[f];
    for (int i = 0; i < pf.num_steps; ++i) {
      if (std::abs(pf.steps[i].touchdown_s - td) < 0.5 * pb_.segment_s) {
        x[p_var_[f]] = pf.steps[i].p_P_m.x();
        x[p_var_[f] + 1] = pf.steps[i].p_P_m.y();
      }
    }
  }
}

void FootstepNlpProblem::ToPlan(const double* x, ComPlan* plan) const {
  InitPlanFromTimeline(pb_, tl_, plan);
  for (int k = 0; k < N_; ++k) {
    ComPlanSegment& ps = plan->segments[k];
    for (int d = 0; d < 2; ++d) {
      for (int j = 0; j < kNumCoeffs; ++j) ps.a(d, j) = x[A(k, d, j)];
    }
    for (int f = 0; f < kNumLimbs; ++f) ps.lambda[f] = x[L(k, f)];
  }
  for (int f = 0; f < kNumLimbs; ++f) {
    if (p_var_[f] < 0) continue;
    plan->feet[f].steps[0].p_P_m.x() = x[p_var_[f]];
    plan->feet[f].steps[0].p_P_m.y() = x[p_var_[f] + 1];
  }
}

}  // namespace alphred::plan

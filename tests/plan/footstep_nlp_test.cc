#include "plan/footstep_nlp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "plan/plan_frame.h"
#include "plan/zmp_qp.h"
#include "plan_test_problems.h"
#include "testing/ipopt.h"

namespace alphred::plan {
namespace {

using testing::CheckPlan;
using testing::kConstraintTol;

// Central differences with h = 1e-6 on values of size ~1-100: truncation ~h^2 f''' and
// rounding ~eps f / h, both below 1e-7 relative.
constexpr double kFdStep = 1e-6;
constexpr double kFdTol = 1e-6;

PlanProblem FreeTrot(double vx, double alpha) {
  PlanProblem pb = MakeGaitPlanProblem(testing::TrotSpec(vx));
  for (FootSchedule& f : pb.feet) f.steps[0].alpha = alpha;
  // A step onto a 4 cm ledge for the front-left foot's second step: uneven CoP height.
  pb.feet[0].steps[1].p_P_m.z() = 0.04;
  return pb;
}

std::vector<double> PerturbedStart(const FootstepNlpProblem& nlp, unsigned seed) {
  std::vector<double> x(nlp.n());
  nlp.ColdStart(x.data());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (double& v : x) v += u(rng);
  return x;
}

std::string Sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", v);
  return buf;
}

double RelErr(double a, double b) { return std::abs(a - b) / std::max(1.0, std::abs(b)); }

TEST(FootstepNlp, DerivativesEqualFiniteDifferences) {
  FootstepNlpProblem nlp;
  ASSERT_EQ(nlp.Configure(FreeTrot(0.3, 0.4)), TimelineStatus::kOk);
  const int n = nlp.n(), m = nlp.m();
  for (int f = 0; f < kNumLimbs; ++f) ASSERT_GE(nlp.FootholdVar(f), 0);
  std::vector<double> x = PerturbedStart(nlp, 7);
  std::mt19937 rng(3);
  std::normal_distribution<double> nd;
  std::vector<double> mult(m);
  for (double& v : mult) v = nd(rng);
  const double sigma = 0.7;

  std::vector<double> grad(n), g(m), gp(m), gm(m);
  nlp.Gradient(x.data(), grad.data());
  std::vector<int> jr(nlp.nnz_jacobian()), jc(nlp.nnz_jacobian());
  std::vector<double> jv(nlp.nnz_jacobian());
  nlp.Jacobian(nullptr, jr.data(), jc.data(), nullptr);
  nlp.Jacobian(x.data(), nullptr, nullptr, jv.data());
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, n);
  for (std::size_t e = 0; e < jv.size(); ++e) J(jr[e], jc[e]) += jv[e];

  // Lagrangian gradient sigma grad f + J' mult, for the Hessian's differences.
  auto lag_grad = [&](const std::vector<double>& xx) {
    std::vector<double> gf(n), v(nlp.nnz_jacobian());
    nlp.Gradient(xx.data(), gf.data());
    nlp.Jacobian(xx.data(), nullptr, nullptr, v.data());
    Eigen::VectorXd out = sigma * Eigen::Map<Eigen::VectorXd>(gf.data(), n);
    for (std::size_t e = 0; e < v.size(); ++e) out[jc[e]] += v[e] * mult[jr[e]];
    return out;
  };
  std::vector<int> hr(nlp.nnz_hessian()), hc(nlp.nnz_hessian());
  std::vector<double> hv(nlp.nnz_hessian());
  nlp.Hessian(nullptr, 0.0, nullptr, hr.data(), hc.data(), nullptr);
  nlp.Hessian(x.data(), sigma, mult.data(), nullptr, nullptr, hv.data());
  Eigen::MatrixXd Hs = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t e = 0; e < hv.size(); ++e) {
    ASSERT_GE(hr[e], hc[e]) << "lower triangle";
    Hs(hr[e], hc[e]) += hv[e];
  }

  double worst_grad = 0.0, worst_jac = 0.0, worst_hess = 0.0;
  for (int i = 0; i < n; ++i) {
    std::vector<double> xp = x, xm = x;
    xp[i] += kFdStep;
    xm[i] -= kFdStep;
    const double fd = (nlp.Objective(xp.data()) - nlp.Objective(xm.data())) / (2 * kFdStep);
    worst_grad = std::max(worst_grad, RelErr(grad[i], fd));
    nlp.Constraints(xp.data(), gp.data());
    nlp.Constraints(xm.data(), gm.data());
    for (int r = 0; r < m; ++r) worst_jac = std::max(worst_jac, RelErr(J(r, i), (gp[r] - gm[r]) / (2 * kFdStep)));
    const Eigen::VectorXd dl = (lag_grad(xp) - lag_grad(xm)) / (2 * kFdStep);
    for (int r = i; r < n; ++r) worst_hess = std::max(worst_hess, RelErr(Hs(r, i), dl[r]));
  }
  RecordProperty("gradient_rel_error", Sci(worst_grad));
  RecordProperty("jacobian_rel_error", Sci(worst_jac));
  RecordProperty("hessian_rel_error", Sci(worst_hess));
  EXPECT_LT(worst_grad, kFdTol);
  EXPECT_LT(worst_jac, kFdTol);
  EXPECT_LT(worst_hess, kFdTol);
  // The bilinear entries exist and are exercised.
  EXPECT_GT(nlp.nnz_hessian(), 14 * nlp.timeline().num_segments);
}

struct PinnedCase {
  const char* name;
  PlanProblem problem;
};

std::vector<PinnedCase> PinnedCases() {
  std::vector<PinnedCase> cases;
  cases.push_back({"trot_ledge", FreeTrot(0.4, 1.0)});
  cases.push_back({"pace", MakeGaitPlanProblem(testing::GaitSpec(GaitType::kPace, 0.25, 0.15, 0.2, 2))});
  cases.push_back({"walk", MakeGaitPlanProblem(testing::GaitSpec(GaitType::kWalk, 0.45, 0.15, 0.2, 2))});
  // The box of D (3.17) 5 mm tighter in x than the largest foot offset of the plan without
  // it binding, so it binds.
  PlanProblem tight = FreeTrot(0.3, 1.0);
  {
    ZmpQpPlanner qp;
    ComPlan loose;
    EXPECT_EQ(qp.Solve(tight, &loose).status, PlanStatus::kSolved);
    tight.kinematic_half_box_m.x() = testing::CheckPlan(tight, loose).max_box_offset_m.x() - 0.005;
  }
  cases.push_back({"trot_tight_box", tight});
  return cases;
}

TEST(FootstepNlp, PinnedFootholdsReproduceTheZmpQp) {
  ALPHRED_SKIP_WITHOUT_IPOPT();
  // alpha = 1 everywhere: the footholds are the targets and the NLP is the QP of D 3.2 in
  // the full variables of D (3.26), solved by IPOPT: the two must agree.
  int constrained_cases = 0;
  for (const PinnedCase& pc : PinnedCases()) {
    SCOPED_TRACE(pc.name);
    const PlanProblem& pb = pc.problem;
    ComPlan qp_plan, nlp_plan;
    ZmpQpPlanner qp;
    const PlanResult rq = qp.Solve(pb, &qp_plan);
    ASSERT_EQ(rq.status, PlanStatus::kSolved);
    constrained_cases += rq.iterations > 0;   // not the unconstrained shortcut
    NlpOptions o;
    o.tolerance = 1e-11;
    FootstepNlpPlanner nlp(o);
    const PlanResult r = nlp.Solve(pb, nullptr, &nlp_plan);
    ASSERT_EQ(r.status, PlanStatus::kSolved) << ToString(r.status);
    for (int f = 0; f < kNumLimbs; ++f) {
      for (int i = 0; i < pb.feet[f].num_steps; ++i) EXPECT_EQ(nlp_plan.feet[f].steps[i].p_P_m, pb.feet[f].steps[i].p_P_m);
    }
    const testing::PlanChecks c = CheckPlan(pb, nlp_plan);
    EXPECT_LT(c.max_dynamics_residual, kConstraintTol);
    EXPECT_LT(c.max_continuity_error, kConstraintTol);
    EXPECT_LT(c.max_load_sum_error, kConstraintTol);
    EXPECT_LT(c.max_load_bound_violation, kConstraintTol);
    EXPECT_LT(c.max_box_violation, kConstraintTol);
    // Both solvers stop at KKT residuals ~1e-9 (ours: 1e-9 absolute on the rows, IPOPT: tol
    // 1e-11 scaled); the reduced Hessian's smallest eigenvalue (~theta_l Delta = 0.05) turns
    // that into a solution error ~1e-8 in the loads, amplified along the plan by the unstable
    // ZMP dynamics (cosh(omega T) ~ 1e2): 1e-6 is the justified bound.
    ASSERT_EQ(nlp_plan.num_segments, qp_plan.num_segments);
    double d_lambda = 0.0, d_pos = 0.0;
    for (int k = 0; k < qp_plan.num_segments; ++k) {
      d_lambda = std::max(d_lambda, (nlp_plan.segments[k].lambda - qp_plan.segments[k].lambda).cwiseAbs().maxCoeff());
      d_pos = std::max(d_pos, (nlp_plan.segments[k].a.col(0) - qp_plan.segments[k].a.col(0)).cwiseAbs().maxCoeff());
    }
    RecordProperty(std::string(pc.name) + "_max_load_difference", Sci(d_lambda));
    RecordProperty(std::string(pc.name) + "_max_com_position_difference_m", Sci(d_pos));
    RecordProperty(std::string(pc.name) + "_qp_iterations", rq.iterations);
    EXPECT_LT(d_lambda, 1e-6);
    EXPECT_LT(d_pos, 1e-6);
    const double f_qp = PlanObjective(pb, qp.timeline(), qp_plan, true);
    EXPECT_NEAR(r.objective, f_qp, 1e-8 * std::max(1.0, f_qp));
  }
  EXPECT_GE(constrained_cases, 2);
}

TEST(FootstepNlp, FreeFootholdsLowerTheCostAndKeepTheConstraints) {
  ALPHRED_SKIP_WITHOUT_IPOPT();
  const PlanProblem pinned = FreeTrot(0.4, 1.0), free = FreeTrot(0.4, 0.0);
  FootstepNlpPlanner nlp;
  ComPlan a, b;
  const PlanResult ra = nlp.Solve(pinned, nullptr, &a);
  const PlanResult rb = nlp.Solve(free, nullptr, &b);
  ASSERT_EQ(ra.status, PlanStatus::kSolved);
  ASSERT_EQ(rb.status, PlanStatus::kSolved);
  // The pinned optimum is feasible for the free problem (alpha = 0: no foothold cost).
  EXPECT_LT(rb.objective, ra.objective);
  double moved = 0.0;
  for (int f = 0; f < kNumLimbs; ++f) moved = std::max(moved, (b.feet[f].steps[0].p_P_m - free.feet[f].steps[0].p_P_m).norm());
  EXPECT_GT(moved, 1e-3);
  testing::ExpectFeasible(free, b);
  // Every plan carries its safe stop: at rest on the nominal trajectory at T (D 3.4.3.2).
  EXPECT_NEAR(b.Sample(free.duration_s).v_PC_mps.head<2>().norm(), 0.0, 1e-8);
  EXPECT_NEAR((b.Sample(free.duration_s).p_PC_m.head<2>() - free.rf_P_m).norm(), 0.0, 1e-8);
}

PlanProblem NextProblem(const ComPlan& prev, double vx, double alpha, ComPlan* prev_in_new) {
  GaitPlanSpec next;
  NextGaitSpec(testing::TrotSpec(vx), prev, &next, prev_in_new);
  PlanProblem pb = MakeGaitPlanProblem(next);
  for (FootSchedule& f : pb.feet) f.steps[0].alpha = alpha;
  return pb;
}

TEST(FootstepNlp, WarmStartFromTheShiftedPlanTakesFewerIterations) {
  ALPHRED_SKIP_WITHOUT_IPOPT();
  const double vx = 0.3, alpha = 0.5;
  FootstepNlpPlanner nlp;
  PlanProblem first = FreeTrot(vx, alpha);
  first.feet[0].steps[1].p_P_m.z() = 0.0;
  ComPlan plan1;
  ASSERT_EQ(nlp.Solve(first, nullptr, &plan1).status, PlanStatus::kSolved);
  ComPlan shifted;
  const PlanProblem second = NextProblem(plan1, vx, alpha, &shifted);
  // The transform keeps the curve: the shifted plan at 0 is the old one at t_s1, moved.
  const double ts1 = plan1.FirstStepsDone_s();
  EXPECT_NEAR(shifted.Sample(0.0).p_PC_m.x(), plan1.Sample(ts1).p_PC_m.x() - vx * ts1, 1e-12);
  EXPECT_NEAR(shifted.Sample(0.1).v_PC_mps.y(), plan1.Sample(ts1 + 0.1).v_PC_mps.y(), 1e-12);
  ComPlan cold, warm;
  const PlanResult rc = nlp.Solve(second, nullptr, &cold);
  const PlanResult rw = nlp.Solve(second, &shifted, &warm);
  ASSERT_EQ(rc.status, PlanStatus::kSolved);
  ASSERT_EQ(rw.status, PlanStatus::kSolved);
  RecordProperty("cold_iterations", rc.iterations);
  RecordProperty("warm_iterations", rw.iterations);
  std::printf("NLP iterations: cold %d, warm %d\n", rc.iterations, rw.iterations);
  EXPECT_LT(rw.iterations, rc.iterations);
  EXPECT_NEAR(rw.objective, rc.objective, 1e-6 * std::max(1.0, rc.objective));
}

TEST(FootstepNlp, ImpossibleProblemsReturnAStatus) {
  ALPHRED_SKIP_WITHOUT_IPOPT();
  // A kinematic box no plan can keep (the CoM cannot follow the feet): both planners say so.
  PlanProblem pb = FreeTrot(0.3, 1.0);
  pb.kinematic_half_box_m = Vec2(0.02, 0.02);
  ComPlan untouched;
  untouched.duration_s = -1.0;
  ZmpQpPlanner qp;
  EXPECT_EQ(qp.Solve(pb, &untouched).status, PlanStatus::kInfeasible);
  FootstepNlpPlanner nlp;
  const PlanResult r = nlp.Solve(pb, nullptr, &untouched);
  EXPECT_NE(r.status, PlanStatus::kSolved);
  EXPECT_EQ(untouched.duration_s, -1.0);   // left as it was
}

TEST(FootstepNlp, IgnoresAStrayIpoptOptionFile) {
  ALPHRED_SKIP_WITHOUT_IPOPT();
  // IPOPT reads ./ipopt.opt by default; the planner must not.
  const std::filesystem::path old_dir = std::filesystem::current_path();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "alphred_plan_ipopt_opt";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "ipopt.opt") << "max_iter 1\n";
  std::filesystem::current_path(dir);
  FootstepNlpPlanner nlp;
  ComPlan plan;
  const PlanResult r = nlp.Solve(FreeTrot(0.3, 0.5), nullptr, &plan);
  std::filesystem::current_path(old_dir);
  std::filesystem::remove_all(dir);
  EXPECT_EQ(r.status, PlanStatus::kSolved);
  EXPECT_GT(r.iterations, 1);
}

}  // namespace
}  // namespace alphred::plan

#include "qp_test_problems.h"

#include <cmath>
#include <limits>

#include "testing/random_qp.h"

namespace alphred::qp::testing {

namespace {

std::shared_ptr<StagewiseQp> Make(std::uint64_t seed, RandomQpOptions o) {
  // ALPHRED-2's single rigid body, D Table 4.1.
  o.mass_kg = 17.55;
  o.inertia_kgm2 = Eigen::Vector3d(0.845, 1.296, 0.75);
  auto qp = std::make_shared<StagewiseQp>();
  MakeRandomMpcQp(seed, o, *qp);
  return qp;
}

std::vector<ProblemCase> Build() {
  std::vector<ProblemCase> cases;
  for (int horizon : {10, 16}) {
    for (int feet : {2, 4}) {
      for (double dist : {0.1, 1.0, 3.0}) {
        for (std::uint64_t seed : {1u, 2u}) {
          RandomQpOptions o;
          o.horizon = horizon;
          o.stance_feet = feet;
          o.disturbance = dist;
          cases.push_back({"N" + std::to_string(horizon) + "_feet" + std::to_string(feet) +
                               "_dist" + std::to_string(static_cast<int>(dist * 10)) + "_seed" +
                               std::to_string(seed),
                           Expect::kSolvable, Make(seed * 7 + horizon, o)});
        }
      }
    }
  }
  // The exact SRB structure (A = I + sparse, one A for all stages): the Riccati backend's
  // sparse path. One problem also has a dense A on a single stage, mixing both paths.
  for (int horizon : {10, 16}) {
    for (int feet : {2, 4}) {
      for (double dist : {0.1, 3.0}) {
        RandomQpOptions o;
        o.horizon = horizon;
        o.stance_feet = feet;
        o.disturbance = dist;
        o.a_perturbation = 0.0;
        cases.push_back({"srb_N" + std::to_string(horizon) + "_feet" + std::to_string(feet) +
                             "_dist" + std::to_string(static_cast<int>(dist * 10)),
                         Expect::kSolvable, Make(31 + horizon + feet, o)});
      }
    }
  }
  {
    RandomQpOptions o;
    o.disturbance = 1.0;
    o.a_perturbation = 0.0;
    o.flight_first = 4;
    o.flight_count = 2;
    cases.push_back({"srb_flight_stages", Expect::kSolvable, Make(41, o)});
    auto qp = Make(42, o);
    for (int i = 0; i < 12; ++i) {
      for (int j = 0; j < 12; ++j) qp->stages[5].A(i, j) += 1e-3 * std::sin(12.0 * i + j + 1.0);
    }
    cases.push_back({"srb_one_dense_stage", Expect::kSolvable, qp});
  }
  {
    RandomQpOptions o;   // a flight phase: stages 3..5 have no stance foot (nu_k = 0)
    o.flight_first = 3;
    o.flight_count = 3;
    o.disturbance = 1.0;
    cases.push_back({"flight_stages", Expect::kSolvable, Make(11, o)});
    o.flight_first = 0;  // the first stage without inputs
    o.flight_count = 2;
    cases.push_back({"flight_first_stages", Expect::kSolvable, Make(12, o)});
    o.flight_first = 8;  // the last stages without inputs
    cases.push_back({"flight_last_stages", Expect::kSolvable, Make(13, o)});
    o.flight_first = 0;  // every stage without inputs: nothing to optimize
    o.flight_count = o.horizon;
    cases.push_back({"all_flight", Expect::kSolvable, Make(14, o)});
  }
  {
    RandomQpOptions o;
    auto qp = Make(21, o);   // f_z lower bound above the upper bound
    qp->stages[4].lbu[2] = 250.0;
    cases.push_back({"infeasible_fz_bounds", Expect::kInfeasible, qp});

    qp = Make(22, o);        // a D row f_z <= 5 against the bound f_z >= 10
    qp->stages[2].D.row(0).setZero();
    qp->stages[2].D(0, 2) = 1.0;
    qp->stages[2].d[0] = 5.0;
    cases.push_back({"infeasible_row_vs_bound", Expect::kInfeasible, qp});

    qp = Make(23, o);        // contradictory D rows: f_x <= -1 and -f_x <= -1
    QpStage& s = qp->stages[6];
    s.D.row(0).setZero();
    s.D(0, 0) = 1.0;
    s.d[0] = -1.0;
    s.D.row(1).setZero();
    s.D(1, 0) = -1.0;
    s.d[1] = -1.0;
    cases.push_back({"infeasible_contradictory_rows", Expect::kInfeasible, qp});

    qp = Make(24, o);        // a NaN in the data: no NaN may come back
    qp->stages[3].Q(1, 1) = std::numeric_limits<double>::quiet_NaN();
    cases.push_back({"nan_weight", Expect::kNumericalFailure, qp});
  }
  return cases;
}

}  // namespace

const std::vector<ProblemCase>& ConformanceProblems() {
  static const std::vector<ProblemCase> cases = Build();
  return cases;
}

}  // namespace alphred::qp::testing

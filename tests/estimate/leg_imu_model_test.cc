// The EKF's Jacobians against central finite differences of the very functions the filters
// propagate and measure with (leg_imu_model.h), in the error coordinates x [+] dx.
#include <random>

#include <gtest/gtest.h>

#include "core/so3.h"
#include "estimate/leg_imu_model.h"
#include "tolerances.h"

namespace alphred::estimate {
namespace {

NominalState RandomState(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  auto v = [&] { return Vec3(U(rng), U(rng), U(rng)); };
  NominalState x;
  x.r_W_m = v();
  x.v_W_mps = v();
  x.q_WB = Quat(Exp(2.0 * v()));
  for (Vec3& p : x.p_WF_m) p = v();
  x.b_a_B_mps2 = 0.1 * v();
  x.b_w_B_radps = 0.05 * v();
  return x;
}

ProcessInput RandomInput(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  ProcessInput u;
  u.imu.f_B_mps2 = Vec3(U(rng), U(rng), 9.81 + U(rng));
  u.imu.w_B_radps = 3.0 * Vec3(U(rng), U(rng), U(rng));
  for (int i = 0; i < kNumLimbs; ++i) {
    u.w_FB_B_radps[i] = 4.0 * Vec3(U(rng), U(rng), U(rng));
    u.rolling_radius_m[i] = i % 2 ? 0.02 : 0.0;   // two rolling feet, two still ones
  }
  return u;
}

TEST(LegImuModel, BoxMinusInvertsBoxPlus) {
  std::mt19937 rng(1);
  std::normal_distribution<double> N(0.0, 0.3);
  for (int k = 0; k < 100; ++k) {
    const NominalState x = RandomState(rng);
    ErrorVec d;
    for (int j = 0; j < kErrorDim; ++j) d[j] = N(rng);
    const ErrorVec back = BoxMinus(BoxPlus(x, d), x);
    EXPECT_LT((back - d).cwiseAbs().maxCoeff(), test::kBoxTol);
  }
}

TEST(LegImuModel, QuatExpIsTheRotationExponential) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> U(-2.0, 2.0);
  for (double scale : {1e-9, 1e-5, 1e-3, 1.0}) {
    const Vec3 phi = scale * Vec3(U(rng), U(rng), U(rng));
    EXPECT_LT((QuatExp(phi).toRotationMatrix() - Exp(phi)).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_NEAR(QuatExp(phi).norm(), 1.0, 1e-15);
  }
}

TEST(LegImuModel, ProcessJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(3);
  for (double dt : {0.0025, 0.05}) {   // the estimator's interval, and one where every term is large
    for (int k = 0; k < 20; ++k) {
      const NominalState x = RandomState(rng);
      const ProcessInput u = RandomInput(rng);
      ErrorCov F;
      ProcessJacobian(x, u, dt, &F);
      const NominalState y0 = Propagate(x, u, dt);
      for (int j = 0; j < kErrorDim; ++j) {
        ErrorVec e = ErrorVec::Zero();
        e[j] = test::kFdStep;
        const ErrorVec fd = (BoxMinus(Propagate(BoxPlus(x, e), u, dt), y0) -
                             BoxMinus(Propagate(BoxPlus(x, -e), u, dt), y0)) / (2 * test::kFdStep);
        EXPECT_LT((fd - F.col(j)).cwiseAbs().maxCoeff(), test::kFdTol) << "column " << j << " dt " << dt;
      }
    }
  }
}

TEST(LegImuModel, FootMeasurementJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(4);
  for (int k = 0; k < 20; ++k) {
    const NominalState x = RandomState(rng);
    for (int foot = 0; foot < kNumLimbs; ++foot) {
      Eigen::Matrix<double, 3, kErrorDim> H;
      FootMeasurementJacobian(x, foot, &H);
      for (int j = 0; j < kErrorDim; ++j) {
        ErrorVec e = ErrorVec::Zero();
        e[j] = test::kFdStep;
        const Vec3 fd = (FootMeasurement(BoxPlus(x, e), foot) - FootMeasurement(BoxPlus(x, -e), foot)) / (2 * test::kFdStep);
        EXPECT_LT((fd - H.col(j)).cwiseAbs().maxCoeff(), test::kFdTol) << "foot " << foot << " column " << j;
      }
    }
  }
}

TEST(LegImuModel, FootMeasurementIsTheBodyFrameFoot) {
  // D (2.7) on a hand-made case: body at (1, 0, 0.5) yawed by 90 degrees, foot at (1, 1, 0).
  NominalState x;
  x.r_W_m = Vec3(1, 0, 0.5);
  x.q_WB = Quat(RotationFromRollPitchYaw(0, 0, 1.5707963267948966));
  x.p_WF_m[2] = Vec3(1, 1, 0);
  EXPECT_LT((FootMeasurement(x, 2) - Vec3(1, 0, -0.5)).norm(), 1e-15);
}

TEST(LegImuModel, SeedJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(5);
  for (int k = 0; k < 20; ++k) {
    const NominalState x = RandomState(rng);
    const Vec3 s(0.3, -0.2, -0.4);
    Eigen::Matrix<double, 3, kErrorDim> J;
    FootSeedJacobian(x, s, &J);
    auto seed = [&](const NominalState& y) { return Vec3(y.r_W_m + y.q_WB * s); };
    for (int j = 0; j < kErrorDim; ++j) {
      ErrorVec e = ErrorVec::Zero();
      e[j] = test::kFdStep;
      const Vec3 fd = (seed(BoxPlus(x, e)) - seed(BoxPlus(x, -e))) / (2 * test::kFdStep);
      EXPECT_LT((fd - J.col(j)).cwiseAbs().maxCoeff(), test::kFdTol) << "column " << j;
    }
  }
}

TEST(LegImuModel, PropagateIntegratesConstantAccelerationExactly) {
  // D (2.1)-(2.2) are exact for a constant world acceleration: r = r0 + v0 t + a t^2 / 2.
  NominalState x;
  x.q_WB = Quat(RotationFromRollPitchYaw(0.2, -0.1, 0.7));
  x.v_W_mps = Vec3(0.3, -0.2, 0.1);
  const Vec3 a_W(0.5, 0.2, -0.3);
  ProcessInput u;
  u.imu.f_B_mps2 = x.q_WB.conjugate() * (a_W + Vec3(0, 0, kGravity));
  const double dt = 0.01;
  NominalState y = x;
  for (int k = 0; k < 100; ++k) y = Propagate(y, u, dt);
  EXPECT_LT((y.r_W_m - (x.v_W_mps + 0.5 * a_W)).norm(), 1e-12);
  EXPECT_LT((y.v_W_mps - (x.v_W_mps + a_W)).norm(), 1e-12);
}

TEST(LegImuModel, RollingFootMovesWithTheTibia) {
  // A tibia turning at w about the world y axis rolls its sphere centre forward at rho w.
  NominalState x;
  ProcessInput u;
  u.w_FB_B_radps[0] = Vec3(0, 2.0, 0);
  u.rolling_radius_m[0] = 0.02;
  const NominalState y = Propagate(x, u, 0.1);
  EXPECT_LT((y.p_WF_m[0] - Vec3(0.02 * 2.0 * 0.1, 0, 0)).norm(), 1e-15);
  EXPECT_EQ(y.p_WF_m[1], x.p_WF_m[1]);
}

// FootSlipVelocityW against central differences of the foot-sphere centre the reading
// implies, r(t) + R(t) s(t), on random states moving at constant v and w_B: a foot sliding at
// a known velocity reads that velocity; a rolling foot whose centre moves by D (2.4)'s rolling
// reads zero.
TEST(LegImuModel, FootSlipVelocityIsTheReadFootsMotionOverTheGround) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const double h = test::kFdStep;
  for (int trial = 0; trial < 20; ++trial) {
    const NominalState x = RandomState(rng);
    const Vec3 w_B(3.0 * U(rng), 3.0 * U(rng), 3.0 * U(rng));
    const Vec3 w_FB(4.0 * U(rng), 4.0 * U(rng), 4.0 * U(rng));
    const Vec3 v_slide_W(U(rng), U(rng), 0.0);
    const double rho = trial % 2 ? 0.02 : 0.0;
    const Vec3 v_roll_W = rho * (x.q_WB * (w_B + w_FB)).cross(Vec3::UnitZ());
    const Vec3 p0 = x.p_WF_m[0];
    // The reading at time t: s(t) = R(t)^T (p(t) - r(t)), body rate w_B (w = w_B + b_w).
    auto reading = [&](double t) {
      const Mat3 R = x.q_WB.toRotationMatrix() * Exp(t * w_B);
      const Vec3 r = x.r_W_m + t * x.v_W_mps;
      const Vec3 p = p0 + t * (v_slide_W + v_roll_W);
      return Vec3(R.transpose() * (p - r));
    };
    const Vec3 s = reading(0.0);
    const Vec3 s_dot = (reading(h) - reading(-h)) / (2.0 * h);
    const Vec3 v = FootSlipVelocityW(x, w_B, s, s_dot, w_FB, rho);
    EXPECT_LT((v - v_slide_W).norm(), test::kFdTol) << "trial " << trial;
  }
}

// FeetPairYawRate against central differences of two readings s(t) = R(t)^T (p(t) - r(t)) of
// feet that hold (their centres move only by D (2.4)'s rolling) on random states turning at a
// known body rate w_B: the pair reads y = w_B . m_B. Where the feet stand at one height in the
// world, m_B is the body's up direction and y the world-vertical rate (R w_B).z, the yaw rate.
TEST(LegImuModel, FeetPairYawRateIsTheBodysTurnAboutTheVertical) {
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const double h = test::kFdStep;
  for (int trial = 0; trial < 20; ++trial) {
    NominalState x = RandomState(rng);
    const bool level_pair = trial % 4 < 2;
    // The pair 0.2-0.8 m apart across the vertical (the filter takes pairs from 0.2 m).
    x.p_WF_m[1] = x.p_WF_m[0] + Vec3(0.5 + 0.3 * U(rng), 0.3 * U(rng), level_pair ? 0.0 : 0.1 * U(rng));
    const Vec3 w_B(3.0 * U(rng), 3.0 * U(rng), 3.0 * U(rng));
    const LimbArray3 w_FB = {4.0 * Vec3(U(rng), U(rng), U(rng)), 4.0 * Vec3(U(rng), U(rng), U(rng)), Vec3::Zero(),
                             Vec3::Zero()};
    const double rho = trial % 2 ? 0.02 : 0.0;
    auto reading = [&](int foot, double t) {
      const Vec3 v_roll_W = rho * (x.q_WB * (w_B + w_FB[foot])).cross(Vec3::UnitZ());
      const Mat3 R = x.q_WB.toRotationMatrix() * Exp(t * w_B);
      const Vec3 r = x.r_W_m + t * x.v_W_mps;
      return Vec3(R.transpose() * (x.p_WF_m[foot] + t * v_roll_W - r));
    };
    const Vec3 up_B = x.q_WB.conjugate() * Vec3::UnitZ();
    std::array<Vec3, 2> s, s_dot;
    for (int f = 0; f < 2; ++f) {
      s[f] = reading(f, 0.0);
      s_dot[f] = (reading(f, h) - reading(f, -h)) / (2.0 * h);
    }
    const PairYawRate pair = FeetPairYawRate(up_B, s[0], s[1], s_dot[0], s_dot[1], w_FB[0], w_FB[1], rho);
    EXPECT_NEAR(pair.y_radps, w_B.dot(pair.m_B), test::kFdTol) << "trial " << trial;
    const Vec3 d_W = x.p_WF_m[1] - x.p_WF_m[0];
    EXPECT_NEAR(pair.span_m, d_W.head<2>().norm(), 1e-12) << "trial " << trial;
    if (level_pair) {
      EXPECT_LT((pair.m_B - up_B).norm(), 1e-12) << "trial " << trial;
      EXPECT_NEAR(pair.y_radps, (x.q_WB * w_B).z(), test::kFdTol) << "trial " << trial;
    }
  }
}

}  // namespace
}  // namespace alphred::estimate

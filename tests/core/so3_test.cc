#include "core/so3.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace alphred {
namespace {

// Tolerances (STYLE 14: one place).
constexpr double kExactTol = 1e-15;         // identities that hold to rounding on O(1) values
constexpr double kRotationTol = 1e-13;      // max |entry| difference of two rotations
constexpr double kLogTol = 1e-13;           // |Log(Exp(w)) - w| for |w| up to pi (rad)
constexpr double kTinyRelTol = 1e-14;       // |Log(Exp(w)) - w| / |w| for tiny |w|
constexpr double kSymmetricPartTol = 1e-15; // / |w|: symmetric part of Exp(w) at tiny |w|
constexpr double kEulerAngleTol = 1e-12;    // rad, angle round trip away from gimbal lock
constexpr double kFdStep = 1e-5;            // central differences
constexpr double kFdTol = 1e-8;             // ~ sqrt(eps) (STYLE 12)
constexpr double kPdSettledTol = 1e-6;      // rad and rad/s after the PD simulation
constexpr double kEnergyRiseTol = 1e-6;     // per step, relative to V(0): integration error

constexpr double kPi = std::numbers::pi;
constexpr int kRandomSamples = 500;

double MaxAbs(const Mat3& M) { return M.cwiseAbs().maxCoeff(); }

Vec3 RandomUnit(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Vec3(n(rng), n(rng), n(rng)).normalized();
}

Mat3 RandomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Quat(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

// Eigen's own angle-axis rotation: an implementation independent of ours.
Mat3 EigenRotation(const Vec3& w) {
  const double t = w.norm();
  if (t == 0.0) return Mat3::Identity();
  return Eigen::AngleAxisd(t, w / t).toRotationMatrix();
}

double AngleDifference(double a, double b) { return std::remainder(a - b, 2.0 * kPi); }

// ---------------------------------------------------------------------------- Hat / Vee

TEST(So3Hat, IsTheCrossProductMatrix) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int i = 0; i < kRandomSamples; ++i) {
    const Vec3 a(u(rng), u(rng), u(rng));
    const Vec3 b(u(rng), u(rng), u(rng));
    EXPECT_LT((Hat(a) * b - a.cross(b)).norm(), kExactTol * 10.0);
    EXPECT_EQ(Hat(a) + Hat(a).transpose(), Mat3::Zero());
  }
}

TEST(So3Hat, VeeIsItsInverse) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int i = 0; i < kRandomSamples; ++i) {
    const Vec3 w(u(rng), u(rng), u(rng));
    EXPECT_EQ(Vee(Hat(w)), w);
    const Mat3 S = Hat(Vec3(u(rng), u(rng), u(rng)));
    EXPECT_EQ(Hat(Vee(S)), S);
  }
}

TEST(So3Hat, VeeOfANonSkewMatrixIsItsSkewPart) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int i = 0; i < kRandomSamples; ++i) {
    const Vec3 w(u(rng), u(rng), u(rng));
    Mat3 A;
    for (int k = 0; k < 9; ++k) A(k) = u(rng);
    const Mat3 symmetric = A + A.transpose();
    EXPECT_LT((Vee(Hat(w) + symmetric) - w).norm(), kExactTol * 10.0);
    EXPECT_LT((Vee(A) - Vee(0.5 * (A - A.transpose()))).norm(), kExactTol * 10.0);
  }
}

// ---------------------------------------------------------------------------- Exp

TEST(So3Exp, IsARotationAndEqualsEigenAngleAxis) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> angle(0.0, 3.0 * kPi);   // also past pi
  for (int i = 0; i < kRandomSamples; ++i) {
    const Vec3 w = angle(rng) * RandomUnit(rng);
    const Mat3 R = Exp(w);
    EXPECT_LT(MaxAbs(R.transpose() * R - Mat3::Identity()), kRotationTol) << w.transpose();
    EXPECT_NEAR(R.determinant(), 1.0, kRotationTol);
    EXPECT_LT(MaxAbs(R - EigenRotation(w)), kRotationTol) << w.transpose();
  }
}

TEST(So3Exp, TinyAnglesAreExact) {
  std::mt19937 rng(5);
  EXPECT_EQ(Exp(Vec3::Zero()), Mat3::Identity());
  for (double t : {1e-300, 1e-150, 1e-12, 1e-9, 1e-5, 9.99e-4, 1.001e-3}) {
    const Vec3 w = t * RandomUnit(rng);
    const Mat3 R = Exp(w);
    EXPECT_LT(MaxAbs(R - EigenRotation(w)), kExactTol) << t;
    EXPECT_LT(MaxAbs(R.transpose() * R - Mat3::Identity()), kExactTol) << t;
    // The skew part is sin(t) n, to relative precision, where a 0/0 would show. The
    // off-diagonal symmetric part (1 - cos t)/t^2 w_i w_j ~ t^2 shares entries of size t, so it
    // is exact to eps t; a (1 - cos t) evaluated as such would be off by eps.
    EXPECT_LT((Vee(R) - std::sin(t) * w / t).norm(), kTinyRelTol * t) << t;
    const double t2 = t * t;
    const double b = 0.5 - t2 / 24.0 + t2 * t2 / 720.0;   // the series, to O(t^6)
    for (int i = 0; i < 3; ++i) {
      for (int j = i + 1; j < 3; ++j) {
        const double expected = b * w(i) * w(j);
        EXPECT_NEAR(0.5 * (R(i, j) + R(j, i)), expected, kSymmetricPartTol * t) << t;
      }
    }
  }
}

// The first-order change of Exp is Exp(w) Hat(Jr(w) d): check Jr against central differences.
TEST(So3Exp, DerivativeMatchesFiniteDifferences) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> angle(0.0, kPi);
  std::vector<Vec3> points = {Vec3::Zero(), 1e-9 * RandomUnit(rng), 1e-4 * RandomUnit(rng),
                              (kPi - 1e-9) * RandomUnit(rng), kPi * RandomUnit(rng),
                              4.0 * RandomUnit(rng)};
  for (int i = 0; i < 50; ++i) points.push_back(angle(rng) * RandomUnit(rng));
  for (const Vec3& w : points) {
    const Mat3 R = Exp(w);
    const Mat3 Jr = RightJacobian(w);
    for (int j = 0; j < 3; ++j) {
      const Vec3 d = Vec3::Unit(j);
      const Mat3 fd = (Exp(w + kFdStep * d) - Exp(w - kFdStep * d)) / (2.0 * kFdStep);
      EXPECT_LT(MaxAbs(fd - R * Hat(Jr * d)), kFdTol) << w.transpose() << " j " << j;
    }
  }
}

TEST(So3Exp, RightJacobianInverseIsTheInverse) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(0.0, kPi);
  std::vector<Vec3> points = {Vec3::Zero(), 1e-9 * RandomUnit(rng), 9.99e-4 * RandomUnit(rng),
                              1.001e-3 * RandomUnit(rng), kPi * RandomUnit(rng),
                              5.0 * RandomUnit(rng)};
  for (int i = 0; i < kRandomSamples; ++i) points.push_back(angle(rng) * RandomUnit(rng));
  for (const Vec3& w : points) {
    EXPECT_LT(MaxAbs(RightJacobian(w) * RightJacobianInverse(w) - Mat3::Identity()),
              kRotationTol)
        << w.transpose();
    // psi^T Jr(psi)^{-1} = psi^T, used by the PD law's energy argument.
    EXPECT_LT((RightJacobianInverse(w).transpose() * w - w).norm(), kRotationTol);
  }
}

// ---------------------------------------------------------------------------- Log

TEST(So3Log, InvertsExpForRandomAngles) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> angle(0.0, kPi);
  for (int i = 0; i < kRandomSamples; ++i) {
    const Vec3 w = angle(rng) * RandomUnit(rng);
    EXPECT_LT((Log(Exp(w)) - w).norm(), kLogTol) << w.transpose();
  }
}

TEST(So3Log, InvertsExpAtTinyAngles) {
  std::mt19937 rng(9);
  EXPECT_EQ(Log(Mat3::Identity()), Vec3::Zero());
  for (double t : {1e-150, 1e-12, 1e-9, 1e-5, 9.99e-4, 1.001e-3}) {
    for (int i = 0; i < 20; ++i) {
      const Vec3 w = t * RandomUnit(rng);
      EXPECT_LT((Log(Exp(w)) - w).norm(), kTinyRelTol * t) << t;
      // Against Eigen's rotation too, not only our own Exp.
      EXPECT_LT((Log(EigenRotation(w)) - w).norm(), kTinyRelTol * t) << t;
    }
  }
}

TEST(So3Log, InvertsExpNearPi) {
  std::mt19937 rng(10);
  for (double gap : {1e-1, 1e-3, 1e-5, 1e-7, 1e-9, 1e-12}) {
    for (int i = 0; i < 20; ++i) {
      const Vec3 w = (kPi - gap) * RandomUnit(rng);
      EXPECT_LT((Log(Exp(w)) - w).norm(), kLogTol) << gap;
      EXPECT_LT((Log(EigenRotation(w)) - w).norm(), kLogTol) << gap;
    }
  }
}

TEST(So3Log, AtExactlyPiReturnsOneOfTheTwoLogs) {
  std::mt19937 rng(11);
  std::vector<Mat3> rotations = {Vec3(1, -1, -1).asDiagonal(), Vec3(-1, 1, -1).asDiagonal(),
                                 Vec3(-1, -1, 1).asDiagonal()};
  std::vector<Vec3> axes = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  for (int i = 0; i < 50; ++i) {
    axes.push_back(RandomUnit(rng));
    rotations.push_back(Exp(kPi * axes.back()));
  }
  for (std::size_t i = 0; i < rotations.size(); ++i) {
    const Vec3 w = Log(rotations[i]);
    EXPECT_NEAR(w.norm(), kPi, kLogTol);
    EXPECT_NEAR(std::abs(w.dot(axes[i])), kPi, kLogTol);   // along the axis, either sign
    EXPECT_LT(MaxAbs(Exp(w) - rotations[i]), kRotationTol);
  }
}

TEST(So3Log, ReturnsNormAtMostPi) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> angle(kPi, 2.0 * kPi);
  for (int i = 0; i < kRandomSamples; ++i) {
    const Vec3 n = RandomUnit(rng);
    const double t = angle(rng);
    const Vec3 w = Log(Exp(t * n));
    EXPECT_LE(w.norm(), kPi + kExactTol);
    if (t > kPi + 1e-6) {   // past pi the log is the rotation the short way round
      EXPECT_LT((w - (t - 2.0 * kPi) * n).norm(), kLogTol) << t;
    }
  }
}

TEST(So3Log, ExpOfLogIsTheRotation) {
  std::mt19937 rng(13);
  std::vector<Mat3> rotations;
  for (int i = 0; i < kRandomSamples; ++i) rotations.push_back(RandomRotation(rng));
  // Near the identity and near a half turn, where the branches of Log change.
  for (double t : {1e-9, 9.99e-4, 1.001e-3, kPi / 2.0 - 1e-9, kPi / 2.0 + 1e-9, kPi - 1e-9}) {
    rotations.push_back(EigenRotation(t * RandomUnit(rng)));
  }
  for (const Mat3& R : rotations) {
    const Vec3 w = Log(R);
    EXPECT_LE(w.norm(), kPi + kExactTol);
    EXPECT_LT(MaxAbs(Exp(w) - R), kRotationTol);
  }
}

// d/ds Log(Exp(psi) Exp(s d)) at s = 0 is Jr(psi)^{-1} d.
TEST(So3Log, DerivativeMatchesFiniteDifferences) {
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> angle(0.0, kPi - 1e-3);
  std::vector<Vec3> points = {Vec3::Zero(), 1e-9 * RandomUnit(rng), 2.0 * RandomUnit(rng),
                              (kPi - 1e-3) * RandomUnit(rng)};
  for (int i = 0; i < 50; ++i) points.push_back(angle(rng) * RandomUnit(rng));
  for (const Vec3& psi : points) {
    const Mat3 R = Exp(psi);
    for (int j = 0; j < 3; ++j) {
      const Vec3 d = Vec3::Unit(j);
      const Vec3 fd = (Log(R * Exp(kFdStep * d)) - Log(R * Exp(-kFdStep * d))) / (2.0 * kFdStep);
      EXPECT_LT((fd - RightJacobianInverse(psi) * d).norm(), kFdTol) << psi.transpose();
    }
  }
}

// ---------------------------------------------------------------------------- Euler angles

TEST(So3Euler, RotationIsZThenYThenX) {
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  for (int i = 0; i < kRandomSamples; ++i) {
    const double roll = u(rng), pitch = u(rng), yaw = u(rng);
    const Mat3 expected = (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) *
                           Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
                           Eigen::AngleAxisd(roll, Vec3::UnitX()))
                              .toRotationMatrix();
    EXPECT_LT(MaxAbs(RotationFromRollPitchYaw(roll, pitch, yaw) - expected), kRotationTol);
  }
}

TEST(So3Euler, RoundTripOverRandomAngles) {
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> about(-kPi, kPi);
  std::uniform_real_distribution<double> tilt(-kPi / 2.0 + 1e-3, kPi / 2.0 - 1e-3);
  for (int i = 0; i < kRandomSamples; ++i) {
    const Vec3 rpy(about(rng), tilt(rng), about(rng));
    const Mat3 R = RotationFromRollPitchYaw(rpy.x(), rpy.y(), rpy.z());
    const Vec3 back = RollPitchYaw(R);
    EXPECT_LT((back - rpy).cwiseAbs().maxCoeff(), kEulerAngleTol) << rpy.transpose();
    EXPECT_NEAR(YawOf(R), rpy.z(), kEulerAngleTol);
  }
}

TEST(So3Euler, AnyRotationIsReproduced) {
  std::mt19937 rng(17);
  for (int i = 0; i < kRandomSamples; ++i) {
    const Mat3 R = RandomRotation(rng);
    const Vec3 rpy = RollPitchYaw(R);
    EXPECT_LE(std::abs(rpy.x()), kPi);
    EXPECT_LE(std::abs(rpy.y()), kPi / 2.0);
    EXPECT_LE(std::abs(rpy.z()), kPi);
    EXPECT_LT(MaxAbs(RotationFromRollPitchYaw(rpy.x(), rpy.y(), rpy.z()) - R), kRotationTol);
  }
}

// At pitch = +-pi/2 only yaw -+ roll is defined: the convention is roll = 0.
TEST(So3Euler, GimbalLockPutsTheTurnIntoYaw) {
  std::mt19937 rng(18);
  std::uniform_real_distribution<double> about(-kPi, kPi);
  for (int i = 0; i < 100; ++i) {
    const double roll = about(rng), yaw = about(rng);
    for (double sign : {1.0, -1.0}) {
      const Mat3 R = RotationFromRollPitchYaw(roll, sign * kPi / 2.0, yaw);
      // The same rotation composed by Eigen from quaternions, with its own rounding.
      const Mat3 R_eigen = (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) *
                            Eigen::AngleAxisd(sign * kPi / 2.0, Vec3::UnitY()) *
                            Eigen::AngleAxisd(roll, Vec3::UnitX()))
                               .toRotationMatrix();
      EXPECT_EQ(RollPitchYaw(R_eigen).x(), 0.0);
      EXPECT_NEAR(AngleDifference(RollPitchYaw(R_eigen).z(), yaw - sign * roll), 0.0,
                  kEulerAngleTol);
      const Vec3 rpy = RollPitchYaw(R);
      EXPECT_EQ(rpy.x(), 0.0);
      EXPECT_NEAR(rpy.y(), sign * kPi / 2.0, kEulerAngleTol);
      EXPECT_NEAR(AngleDifference(rpy.z(), yaw - sign * roll), 0.0, kEulerAngleTol);
      EXPECT_NEAR(AngleDifference(YawOf(R), yaw - sign * roll), 0.0, kEulerAngleTol);
      EXPECT_LT(MaxAbs(RotationFromRollPitchYaw(rpy.x(), rpy.y(), rpy.z()) - R), kRotationTol);
    }
  }
}

// Just off the lock the angles are ill-conditioned, but the rotation is still reproduced.
TEST(So3Euler, NearGimbalLockTheRotationIsReproduced) {
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> about(-kPi, kPi);
  for (double gap : {1e-4, 1e-7, 1e-10, 1e-11, 1e-12, 1e-13, 1e-14}) {
    for (double sign : {1.0, -1.0}) {
      for (int i = 0; i < 20; ++i) {
        const double pitch = sign * (kPi / 2.0 - gap);
        // Composed by Eigen from quaternions: R(2,1) and R(2,2) carry absolute rounding
        // errors (not relative ones as from a product cos(pitch) sin(roll)).
        const Mat3 R = (Eigen::AngleAxisd(about(rng), Vec3::UnitZ()) *
                        Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
                        Eigen::AngleAxisd(about(rng), Vec3::UnitX()))
                           .toRotationMatrix();
        const Vec3 rpy = RollPitchYaw(R);
        EXPECT_NEAR(rpy.y(), pitch, kEulerAngleTol) << gap;
        EXPECT_LT(MaxAbs(RotationFromRollPitchYaw(rpy.x(), rpy.y(), rpy.z()) - R), kRotationTol)
            << gap;
      }
    }
  }
}

TEST(So3Euler, YawOfAPureYawIsTheYaw) {
  for (double yaw : {-kPi, -2.0, -1e-9, 0.0, 1e-9, 1.0, 3.0, kPi}) {
    EXPECT_NEAR(AngleDifference(YawOf(Exp(yaw * Vec3::UnitZ())), yaw), 0.0, kExactTol * 10.0);
  }
}

// ---------------------------------------------------------------------------- PD on SO(3)

TEST(So3Pd, TorqueOpposesTheErrorAndTheRateError) {
  const Mat3 Kp = Vec3(10.0, 20.0, 30.0).asDiagonal();
  const Mat3 Kd = Vec3(1.0, 2.0, 3.0).asDiagonal();
  const Mat3 R_WD = RotationFromRollPitchYaw(0.2, -0.1, 1.0);
  // B is D turned by +0.1 rad about its z axis and spinning at w_B; D is at rest.
  const Mat3 R_WB = R_WD * Exp(Vec3(0.0, 0.0, 0.1));
  const Vec3 w_B(0.5, 0.0, 0.0);
  EXPECT_LT((AttitudeError(R_WD, R_WB) - Vec3(0.0, 0.0, 0.1)).norm(), kLogTol);
  const Vec3 tau_B = So3PdTorque(R_WB, w_B, R_WD, Vec3::Zero(), Kp, Kd);
  EXPECT_LT((tau_B - Vec3(-0.5, 0.0, -3.0)).norm(), kLogTol);
  // A desired frame turning with the body: no rate error, whatever the attitude error. w_D is
  // in D, w_B in B, and B is D turned about z: the same vector has different coordinates.
  const Vec3 w_D(0.3, 0.4, 0.0);
  const Vec3 w_B_same = Exp(Vec3(0.0, 0.0, 0.1)).transpose() * w_D;
  EXPECT_LT((So3PdTorque(R_WB, w_B_same, R_WD, w_D, Kp, Kd) - Vec3(0.0, 0.0, -3.0)).norm(),
            kLogTol);
}

// The rigid body J w' + w x J w = tau under the PD law; semi-implicit Euler with the exact
// rotation update R <- R Exp(h w) keeps R on SO(3).
struct Attitude {
  Mat3 R_WB;
  Vec3 w_B;
};

struct PdRun {
  double final_error_rad = 0.0;
  double final_rate_error_radps = 0.0;
  double max_energy_rise = 0.0;   // max over steps of V(k+1) - V(k), relative to V(0)
  bool energy_defined = false;
};

constexpr double kStepS = 1e-3;
const Vec3 kInertiaKgm2(0.15, 0.35, 0.40);   // about ALPHRED-2's body (D Table 4.1 order)

PdRun SimulatePd(Attitude x, const Mat3& R_WD0, const Vec3& w_D, const Mat3& Kp,
                 const Mat3& Kd, double duration_s) {
  const Mat3 J = kInertiaKgm2.asDiagonal();
  const Mat3 J_inv = J.inverse();
  const bool scalar_kp = Kp.isApprox(Kp(0, 0) * Mat3::Identity()) && w_D.isZero();
  auto energy = [&](const Attitude& a, const Mat3& R_WD) {
    return 0.5 * a.w_B.dot(J * a.w_B) + 0.5 * Kp(0, 0) * AttitudeError(R_WD, a.R_WB).squaredNorm();
  };
  PdRun run;
  run.energy_defined = scalar_kp;
  const double v0 = energy(x, R_WD0);
  double v_prev = v0;
  const int steps = static_cast<int>(std::lround(duration_s / kStepS));
  Mat3 R_WD = R_WD0;
  for (int k = 0; k < steps; ++k) {
    const Vec3 tau_B = So3PdTorque(x.R_WB, x.w_B, R_WD, w_D, Kp, Kd);
    x.w_B += kStepS * J_inv * (tau_B - x.w_B.cross(J * x.w_B));
    x.R_WB = x.R_WB * Exp(kStepS * x.w_B);
    R_WD = R_WD0 * Exp((k + 1) * kStepS * w_D);
    if (scalar_kp) {
      const double v = energy(x, R_WD);
      run.max_energy_rise = std::max(run.max_energy_rise, (v - v_prev) / v0);
      v_prev = v;
    }
  }
  const Mat3 R_DB = R_WD.transpose() * x.R_WB;
  run.final_error_rad = Log(R_DB).norm();
  run.final_rate_error_radps = (x.w_B - R_DB.transpose() * w_D).norm();
  return run;
}

std::vector<Attitude> InitialErrors(const Mat3& R_WD, std::mt19937& rng) {
  std::vector<Attitude> starts;
  for (double angle : {0.3, 1.5, 2.5, kPi - 1e-3, kPi - 1e-9, kPi}) {
    starts.push_back({R_WD * Exp(angle * RandomUnit(rng)), Vec3::Zero()});
    starts.push_back({R_WD * Exp(angle * RandomUnit(rng)), 2.0 * RandomUnit(rng)});
  }
  // Near pi, spinning away from the target: it has to come round the other way.
  const Vec3 n = RandomUnit(rng);
  starts.push_back({R_WD * Exp((kPi - 1e-3) * n), 1.0 * n});
  return starts;
}

TEST(So3Pd, ScalarKpConvergesFromAnyErrorAndDissipatesEnergy) {
  std::mt19937 rng(20);
  const Mat3 Kp = 40.0 * Mat3::Identity();
  const Mat3 Kd = Vec3(5.0, 7.0, 8.0).asDiagonal();
  const Mat3 R_WD = RotationFromRollPitchYaw(0.1, -0.2, 2.0);
  for (const Attitude& start : InitialErrors(R_WD, rng)) {
    const PdRun run = SimulatePd(start, R_WD, Vec3::Zero(), Kp, Kd, 10.0);
    const double initial = AttitudeError(R_WD, start.R_WB).norm();
    EXPECT_LT(run.final_error_rad, kPdSettledTol) << initial;
    EXPECT_LT(run.final_rate_error_radps, kPdSettledTol) << initial;
    ASSERT_TRUE(run.energy_defined);
    EXPECT_LT(run.max_energy_rise, kEnergyRiseTol) << initial;
  }
}

TEST(So3Pd, DiagonalKpConvergesFromLargeErrors) {
  std::mt19937 rng(21);
  const Mat3 Kp = Vec3(30.0, 60.0, 50.0).asDiagonal();
  const Mat3 Kd = Vec3(5.0, 8.0, 8.0).asDiagonal();
  const Mat3 R_WD = RotationFromRollPitchYaw(-0.3, 0.1, -1.0);
  for (const Attitude& start : InitialErrors(R_WD, rng)) {
    const PdRun run = SimulatePd(start, R_WD, Vec3::Zero(), Kp, Kd, 10.0);
    const double initial = AttitudeError(R_WD, start.R_WB).norm();
    EXPECT_LT(run.final_error_rad, kPdSettledTol) << initial;
    EXPECT_LT(run.final_rate_error_radps, kPdSettledTol) << initial;
  }
}

// A desired frame turning at a constant rate about a principal axis (so that the gyroscopic
// term vanishes on the target and D (4.16) needs no feedforward): the rate error must use
// w_D carried into B.
TEST(So3Pd, TracksAConstantRateDesiredFrame) {
  std::mt19937 rng(22);
  const Mat3 Kp = Vec3(30.0, 60.0, 50.0).asDiagonal();
  const Mat3 Kd = Vec3(5.0, 8.0, 8.0).asDiagonal();
  const Mat3 R_WD = RotationFromRollPitchYaw(0.0, 0.0, 0.5);
  const Vec3 w_D(0.0, 0.0, 0.8);
  for (double angle : {0.3, 1.5, 2.5}) {
    const Attitude start{R_WD * Exp(angle * RandomUnit(rng)), Vec3::Zero()};
    const PdRun run = SimulatePd(start, R_WD, w_D, Kp, Kd, 10.0);
    EXPECT_LT(run.final_error_rad, kPdSettledTol) << angle;
    EXPECT_LT(run.final_rate_error_radps, kPdSettledTol) << angle;
  }
}

}  // namespace
}  // namespace alphred

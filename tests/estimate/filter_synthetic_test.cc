// The EKF and the UKF on synthetic data with known truth (synthetic_trajectory.h): the body
// moves in closed form over four feet fixed on the ground, the IMU reads the exact specific
// force and rate plus white noise and constant biases, the legs read the exact body-frame
// feet plus white noise. The filters' noise figures are the generator's.
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "core/so3.h"
#include "estimate/ekf_estimator.h"
#include "estimate/ukf_estimator.h"
#include "model/leg_kinematics.h"
#include "model/robot_model.h"
#include "synthetic_trajectory.h"
#include "tolerances.h"

namespace alphred::estimate {
namespace {

constexpr double kDt = 1.0 / 400.0;   // the estimator rate (D 2.3)
const Vec3 kBiasA(0.04, -0.03, 0.05);
const Vec3 kBiasW(0.003, -0.002, 0.004);

const RobotModel& Params() {
  static const RobotModel p = LoadRobotModel(std::string(ALPHRED_SOURCE_DIR) + "/robots/alphred2");
  return p;
}

// The generator's figures: point feet held still, no ground plane, no unmodelled motion
// beyond the integration error of a rotating body (a few mm/s^2, below the 0.03 noise).
FilterConfig SyntheticConfig(const test::Noise& n) {
  FilterConfig c;
  c.accel_noise_mps2 = n.accel_mps2;
  c.gyro_noise_radps = n.gyro_radps;
  c.accel_motion_noise_mps2 = 0.005;
  c.gyro_motion_noise_radps = 0.0;
  c.accel_bias_walk_mps2 = 1e-6;   // the biases are constant
  c.gyro_bias_walk_radps = 1e-7;
  c.foot_stance_walk_m_per_sqrt_s = 1e-4;   // the feet are fixed
  c.kinematics_noise_m = n.kinematics_m;
  c.foot_rolling = false;
  c.flat_ground = false;
  return c;
}

ErrorCov InitialCovariance() {
  ErrorVec sd;
  sd << Vec3::Constant(0.01), Vec3::Constant(0.05), Vec3::Constant(0.02), Eigen::Matrix<double, 12, 1>::Constant(0.01),
      Vec3::Constant(0.05), Vec3::Constant(0.005);
  return sd.cwiseProduct(sd).asDiagonal();
}

const std::array<double, kNumLimbs> kAllContact = {1.0, 1.0, 1.0, 1.0};

// Runs filter f on the trajectory for duration_s from an initial estimate drawn from
// N(truth, P0); calls check(t, truth, f) after every step.
template <typename Check>
void RunFilter(LegImuFilter& f, const test::Motion& motion, const test::Noise& noise, unsigned seed, double duration_s,
         Check check, double p0_scale = 1.0) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> N(0.0, 1.0);
  const LimbArray3 feet = test::SquareFeet();
  const ErrorCov P0 = p0_scale * InitialCovariance();
  const Eigen::LLT<ErrorCov> llt(P0);
  ErrorVec z;
  for (int j = 0; j < kErrorDim; ++j) z[j] = N(rng);
  test::Sample s = test::Evaluate(motion, 0.0, kBiasA, kBiasW, feet);
  LegReadings legs;
  ImuInput imu;
  test::Read(s, noise, rng, &imu, &legs.s_B_m);
  f.Initialize(0.0, imu, legs, BoxPlus(s.truth, ErrorVec(llt.matrixL() * z)), P0);
  const int steps = static_cast<int>(std::lround(duration_s / kDt));
  for (int k = 1; k <= steps; ++k) {
    const double t = k * kDt;
    s = test::Evaluate(motion, t, kBiasA, kBiasW, feet);
    test::Read(s, noise, rng, &imu, &legs.s_B_m);
    f.Step(t, imu, legs, kAllContact);
    check(t, s.truth, f);
  }
}

double Nees(const NominalState& truth, const LegImuFilter& f) {
  const ErrorVec e = BoxMinus(truth, f.x());
  return e.dot(f.P().llt().solve(e));
}

template <typename Filter>
void ExpectConsistent() {
  // Mean NEES over kNeesRuns runs at checkpoints every 0.5 s from 1 s to 10 s.
  const test::Noise noise;
  constexpr int kCheckpoints = 19;
  std::array<double, kCheckpoints> sum{};
  for (int run = 0; run < test::kNeesRuns; ++run) {
    Filter f(Params(), SyntheticConfig(noise));
    RunFilter(f, test::Motion{}, noise, 100 + run, 10.0, [&](double t, const NominalState& truth, const LegImuFilter& filt) {
      const double c = (t - 1.0) / 0.5;
      const int i = static_cast<int>(std::lround(c));
      if (i >= 0 && i < kCheckpoints && std::abs(c - i) < 1e-6) sum[i] += Nees(truth, filt);
    });
  }
  double mean = 0.0;
  int outside = 0;
  for (double s : sum) {
    const double anees = s / test::kNeesRuns;
    mean += anees / kCheckpoints;
    if (anees < test::kNeesLow || anees > test::kNeesHigh) ++outside;
  }
  std::printf("%s: mean NEES %.2f over %d runs (n = %d), %d of %d checkpoints outside the 95%% band\n",
              Filter(Params(), FilterConfig{}).name(), mean, test::kNeesRuns, kErrorDim, outside, kCheckpoints);
  EXPECT_GE(mean, test::kNeesLow);
  EXPECT_LE(mean, test::kNeesHigh);
  EXPECT_LE(outside, kCheckpoints / 4);
}

TEST(EkfSynthetic, NeesIsConsistent) { ExpectConsistent<EkfEstimator>(); }
TEST(UkfSynthetic, NeesIsConsistent) { ExpectConsistent<UkfEstimator>(); }

template <typename Filter>
void ExpectConvergence() {
  const test::Noise noise;
  Filter f(Params(), SyntheticConfig(noise));
  double max_v_err = 0.0, max_tilt_err = 0.0;
  RunFilter(f, test::Motion{}, noise, 7, 30.0, [&](double t, const NominalState& truth, const LegImuFilter& filt) {
    if (t < 2.0) return;
    max_v_err = std::max(max_v_err, (filt.x().v_W_mps - truth.v_W_mps).norm());
    const Vec3 dth = Log(filt.x().q_WB.toRotationMatrix().transpose() * truth.q_WB.toRotationMatrix());
    max_tilt_err = std::max(max_tilt_err, (truth.q_WB * dth).head<2>().norm());   // about world x, y
  });
  const NominalState& x = f.x();
  const ErrorCov& P = f.P();
  std::printf("%s: bias errors accel %.4f m/s^2, gyro %.6f rad/s; max |v err| %.4f m/s, max tilt err %.5f rad\n",
              f.name(), (x.b_a_B_mps2 - kBiasA).norm(), (x.b_w_B_radps - kBiasW).norm(), max_v_err, max_tilt_err);
  // Biases: from the initial 0.05 / 0.005 std to within 3 sigma of the truth and within a fifth
  // of the bias itself.
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(std::abs(x.b_a_B_mps2[k] - kBiasA[k]), 3 * std::sqrt(P(kBa + k, kBa + k)));
    EXPECT_LT(std::abs(x.b_w_B_radps[k] - kBiasW[k]), 3 * std::sqrt(P(kBw + k, kBw + k)));
  }
  EXPECT_LT((x.b_a_B_mps2 - kBiasA).norm(), 0.2 * kBiasA.norm());
  EXPECT_LT((x.b_w_B_radps - kBiasW).norm(), 0.2 * kBiasW.norm());
  // Observable states stay near the truth (bounds well above the 3 sigma the filter reports).
  EXPECT_LT(max_v_err, 0.02);
  EXPECT_LT(max_tilt_err, 0.005);
}

TEST(EkfSynthetic, BiasesConvergeAndErrorsStayBounded) { ExpectConvergence<EkfEstimator>(); }
TEST(UkfSynthetic, BiasesConvergeAndErrorsStayBounded) { ExpectConvergence<UkfEstimator>(); }

TEST(UkfSynthetic, AgreesWithTheEkfOnANearLinearCase) {
  // Small attitude motion and a small initial covariance (std a tenth of the other tests'): the
  // models are nearly linear over the spread of the sigma points, where the UKF reduces to the
  // EKF.
  test::Motion m;
  m.att_amp_rad = Vec3(0.01, 0.01, 0.01);
  test::Noise noise;
  EkfEstimator ekf(Params(), SyntheticConfig(noise));
  UkfEstimator ukf(Params(), SyntheticConfig(noise));
  double worst_sigma_fraction = 0.0, worst_cov = 0.0;
  auto compare = [&](double, const NominalState&, const LegImuFilter&) {};
  RunFilter(ekf, m, noise, 11, 2.0, compare, 0.01);
  RunFilter(ukf, m, noise, 11, 2.0, compare, 0.01);   // the same seed: the same initial draw and readings
  const ErrorVec d = BoxMinus(ukf.x(), ekf.x());
  for (int j = 0; j < kErrorDim; ++j) {
    worst_sigma_fraction = std::max(worst_sigma_fraction, std::abs(d[j]) / std::sqrt(ekf.P()(j, j)));
    worst_cov = std::max(worst_cov, std::abs(ukf.P()(j, j) / ekf.P()(j, j) - 1.0));
  }
  std::printf("UKF - EKF: worst state difference %.3f sigma, worst variance ratio - 1 %.4f\n", worst_sigma_fraction, worst_cov);
  EXPECT_LT(worst_sigma_fraction, test::kUkfEkfSigmaFraction);
  EXPECT_LT(worst_cov, test::kUkfEkfCovRelTol);
}

// Standing still, tilted, with known biases: the StateEstimator path (encoders through the
// robot's inverse kinematics, then its forward kinematics in the filter).
hal::SensorFrame StandingFrame(const LegKinematics& kin, const NominalState& truth, double t, std::mt19937& rng) {
  std::normal_distribution<double> N(0.0, 1.0);
  hal::SensorFrame s;
  s.t_s = t;
  const test::Noise n;
  for (int k = 0; k < 3; ++k) {
    s.imu.accel_B_mps2[k] = (truth.q_WB.conjugate() * Vec3(0, 0, kGravity))[k] + truth.b_a_B_mps2[k] + n.accel_mps2 * N(rng);
    s.imu.gyro_B_radps[k] = truth.b_w_B_radps[k] + n.gyro_radps * N(rng);
  }
  for (int i = 0; i < kNumLimbs; ++i) {
    Vec3 q;
    EXPECT_EQ(kin.InverseKinematics(i, FootMeasurement(truth, i), &q), IkStatus::kOk);
    s.q_rad.segment<3>(3 * i) = q;
    s.contact[i] = true;
  }
  return s;
}

TEST(EkfStanding, InitialisesFromTheAccelerometerAndTheFeet) {
  const RobotModel& p = Params();
  const LegKinematics& kin = p.kinematics();
  NominalState truth;
  truth.q_WB = Quat(RotationFromRollPitchYaw(0.05, -0.03, 0.0));
  truth.r_W_m = Vec3(0, 0, 0.40);
  const ModePose& pose = p.mode_pose(ModePoseId::kDynamic);
  for (int i = 0; i < kNumLimbs; ++i) {
    truth.p_WF_m[i] = truth.r_W_m + Vec3(RotationFromRollPitchYaw(0, 0, 0) * pose.foot_pos_B_m[i]);
    truth.p_WF_m[i].z() = p.foot_radius_m;   // on the plane z = 0
  }
  truth.b_a_B_mps2 = kBiasA;
  truth.b_w_B_radps = kBiasW;
  FilterConfig c = MakeFilterConfig(hal::SensorConfig{});
  EkfEstimator f(p, c);
  std::mt19937 rng(3);
  EstimatorInput in;
  in.contact_probability = kAllContact;
  hal::SensorFrame frame = StandingFrame(kin, truth, 0.0, rng);
  in.sensors = &frame;
  f.Update(in);
  ASSERT_TRUE(f.state().valid);
  // Roll and pitch from gravity: off by the accelerometer's bias and noise over g.
  const Vec3 rpy = RollPitchYaw(f.state().q_WB.toRotationMatrix());
  const double tilt_tol = 3.0 * std::hypot(kBiasA.norm(), c.accel_noise_mps2) / kGravity;
  EXPECT_NEAR(rpy.x(), 0.05, tilt_tol);
  EXPECT_NEAR(rpy.y(), -0.03, tilt_tol);
  EXPECT_NEAR(rpy.z(), 0.0, 1e-15);
  // Height from the feet on z = 0: off by the tilt error times the feet's lever arm.
  EXPECT_NEAR(f.state().p_WB_m.z(), 0.40, 0.5 * tilt_tol);
  EXPECT_EQ(f.state().p_WB_m.head<2>(), Vec2::Zero());
  // Two seconds of standing: the filter stays near the truth and w_B is the gyro minus its
  // estimated bias.
  for (int k = 1; k <= 800; ++k) {
    frame = StandingFrame(kin, truth, k * kDt, rng);
    f.Update(in);
  }
  EXPECT_LT(f.state().v_WB_mps.norm(), 0.01);
  EXPECT_LT((f.state().p_WB_m - truth.r_W_m).norm(), 0.01);
  EXPECT_LT((f.state().w_B_radps - (frame.imu.gyro_B_radps - f.x().b_w_B_radps)).norm(), 1e-15);
  EXPECT_LT(f.state().w_B_radps.norm(), 0.015);   // the 0.005 rad/s bias is removed
}

TEST(EkfStanding, SkipsANonFiniteReading) {
  const RobotModel& p = Params();
  const LegKinematics& kin = p.kinematics();
  NominalState truth;
  truth.r_W_m = Vec3(0, 0, 0.40);
  const ModePose& pose = p.mode_pose(ModePoseId::kDynamic);
  for (int i = 0; i < kNumLimbs; ++i) truth.p_WF_m[i] = truth.r_W_m + pose.foot_pos_B_m[i];
  EkfEstimator f(p, MakeFilterConfig(hal::SensorConfig{}));
  std::mt19937 rng(4);
  EstimatorInput in;
  in.contact_probability = kAllContact;
  hal::SensorFrame frame = StandingFrame(kin, truth, 0.0, rng);
  in.sensors = &frame;
  f.Update(in);
  frame = StandingFrame(kin, truth, kDt, rng);
  f.Update(in);
  const ErrorCov P = f.P();
  const Vec3 r = f.x().r_W_m;
  frame = StandingFrame(kin, truth, 2 * kDt, rng);
  frame.imu.accel_B_mps2.x() = std::numeric_limits<double>::quiet_NaN();
  f.Update(in);
  EXPECT_EQ(f.x().r_W_m, r);
  EXPECT_EQ(f.P(), P);
  frame = StandingFrame(kin, truth, 3 * kDt, rng);
  f.Update(in);   // and it carries on over the gap
  EXPECT_TRUE(f.P().allFinite());
  EXPECT_LT((f.x().r_W_m - truth.r_W_m).norm(), 0.01);
}

// The slip gate (FilterConfig::slip_gate_sigma). The body moves (synthetic_trajectory.h)
// over four feet with a yaw known only to 0.1 rad (as after a minute of unobserved heading:
// mode_tour's biped entry); from 1.0 to 1.1 s foot 0 slides 5 cm tangentially (0.5 m/s, about
// the body's z axis) while reported in contact, then holds again. The truth's yaw is the
// reference: gated, the slide is not read as a body turn (the yaw error moves by less than
// 2 mrad; measured 1.2); with the gate off it moves the yaw by more than 5 mrad (measured 8.7;
// in mode_tour, with a minute of heading error and the biped's feet, +0.16 rad at 64.45 s).
template <typename Filter>
double YawErrorChangeOverASlide(double slip_gate_sigma) {
  test::Noise noise;
  test::Motion m;
  m.att_amp_rad = Vec3(0.05, 0.04, 0.05);
  FilterConfig c = SyntheticConfig(noise);
  c.foot_stance_walk_m_per_sqrt_s = FilterConfig{}.foot_stance_walk_m_per_sqrt_s;   // the robot's figure
  c.slip_gate_sigma = slip_gate_sigma;
  c.feet_yaw_rate_update = false;   // the gate alone (the feet's yaw-rate update also holds the yaw: 2.3 mrad ungated)
  Filter f(Params(), c);
  std::mt19937 rng(23);
  const LimbArray3 feet = test::SquareFeet();
  LimbArray3 feet_now = feet;
  const Vec3 slide_dir = Vec3(-feet[0].y(), feet[0].x(), 0.0).normalized();   // about z
  test::Sample s = test::Evaluate(m, 0.0, kBiasA, kBiasW, feet);
  ImuInput imu;
  LegReadings legs;
  test::Read(s, noise, rng, &imu, &legs.s_B_m);
  ErrorCov P0 = InitialCovariance();
  P0(kTh + 2, kTh + 2) = 0.1 * 0.1;
  f.Initialize(0.0, imu, legs, s.truth, P0);
  auto yaw_error = [&] {
    const Mat3 dR = s.truth.q_WB.toRotationMatrix().transpose() * f.x().q_WB.toRotationMatrix();
    return Log(dR).z();
  };
  double before = 0.0;
  for (int k = 1; k <= 600; ++k) {   // 1.5 s
    const double t = k * kDt;
    if (t > 1.0) feet_now[0] = feet[0] + std::min(t - 1.0, 0.1) * 0.5 * slide_dir;
    s = test::Evaluate(m, t, kBiasA, kBiasW, feet_now);
    test::Read(s, noise, rng, &imu, &legs.s_B_m);
    // The encoders' rates, exact: s_dot = R^T (p_dot - v) - w_B x s.
    const Mat3 R = s.truth.q_WB.toRotationMatrix();
    for (int i = 0; i < kNumLimbs; ++i) {
      const Vec3 p_dot = i == 0 && t > 1.0 && t <= 1.1 ? Vec3(0.5 * slide_dir) : Vec3::Zero();
      const Vec3 s_B = R.transpose() * (s.truth.p_WF_m[i] - s.truth.r_W_m);
      legs.s_dot_B_mps[i] = R.transpose() * (p_dot - s.truth.v_W_mps) - s.w_B_radps.cross(s_B);
    }
    legs.has_rates = true;
    f.Step(t, imu, legs, kAllContact);
    if (k == 400) before = yaw_error();
  }
  return yaw_error() - before;
}

template <typename Filter>
void ExpectTheSlipGateKeepsASlideOffTheYaw() {
  const double gated = YawErrorChangeOverASlide<Filter>(3.0);   // the figure docs/estimation.md measured
  const double open = YawErrorChangeOverASlide<Filter>(0.0);
  std::printf("yaw error change over a 5 cm slide of one foot: %.5f rad gated, %.5f rad ungated\n", gated, open);
  EXPECT_LT(std::abs(gated), 0.002);
  EXPECT_GT(std::abs(open), 0.005);
}

TEST(EkfSlip, TheGateKeepsASlidingFootOffTheYaw) { ExpectTheSlipGateKeepsASlideOffTheYaw<EkfEstimator>(); }
TEST(UkfSlip, TheGateKeepsASlidingFootOffTheYaw) { ExpectTheSlipGateKeepsASlideOffTheYaw<UkfEstimator>(); }

TEST(EkfContacts, SwingFootFloatsAndTouchdownReseeds) {
  // Foot 0 lifts at 1 s (contact 0) and its reading then moves 10 cm away and up, lands at a
  // new place at 2 s. While it is in the air it must not pull the body; after touchdown the
  // filter holds the new foothold.
  test::Noise noise;
  test::Motion m;
  EkfEstimator f(Params(), SyntheticConfig(noise));
  std::mt19937 rng(5);
  const LimbArray3 feet = test::SquareFeet();
  LimbArray3 feet_now = feet;
  const Vec3 new_foothold = feet[0] + Vec3(0.10, 0.05, 0.0);
  test::Sample s = test::Evaluate(m, 0.0, kBiasA, kBiasW, feet);
  ImuInput imu;
  LegReadings legs;
  test::Read(s, noise, rng, &imu, &legs.s_B_m);
  ErrorCov P0 = InitialCovariance();
  f.Initialize(0.0, imu, legs, s.truth, P0);
  double max_v_err = 0.0;
  for (int k = 1; k <= 1200; ++k) {
    const double t = k * kDt;
    std::array<double, kNumLimbs> contact = kAllContact;
    if (t >= 1.0 && t < 2.0) {
      contact[0] = 0.0;
      feet_now[0] = feet[0] + (t - 1.0) * Vec3(0.10, 0.05, 0.0) + Vec3(0, 0, 0.08 * std::sin(3.14159 * (t - 1.0)));
    } else if (t >= 2.0) {
      feet_now[0] = new_foothold;
    }
    s = test::Evaluate(m, t, kBiasA, kBiasW, feet_now);
    test::Read(s, noise, rng, &imu, &legs.s_B_m);
    f.Step(t, imu, legs, contact);
    if (t > 0.5) max_v_err = std::max(max_v_err, (f.x().v_W_mps - s.truth.v_W_mps).norm());
    if (t >= 1.0 && t < 2.0) {
      EXPECT_FALSE(f.in_contact(0));
    }
  }
  EXPECT_LT(max_v_err, 0.02);
  EXPECT_LT((f.x().p_WF_m[0] - new_foothold).norm(), 0.01);
  EXPECT_LT((f.x().r_W_m - s.truth.r_W_m).norm(), 0.01);
}

}  // namespace
}  // namespace alphred::estimate

namespace alphred::estimate {
namespace {

// The body 0.40 m up at yaw 0 with its feet where omni's pose puts them, biases zero.
NominalState OmniAtRest(const RobotModel& p) {
  NominalState truth;
  truth.r_W_m = Vec3(0, 0, 0.40);
  const ModePose& pose = p.mode_pose(ModePoseId::kOmni);
  for (int i = 0; i < kNumLimbs; ++i) truth.p_WF_m[i] = truth.r_W_m + pose.foot_pos_B_m[i];
  return truth;
}

// ReanchorHeight moves the estimate along the one direction leg kinematics cannot see, the
// body and every foot by the same dz: the mean of the feet in contact lands on the height
// asked for, x-y, attitude, velocity, the feet relative to the body and the covariance stay.
template <typename Filter>
void ExpectReanchorShiftsAlongZOnly() {
  const RobotModel& p = Params();
  const LegKinematics& kin = p.kinematics();
  NominalState truth = OmniAtRest(p);
  Filter f(p, MakeFilterConfig(hal::SensorConfig{}));
  std::mt19937 rng(6);
  EstimatorInput in;
  in.contact_probability = kAllContact;
  hal::SensorFrame frame;
  for (int k = 0; k < 20; ++k) {
    frame = StandingFrame(kin, truth, k * kDt, rng);
    in.sensors = &frame;
    f.Update(in);
  }
  const NominalState before = f.x();
  const ErrorCov P = f.P();
  EXPECT_FALSE(f.ReanchorHeight(std::numeric_limits<double>::quiet_NaN()));
  constexpr double kFeetZ = -0.0712;   // where the caller knows the feet stand
  ASSERT_TRUE(f.ReanchorHeight(kFeetZ));
  const NominalState& after = f.x();
  double mean_z = 0.0, before_mean_z = 0.0;
  for (int i = 0; i < kNumLimbs; ++i) {
    mean_z += after.p_WF_m[i].z() / kNumLimbs;
    before_mean_z += before.p_WF_m[i].z() / kNumLimbs;
  }
  EXPECT_NEAR(mean_z, kFeetZ, 1e-12);
  const double dz = kFeetZ - before_mean_z;
  EXPECT_NEAR(after.r_W_m.z() - before.r_W_m.z(), dz, 1e-12);
  EXPECT_EQ(after.r_W_m.head<2>(), before.r_W_m.head<2>());
  for (int i = 0; i < kNumLimbs; ++i) {
    EXPECT_LT(((after.p_WF_m[i] - after.r_W_m) - (before.p_WF_m[i] - before.r_W_m)).norm(), 1e-12) << "foot " << i;
  }
  EXPECT_EQ(after.v_W_mps, before.v_W_mps);
  EXPECT_TRUE(after.q_WB.coeffs() == before.q_WB.coeffs());
  EXPECT_EQ(f.P(), P);
  EXPECT_NEAR(f.state().p_WB_m.z(), after.r_W_m.z(), 1e-15);   // the output too, before the next tick
}

TEST(EkfReanchor, HeightMovesBodyAndFeetTogether) { ExpectReanchorShiftsAlongZOnly<EkfEstimator>(); }
TEST(UkfReanchor, HeightMovesBodyAndFeetTogether) { ExpectReanchorShiftsAlongZOnly<UkfEstimator>(); }

}  // namespace
}  // namespace alphred::estimate

namespace alphred::estimate {
namespace {

// The still tests' truth (at rest, the IMU biases kBiasA / kBiasW) and filter (the default
// figures, the gyro bias constant: no walk, so the closed forms hold).
NominalState BiasedAtRest(const RobotModel& p) {
  NominalState truth = OmniAtRest(p);
  truth.b_a_B_mps2 = kBiasA;
  truth.b_w_B_radps = kBiasW;
  return truth;
}

FilterConfig ConstantBiasConfig() {
  FilterConfig c = MakeFilterConfig(hal::SensorConfig{});
  c.gyro_bias_walk_radps = 0.0;
  return c;
}

// Lying still with no foot anchoring the filter (the belly pose on the casters): the yaw-rate
// bias is invisible to the accelerometer and the legs, and the yaw drifts by the bias times the
// time. EstimatorInput::body_still measures it (LegImuFilter::StillUpdate, h = b_w.z): against
// the closed form of a constant measured N times with variance var, its variance is
// 1 / (1 / P0 + N / var) (the bias constant: no walk), the estimate within 4 sigma of the
// truth, and the yaw stays within a tenth of the drift without it.
template <typename Filter>
void ExpectStillUpdateMeasuresTheYawRateBias() {
  const RobotModel& p = Params();
  const LegKinematics& kin = p.kinematics();
  const NominalState truth = BiasedAtRest(p);
  const FilterConfig c = ConstantBiasConfig();
  Filter still(p, c), plain(p, c);
  std::mt19937 rng(7);
  EstimatorInput in;
  in.contact_probability = {0.0, 0.0, 0.0, 0.0};
  hal::SensorFrame frame;
  in.sensors = &frame;
  constexpr int kSteps = 4000;   // 10 s at 400 Hz
  for (int k = 0; k <= kSteps; ++k) {
    frame = StandingFrame(kin, truth, k * kDt, rng);
    in.body_still = false;
    plain.Update(in);
    in.body_still = true;
    still.Update(in);
  }
  const int j = kBw + 2;
  const double var = c.gyro_noise_radps * c.gyro_noise_radps + c.still_yaw_rate_radps * c.still_yaw_rate_radps;
  const double p0 = c.gyro_bias_init_radps * c.gyro_bias_init_radps;
  const double p_closed = 1.0 / (1.0 / p0 + kSteps / var);   // the first Update initialises
  EXPECT_NEAR(still.P()(j, j) / p_closed, 1.0, 1e-6);
  EXPECT_NEAR(plain.P()(j, j) / p0, 1.0, 1e-6);
  EXPECT_NEAR(still.x().b_w_B_radps.z(), kBiasW.z(), 4.0 * std::sqrt(p_closed));
  const double t = kSteps * kDt;
  const double yaw_plain = YawOf(plain.state().q_WB.toRotationMatrix());
  const double yaw_still = YawOf(still.state().q_WB.toRotationMatrix());
  EXPECT_NEAR(yaw_plain, kBiasW.z() * t, 0.05 * kBiasW.z() * t);   // the drift: the bias times the time
  EXPECT_LT(std::abs(yaw_still), 0.1 * kBiasW.z() * t);
  std::printf("still update: yaw after %.0f s %.5f rad (without: %.5f), yaw-rate bias %.6f rad/s (truth %.6f)\n", t,
              yaw_still, yaw_plain, still.x().b_w_B_radps.z(), kBiasW.z());
}

TEST(EkfStill, TheZeroRateUpdateMeasuresTheYawRateBias) { ExpectStillUpdateMeasuresTheYawRateBias<EkfEstimator>(); }
TEST(UkfStill, TheZeroRateUpdateMeasuresTheYawRateBias) { ExpectStillUpdateMeasuresTheYawRateBias<UkfEstimator>(); }

// A real turn while the behaviour says "still" (mode_tour's settling after the sit: the body
// turns at up to 0.067 rad/s under the caster mode's stop speed): 4 s still (the bias learned),
// 1 s at 0.06 rad/s, 4 s still, body_still throughout, no foot. The gate (FilterConfig::
// still_gate_sigma) leaves the turn to the gyro: the yaw ends at the turn's integral, 0.06 rad,
// within 10 %, and the bias within 4 sigma of the truth; with the gate open the update takes the
// turn into the bias and the yaw misses more than half of it (what the gate fixes).
template <typename Filter>
void ExpectStillUpdateGatesARealTurn() {
  const RobotModel& p = Params();
  const LegKinematics& kin = p.kinematics();
  const NominalState truth = BiasedAtRest(p);
  const FilterConfig c = ConstantBiasConfig();
  FilterConfig open = c;
  open.still_gate_sigma = std::numeric_limits<double>::infinity();
  Filter gated(p, c), ungated(p, open);
  std::mt19937 rng(11);
  EstimatorInput in;
  in.contact_probability = {0.0, 0.0, 0.0, 0.0};
  in.body_still = true;
  hal::SensorFrame frame;
  in.sensors = &frame;
  constexpr int kSteps = 3600;   // 9 s at 400 Hz
  constexpr double kTurnRadps = 0.06;
  for (int k = 0; k <= kSteps; ++k) {
    const double t = k * kDt;
    frame = StandingFrame(kin, truth, t, rng);
    if (t >= 4.0 && t < 5.0) frame.imu.gyro_B_radps.z() += kTurnRadps;   // level: gravity in B unchanged
    gated.Update(in);
    ungated.Update(in);
  }
  const double turn = kTurnRadps * 1.0;
  const double yaw_gated = YawOf(gated.state().q_WB.toRotationMatrix());
  const double yaw_open = YawOf(ungated.state().q_WB.toRotationMatrix());
  const int j = kBw + 2;
  EXPECT_NEAR(yaw_gated, turn, 0.1 * turn);
  EXPECT_NEAR(gated.x().b_w_B_radps.z(), kBiasW.z(), 4.0 * std::sqrt(gated.P()(j, j)));
  EXPECT_LT(std::abs(yaw_open), 0.5 * turn);
  std::printf("still update over a %.3f rad turn: yaw %.5f rad gated, %.5f rad ungated\n", turn, yaw_gated, yaw_open);
}

TEST(EkfStill, TheGateLeavesARealTurnToTheGyro) { ExpectStillUpdateGatesARealTurn<EkfEstimator>(); }
TEST(UkfStill, TheGateLeavesARealTurnToTheGyro) { ExpectStillUpdateGatesARealTurn<UkfEstimator>(); }

// Parked on the casters (EstimatorInput::body_parked, LegImuFilter::ParkedUpdate, h = v_W): one
// cycle's update from the same prediction. Two filters see the same readings; the parked one
// takes the zero-velocity measurement with variance var on each axis in turn: against three
// sequential scalar Kalman updates of the unparked filter's velocity block and velocity,
// computed here. Then 10 s parked with no foot down: the velocity stays within 3 sigma of zero and its
// variance under var.
template <typename Filter>
void ExpectParkedUpdateMeasuresZeroVelocity() {
  const RobotModel& p = Params();
  const LegKinematics& kin = p.kinematics();
  const NominalState truth = BiasedAtRest(p);
  const FilterConfig c = ConstantBiasConfig();
  Filter parked(p, c), plain(p, c);
  std::mt19937 rng(5);
  EstimatorInput in;
  in.contact_probability = {0.0, 0.0, 0.0, 0.0};
  hal::SensorFrame frame;
  in.sensors = &frame;
  frame = StandingFrame(kin, truth, 0.0, rng);   // the first Update initialises: no measurement
  plain.Update(in);
  parked.Update(in);
  frame = StandingFrame(kin, truth, kDt, rng);
  plain.Update(in);
  in.body_parked = true;
  parked.Update(in);
  const double var = c.parked_velocity_mps * c.parked_velocity_mps;
  // The reference: three sequential scalar updates on the velocity block alone (the other states
  // do not enter the velocity block's update), from the unparked filter's prediction.
  Eigen::Matrix3d M = plain.P().template block<3, 3>(kV, kV);
  Vec3 v = plain.x().v_W_mps;
  for (int a = 0; a < 3; ++a) {
    const double s_a = M(a, a) + var;
    const Vec3 m_a = M.col(a);
    v -= m_a * (v[a] / s_a);
    M -= m_a * m_a.transpose() / s_a;
  }
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(parked.P()(kV + a, kV + a) / M(a, a), 1.0, 1e-6) << "axis " << a;
    EXPECT_NEAR(parked.x().v_W_mps[a], v[a], 1e-9) << "axis " << a;
    EXPECT_LT(M(a, a), var);   // the measurement bounds it
  }
  for (int k = 2; k <= 4000; ++k) {
    frame = StandingFrame(kin, truth, k * kDt, rng);
    parked.Update(in);
  }
  for (int a = 0; a < 3; ++a) {
    const double P = parked.P()(kV + a, kV + a);
    EXPECT_LT(P, var) << "axis " << a;
    EXPECT_LT(std::abs(parked.x().v_W_mps[a]), 3.0 * std::sqrt(P)) << "axis " << a;
  }
  std::printf("parked update: velocity after 10 s (%.5f, %.5f, %.5f) m/s, std %.5f m/s\n", parked.x().v_W_mps[0],
              parked.x().v_W_mps[1], parked.x().v_W_mps[2], std::sqrt(parked.P()(kV, kV)));
}

TEST(EkfParked, TheZeroVelocityUpdateIsTheScalarClosedForm) { ExpectParkedUpdateMeasuresZeroVelocity<EkfEstimator>(); }
TEST(UkfParked, TheZeroVelocityUpdateIsTheScalarClosedForm) { ExpectParkedUpdateMeasuresZeroVelocity<UkfEstimator>(); }

// Held feet read the turn (FilterConfig::feet_yaw_rate_update, LegImuFilter::FeetYawRateUpdate):
// standing on four still feet (the omni pose, the readings' rates zero) with a constant
// yaw-rate bias of 0.004 rad/s, 30 s at 400 Hz, the robot's figures (stance walk 0.01 m/sqrt(s)).
// The reference is the truth's bias and yaw, and the closed form of a constant measured N times
// with variance var, 1 / (1/P0 + N/var): the feet's positions add a little information of
// their own, so the bias's variance lies at or under it (and above half of it: they alone let
// the bias pass for ~200 s, docs/estimation.md). Without the update the yaw takes over half the
// bias times the time; with it, under a twentieth.
template <typename Filter>
void ExpectHeldFeetMeasureTheYawRateBias() {
  const RobotModel& p = Params();
  const LegKinematics& kin = p.kinematics();
  const NominalState truth = BiasedAtRest(p);
  const FilterConfig c = ConstantBiasConfig();
  FilterConfig off = c;
  off.feet_yaw_rate_update = false;
  Filter feet(p, c), plain(p, off);
  std::mt19937 rng(13);
  EstimatorInput in;
  in.contact_probability = kAllContact;
  hal::SensorFrame frame;
  in.sensors = &frame;
  constexpr int kSteps = 12000;   // 30 s at 400 Hz
  for (int k = 0; k <= kSteps; ++k) {
    frame = StandingFrame(kin, truth, k * kDt, rng);
    plain.Update(in);
    feet.Update(in);
  }
  const int j = kBw + 2;
  const double var = c.gyro_noise_radps * c.gyro_noise_radps + c.feet_yaw_rate_noise_radps * c.feet_yaw_rate_noise_radps;
  const double p0 = c.gyro_bias_init_radps * c.gyro_bias_init_radps;
  const double p_closed = 1.0 / (1.0 / p0 + kSteps / var);   // the first Update initialises
  EXPECT_LE(feet.P()(j, j), p_closed * (1.0 + 1e-3));
  EXPECT_GE(feet.P()(j, j), 0.5 * p_closed);
  EXPECT_NEAR(feet.x().b_w_B_radps.z(), kBiasW.z(), 4.0 * std::sqrt(p_closed));
  const double t = kSteps * kDt;
  const double yaw_plain = YawOf(plain.state().q_WB.toRotationMatrix());
  const double yaw_feet = YawOf(feet.state().q_WB.toRotationMatrix());
  EXPECT_GT(std::abs(yaw_plain), 0.5 * kBiasW.z() * t);
  EXPECT_LT(std::abs(yaw_feet), 0.05 * kBiasW.z() * t);
  std::printf("held feet read the turn: yaw after %.0f s %.5f rad (without: %.5f), yaw-rate bias %.6f rad/s "
              "(truth %.6f), std %.6f (closed form %.6f)\n",
              t, yaw_feet, yaw_plain, feet.x().b_w_B_radps.z(), kBiasW.z(), std::sqrt(feet.P()(j, j)),
              std::sqrt(p_closed));
}

TEST(EkfStill, HeldFeetMeasureTheYawRateBias) { ExpectHeldFeetMeasureTheYawRateBias<EkfEstimator>(); }
TEST(UkfStill, HeldFeetMeasureTheYawRateBias) { ExpectHeldFeetMeasureTheYawRateBias<UkfEstimator>(); }

// A foot that slides slowly while held (mode_tour's foot 3 at 91.3 s: 0.07-0.1 m/s, under the
// slip gate): its reading moves 0.07 m/s across the widest pair (foot 0 against foot 2), so the
// pair reads a turn of ~0.09 rad/s the gyro does not see. The update's gate
// (feet_yaw_rate_gate_sigma) leaves it out: the bias stays within 4 sigma of the truth; with the
// gate open it takes the slide as bias, over 0.02 rad/s off (what the gate is for).
template <typename Filter>
double BiasErrorUnderASlowSlide(double gate_sigma) {
  const RobotModel& p = Params();
  const LegKinematics& kin = p.kinematics();
  NominalState truth = BiasedAtRest(p);
  truth.p_WF_m[0] += 0.02 * Vec3(1.0, 1.0, 0.0).normalized();   // 0-2 the widest pair (the omni pose is square)
  FilterConfig c = ConstantBiasConfig();
  c.feet_yaw_rate_gate_sigma = gate_sigma;
  Filter f(p, c);
  std::mt19937 rng(17);
  EstimatorInput in;
  in.contact_probability = kAllContact;
  hal::SensorFrame frame;
  in.sensors = &frame;
  const Vec3 d_W = truth.p_WF_m[2] - truth.p_WF_m[0];
  const Vec3 across_W = Vec3(-d_W.y(), d_W.x(), 0.0).normalized();
  for (int k = 0; k <= 4000; ++k) {   // 10 s: 5 s held, 5 s foot 0 reading a 0.07 m/s slide
    frame = StandingFrame(kin, truth, k * kDt, rng);
    if (k * kDt > 5.0) {
      const Vec3 q = frame.q_rad.segment<3>(0);
      frame.qd_radps.segment<3>(0) = kin.Jacobian(0, q).inverse() * (truth.q_WB.conjugate() * (0.07 * across_W));
    }
    f.Update(in);
    if (k == 2000) {
      EXPECT_NEAR(f.x().b_w_B_radps.z(), kBiasW.z(), 4.0 * std::sqrt(f.P()(kBw + 2, kBw + 2)));
    }
  }
  return f.x().b_w_B_radps.z() - kBiasW.z();
}

template <typename Filter>
void ExpectTheFeetUpdateGatesASlowSlide() {
  const FilterConfig c = ConstantBiasConfig();
  const double gated = BiasErrorUnderASlowSlide<Filter>(c.feet_yaw_rate_gate_sigma);
  const double open = BiasErrorUnderASlowSlide<Filter>(std::numeric_limits<double>::infinity());
  std::printf("held feet under a 0.07 m/s slide: yaw-rate bias error %.6f rad/s gated, %.6f ungated\n", gated, open);
  EXPECT_LT(std::abs(gated), 0.001);
  EXPECT_GT(std::abs(open), 0.02);
}

TEST(EkfStill, TheFeetUpdateGatesASlowSlide) { ExpectTheFeetUpdateGatesASlowSlide<EkfEstimator>(); }
TEST(UkfStill, TheFeetUpdateGatesASlowSlide) { ExpectTheFeetUpdateGatesASlowSlide<UkfEstimator>(); }

}  // namespace
}  // namespace alphred::estimate

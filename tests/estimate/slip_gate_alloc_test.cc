// The slip gate (LegImuFilter::GateSlippingFeet) in the estimator's tick allocates nothing
// (STYLE 11): EKF and UKF steps over a body moving on four feet, one of them sliding while
// flagged in contact, gate on; and the held feet's yaw-rate update (LegImuFilter::
// FeetYawRateUpdate) over a body standing on four still feet. Its own binary: tests/testing/allocation_counter.h replaces the
// allocator.
#include <random>

#include <gtest/gtest.h>

#include "../testing/allocation_counter.h"
#include "estimate/ekf_estimator.h"
#include "estimate/ukf_estimator.h"
#include "model/robot_model.h"
#include "synthetic_trajectory.h"

namespace alphred::estimate {
namespace {

template <typename Filter>
long AllocationsOverASlide() {
  static const RobotModel p = LoadRobotModel(std::string(ALPHRED_SOURCE_DIR) + "/robots/alphred2");
  FilterConfig c;
  c.slip_gate_sigma = 3.0;
  c.flat_ground = false;
  Filter f(p, c);
  const test::Motion m;
  const test::Noise noise;
  std::mt19937 rng(3);
  const LimbArray3 feet = test::SquareFeet();
  LimbArray3 feet_now = feet;
  const Vec3 b_a = Vec3::Zero(), b_w = Vec3::Zero();
  test::Sample s = test::Evaluate(m, 0.0, b_a, b_w, feet);
  ImuInput imu;
  LegReadings legs;
  test::Read(s, noise, rng, &imu, &legs.s_B_m);
  ErrorCov P0 = ErrorCov::Identity() * 1e-4;
  f.Initialize(0.0, imu, legs, s.truth, P0);
  const std::array<double, kNumLimbs> contact = {1.0, 1.0, 1.0, 1.0};
  const Vec3 slide_W(0.5, 0.0, 0.0);
  long allocations = 0;
  for (int k = 1; k <= 200; ++k) {
    const double t = k / 400.0;
    const bool sliding = t > 0.2 && t <= 0.3;
    if (sliding) feet_now[0] += slide_W / 400.0;
    s = test::Evaluate(m, t, b_a, b_w, feet_now);
    test::Read(s, noise, rng, &imu, &legs.s_B_m);
    const Mat3 R = s.truth.q_WB.toRotationMatrix();
    for (int i = 0; i < kNumLimbs; ++i) {
      const Vec3 p_dot = i == 0 && sliding ? slide_W : Vec3::Zero();
      const Vec3 s_B = R.transpose() * (s.truth.p_WF_m[i] - s.truth.r_W_m);
      legs.s_dot_B_mps[i] = R.transpose() * (p_dot - s.truth.v_W_mps) - s.w_B_radps.cross(s_B);
    }
    legs.has_rates = true;
    alphred::testing::AllocationWindow window;
    f.Step(t, imu, legs, contact);
    allocations += window.count();
  }
  return allocations;
}

TEST(SlipGateAlloc, EkfStepWithTheGateAllocatesNothing) { EXPECT_EQ(AllocationsOverASlide<EkfEstimator>(), 0); }
TEST(SlipGateAlloc, UkfStepWithTheGateAllocatesNothing) { EXPECT_EQ(AllocationsOverASlide<UkfEstimator>(), 0); }

// Standing on four still feet (the readings' rates zero): the held feet's yaw-rate update runs
// every tick.
template <typename Filter>
long AllocationsStandingOnHeldFeet() {
  static const RobotModel p = LoadRobotModel(std::string(ALPHRED_SOURCE_DIR) + "/robots/alphred2");
  FilterConfig c;
  c.flat_ground = false;
  FilterConfig off = c;
  off.feet_yaw_rate_update = false;
  Filter f(p, c), plain(p, off);
  const test::Motion still{Vec3(0.0, 0.0, 0.40), Vec3::Zero(), Vec3::Constant(1.0), Vec3::Zero(), Vec3::Constant(1.0)};
  const test::Noise noise;
  std::mt19937 rng(5);
  const LimbArray3 feet = test::SquareFeet();
  const Vec3 b_w(0.0, 0.0, 0.004);
  test::Sample s = test::Evaluate(still, 0.0, Vec3::Zero(), b_w, feet);
  ImuInput imu;
  LegReadings legs;
  test::Read(s, noise, rng, &imu, &legs.s_B_m);
  legs.has_rates = true;   // s_dot zero: the feet still in the body
  f.Initialize(0.0, imu, legs, s.truth, ErrorCov::Identity() * 1e-4);
  plain.Initialize(0.0, imu, legs, s.truth, ErrorCov::Identity() * 1e-4);
  const std::array<double, kNumLimbs> contact = {1.0, 1.0, 1.0, 1.0};
  long allocations = 0;
  for (int k = 1; k <= 200; ++k) {
    test::Read(s, noise, rng, &imu, &legs.s_B_m);
    plain.Step(k / 400.0, imu, legs, contact);
    alphred::testing::AllocationWindow window;
    f.Step(k / 400.0, imu, legs, contact);
    allocations += window.count();
  }
  EXPECT_GT(std::abs(f.x().b_w_B_radps.z() - plain.x().b_w_B_radps.z()), 1e-4);   // the update ran
  return allocations;
}

TEST(FeetYawRateAlloc, EkfStepOnHeldFeetAllocatesNothing) { EXPECT_EQ(AllocationsStandingOnHeldFeet<EkfEstimator>(), 0); }
TEST(FeetYawRateAlloc, UkfStepOnHeldFeetAllocatesNothing) { EXPECT_EQ(AllocationsStandingOnHeldFeet<UkfEstimator>(), 0); }

}  // namespace
}  // namespace alphred::estimate

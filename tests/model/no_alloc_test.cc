// STYLE 11: kinematics and dynamics evaluation allocate no heap memory. The test binary's
// malloc and operator new count allocations (tests/testing/allocation_counter.h); the count
// must not move across the calls.
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "model/leg_dynamics.h"
#include "model/leg_kinematics.h"
#include "model/robot_model.h"
#include "testing/mujoco_fixture.h"

#include "../testing/allocation_counter.h"

namespace alphred {
namespace {

TEST(ModelNoAlloc, EvaluationFunctionsDoNotAllocate) {
  const RobotModel params = LoadRobotModel(test::RobotDir("alphred2"));
  const LegKinematics& kin = params.kinematics();
  const LegDynamics dyn(params);
  const Vec3 q(0.1, 0.7, 1.3), qd(0.5, -1.0, 2.0), g_B(0.3, -0.2, -kGravity);
  Vec3 sink = Vec3::Zero();
  // The counter sees allocations (else the test below could not fail).
  {
    testing::AllocationWindow probe;
    void* volatile probe_block = ::operator new(16);
    ::operator delete(probe_block);
    ASSERT_EQ(probe.count(), 1);
  }
  testing::AllocationWindow window;
  for (int limb = 0; limb < kNumLimbs; ++limb) {
    const Vec3 p = kin.FootPosition(limb, q);
    Vec3 q_ik, tau;
    const IkStatus ik = kin.InverseKinematics(limb, p, &q_ik);
    const Mat3 J = kin.Jacobian(limb, q), Jd = kin.JacobianDot(limb, q, qd);
    const LegDynamicsTerms t = dyn.Terms(limb, q, qd, g_B, 0.4);
    const FeedForwardStatus ff = dyn.FeedForwardTorque(limb, q, qd, Vec3(1, 2, 3), g_B, &tau);
    sink += p + q_ik + J.col(0) + Jd.col(1) + t.H.col(2) + t.Cqd + t.G + tau +
            dyn.InverseDynamics(limb, q, qd, qd, g_B) + dyn.SwingScaling(q).diagonal() +
            MotorToJointTorques(tau) + JointToMotorAngles(q);
    sink[0] += static_cast<double>(ik == IkStatus::kOk) + static_cast<double>(ff == FeedForwardStatus::kOk) +
               ActuatorTorqueLimit(params.actuator, qd[0], tau[0]);
  }
  EXPECT_EQ(window.count(), 0);
  EXPECT_TRUE(sink.allFinite());
}

}  // namespace
}  // namespace alphred

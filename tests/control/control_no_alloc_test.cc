// STYLE 11: one control cycle of gait schedule + horizon prediction + footstep planner +
// four limb state machines + swing control allocates no heap memory. This binary replaces
// malloc and the global operator new to count (tests/testing/allocation_counter.h).
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "control/limb_state_machine.h"
#include "control/swing_control.h"
#include "gait/footstep_planner.h"
#include "gait/gait_schedule.h"
#include "model/leg_kinematics.h"
#include "model/robot_model.h"

#include "../testing/allocation_counter.h"

namespace alphred {
namespace {

using testing::AllocationWindow;

TEST(ControlNoAlloc, CounterSeesAllocations) {
  AllocationWindow window;
  void* volatile block = ::operator new(16);
  ::operator delete(block);
  EXPECT_EQ(window.count(), 1);
}

TEST(ControlNoAlloc, GaitPlannerStateMachinesAndSwingControlDoNotAllocate) {
  const RobotModel params = LoadRobotModel(ALPHRED_SOURCE_DIR "/robots/alphred2");
  const GaitSchedule schedule(GaitType::kTrot, params.roles, 0.25, 0.25);
  const FootstepPlanner planner(params, ModePoseId::kDynamic);
  const SwingController swing(params);
  const LegKinematics& kin = swing.dynamics().kinematics();
  const ModePose& pose = params.mode_pose(ModePoseId::kDynamic);
  std::array<LimbStateMachine, kNumLimbs> fsm;
  std::array<Vec3, kNumLimbs> q{};
  const Vec3 p_WB(0.0, 0.0, pose.base_height_m);
  for (int i = 0; i < kNumLimbs; ++i) {
    ASSERT_EQ(kin.InverseKinematics(i, pose.foot_pos_B_m[i], &q[i]), IkStatus::kOk);
    fsm[i].Reset(LimbState::kStance, 0.0, p_WB + pose.foot_pos_B_m[i]);
  }
  GaitPrediction prediction;
  FootstepPlan plan;
  FootstepInput fin;
  fin.p_WB_m = p_WB;
  fin.v_des_B_mps = Vec2(0.3, 0.0);
  fin.v_WB_mps = Vec3(0.6, 0.1, 0.0);   // capture point on: that branch runs too
  const Vec3 g_B(0.0, 0.0, -kGravity);
  Vec3 sink = Vec3::Zero();
  std::array<int, 7> visits{};

  AllocationWindow window;
  for (int k = 1; k <= 600; ++k) {   // 0.6 s at 1 kHz: every leg lifts off and touches down
    const double t = 0.001 * k;
    schedule.Predict(t, 0.03, 10, &prediction);
    fin.t_s = t;
    planner.Plan(schedule, fin, &plan);
    for (int i = 0; i < kNumLimbs; ++i) {
      const LegPhase ph = schedule.Phase(i, t);
      LimbInput in;
      in.t_s = t;
      in.desired_contact = ph.in_stance;
      in.time_to_touchdown_s = ph.time_to_touchdown_s;
      in.contact = ph.in_stance;   // an ideal switch
      in.p_WF_m = p_WB + kin.FootPosition(i, q[i]);
      in.v_WF_mps = kin.Jacobian(i, q[i]) * Vec3(0.1, 0.0, 0.0);
      in.desired_speed_mps = fin.v_des_B_mps.norm();
      in.foothold_W_m = plan.legs[i].steps[0].p_W_m;
      const LimbOutput& out = fsm[i].Update(in);
      ++visits[static_cast<int>(out.state)];
      if (!out.stance_owned) {
        const FootTargetB ref = FootTargetInBody(out.target_W, p_WB, Mat3::Identity(), Vec3::Zero(), Vec3::Zero());
        const SwingTorque tau = swing.Compute(i, q[i], Vec3(0.1, -0.2, 0.3), ref, SwingGains{}, g_B);
        sink += tau.tau_nm;
      }
    }
    sink[0] += prediction.contact(9, 0) + plan.legs[1].steps[0].p_W_m.x();
  }
  const long allocations = window.count();
  EXPECT_EQ(allocations, 0);
  EXPECT_TRUE(sink.allFinite());
  // The cycle went through the swing and touchdown paths, not only stance.
  EXPECT_GT(visits[static_cast<int>(LimbState::kLiftoff)], 0);
  EXPECT_GT(visits[static_cast<int>(LimbState::kSwing)], 0);
  EXPECT_GT(visits[static_cast<int>(LimbState::kTouchdown)], 0);
  EXPECT_GT(visits[static_cast<int>(LimbState::kStance)], 0);
}

}  // namespace
}  // namespace alphred

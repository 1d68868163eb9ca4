// The MPC unit behind its mailboxes (control/mpc_unit.h): it solves each request once, and
// its safe-stand latch, set by repeated failures, holds until a request asks for a reset
// (what LocomotionController::Reset() -> MpcStance::Reset() sends).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "control/mpc_unit.h"
#include "testing/synthetic_gait.h"

namespace alphred {
namespace {

const RobotModel& Params() {
  static const RobotModel params = LoadRobotModel(ALPHRED_SOURCE_DIR "/robots/alphred2");
  return params;
}

class MpcUnitTest : public ::testing::Test {
 protected:
  MpcUnitTest() : config_(mpc::MakeMpcConfig(Params())) {
    config_.deadline_us = 1e12;
    unit_ = std::make_unique<MpcUnit>(config_, 100, request_.get(), solution_.get());
    mpc::SyntheticGaitParams gait;
    gait.kind = mpc::SyntheticGaitKind::kStand;
    gait_ = std::make_unique<mpc::SyntheticGait>(Params(), config_, gait, nullptr);
  }
  // A well-posed request (standing at 0.4 m, at rest) or one with a NaN state.
  void Post(double t_s, bool valid, bool reset = false) {
    MpcRequest& r = request_->Loan();
    mpc::StateVec x0 = mpc::StateVec::Zero();
    x0[mpc::kPos + 2] = 0.4;
    x0[mpc::kGrav] = config_.gravity_mps2;
    gait_->Fill(t_s, x0, mpc::ReferenceCommand{}, &r.input);
    if (!valid) r.input.x0[mpc::kVel] = std::numeric_limits<double>::quiet_NaN();
    r.t_s = t_s;
    r.reset_safety = reset;
    request_->Publish(t_s);
  }
  const mpc::MpcResult& result() const { return solution_->Latest().result; }

  mpc::MpcConfig config_;
  std::unique_ptr<Mailbox<MpcRequest>> request_ = std::make_unique<Mailbox<MpcRequest>>();
  std::unique_ptr<Mailbox<MpcSolution>> solution_ = std::make_unique<Mailbox<MpcSolution>>();
  std::unique_ptr<MpcUnit> unit_;
  std::unique_ptr<mpc::SyntheticGait> gait_;
};

TEST_F(MpcUnitTest, SolvesEachRequestOnce) {
  EXPECT_FALSE(unit_->Step());   // nothing posted
  Post(0.0, true);
  EXPECT_TRUE(unit_->Step());
  EXPECT_FALSE(unit_->Step());   // the same request again: nothing to do
  EXPECT_EQ(solution_->sequence(), 1u);
  EXPECT_EQ(solution_->Latest().request_sequence, 1u);
  EXPECT_EQ(result().status, mpc::MpcStatus::kOk);
  double fz = 0.0;
  for (const Vec3& f : result().f_W) fz += f.z();
  EXPECT_NEAR(fz, Params().total_mass_kg * kGravity, 0.05 * Params().total_mass_kg * kGravity);
  Post(0.004, true);
  unit_->RequestPosted();   // the lockstep trigger solves at once
  EXPECT_EQ(solution_->sequence(), 2u);
  EXPECT_EQ(solution_->Latest().t_request_s, 0.004);
  EXPECT_EQ(unit_->timings().count, 2u);
}

TEST_F(MpcUnitTest, SafeStandLatchesUntilAResetRequest) {
  for (int k = 0; k < config_.max_consecutive_failures; ++k) {
    Post(0.004 * k, false);
    unit_->Step();
  }
  EXPECT_EQ(result().safety, mpc::SafetyState::kSafeStand);
  Post(0.1, true);   // a good request does not lift the latch
  unit_->Step();
  EXPECT_EQ(result().safety, mpc::SafetyState::kSafeStand);
  Post(0.104, true, /*reset=*/true);
  unit_->Step();
  EXPECT_EQ(result().status, mpc::MpcStatus::kOk);
  EXPECT_EQ(result().safety, mpc::SafetyState::kNominal);
  EXPECT_EQ(result().total_failures, config_.max_consecutive_failures);   // counted, not forgotten
}

}  // namespace
}  // namespace alphred

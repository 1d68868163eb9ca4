// Shared inputs of the MPC solver tests: the robot, and synthetic MPC inputs.
#pragma once

#include <string>

#include "model/leg_dynamics.h"
#include "model/robot_model.h"
#include "mpc/mpc_config.h"
#include "mpc/mpc_problem.h"
#include "testing/synthetic_gait.h"

namespace alphred::mpc::testing {

inline RobotModel TestRobot() {
  return LoadRobotModel(std::string(ALPHRED_SOURCE_DIR) + "/robots/alphred2");
}

inline StateVec StandingState(double height_m = 0.4) {
  StateVec x = StateVec::Zero();
  x[kPos + 2] = height_m;
  x[kGrav] = kGravity;
  return x;
}

// A trot input at time t (after a first call at 0 that fixes the stance footholds) for a
// state x0 moving at 0.4 m/s with some attitude and rate errors, plus `push` m/s of lateral
// velocity error (a push makes friction constraints active).
inline MpcInput TrotInput(const RobotModel& robot, const LegDynamics* dyn, const MpcConfig& config,
                          double t, double push_mps) {
  SyntheticGait gait(robot, config, SyntheticGaitParams{}, dyn);
  StateVec x0;
  x0 << 0.02, -0.03, 0.1, 0.0, 0.0, 0.39, 0.05, -0.1, 0.2, 0.38, push_mps, -0.05, kGravity;
  ReferenceCommand cmd;
  cmd.velocity.vx_mps = 0.4;
  cmd.velocity.yaw_rate_radps = 0.2;
  MpcInput input;
  gait.Fill(0.0, x0, cmd, &input);
  gait.Fill(t, x0, cmd, &input);
  return input;
}

}  // namespace alphred::mpc::testing

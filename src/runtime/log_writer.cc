#include "runtime/log_writer.h"

#include "core/so3.h"

namespace alphred {

void LogWriter::Row(const Stack& stack, const hal::RobotInterface& robot) {
  double* r = log_.NewRow();
  if (!r) return;
  const hal::GroundTruth& x = *robot.ground_truth();
  const hal::SensorFrame& s = stack.sensors();
  const BodyReference& ref = stack.reference();
  const VelocityCommand& v = stack.command().velocity;
  const hal::JointCommand& command = stack.joint_command();
  std::size_t k = 0;
  r[k++] = s.t_s;
  const Vec3 rpy = RollPitchYaw(x.q_WB.toRotationMatrix());
  for (int a = 0; a < 3; ++a) r[k++] = x.p_WB_m[a];
  for (int a = 0; a < 3; ++a) r[k++] = rpy[a];
  for (int a = 0; a < 3; ++a) r[k++] = x.v_WB_mps[a];
  for (int a = 0; a < 3; ++a) r[k++] = x.w_B_radps[a];
  for (int a = 0; a < 3; ++a) r[k++] = ref.p_WB_m[a];
  for (int a = 0; a < 3; ++a) r[k++] = ref.rpy_rad[a];
  for (int a = 0; a < 3; ++a) r[k++] = ref.v_WB_mps[a];
  for (int a = 0; a < 3; ++a) r[k++] = ref.w_B_radps[a];
  r[k++] = v.vx_mps;
  r[k++] = v.vy_mps;
  r[k++] = v.yaw_rate_radps;
  const JointVector& tau = robot.applied_torque_nm();
  for (int j = 0; j < kNumJoints; ++j) {
    r[k++] = command.q_des_rad[j];
    r[k++] = s.q_rad[j];
    r[k++] = command.qd_des_radps[j];
    r[k++] = s.qd_radps[j];
    r[k++] = command.tau_ff_nm[j];
    r[k++] = tau[j];
  }
  const std::array<double, kNumLimbs> contact_p = stack.AnchorProbabilities();
  for (int i = 0; i < kNumLimbs; ++i) {
    r[k++] = ref.contact[i] ? 1.0 : 0.0;
    r[k++] = s.contact[i] ? 1.0 : 0.0;
    r[k++] = contact_p[i];
    for (int a = 0; a < 3; ++a) r[k++] = x.f_WF_n[i][a];
    for (int a = 0; a < 3; ++a) r[k++] = x.p_WF_m[i][a];
    r[k++] = ref.limb_state[i];
  }
  r[k++] = stack.controller_stats().solver_failures;
  r[k++] = robot.rejected_commands();
  const BodyState& e = stack.estimator().state();
  const Vec3 est_rpy = RollPitchYaw(e.q_WB.toRotationMatrix());
  for (int a = 0; a < 3; ++a) r[k++] = e.p_WB_m[a];
  for (int a = 0; a < 3; ++a) r[k++] = est_rpy[a];
  for (int a = 0; a < 3; ++a) r[k++] = e.v_WB_mps[a];
}

}  // namespace alphred

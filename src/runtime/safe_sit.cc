#include "runtime/safe_sit.h"

#include "core/config_error.h"

namespace alphred {

JointVector SitPoseJoints(const RobotModel& model) {
  const ModePose& omni = model.mode_pose(ModePoseId::kOmni);
  const ModePose& caster = model.mode_pose(ModePoseId::kCaster);
  const LegKinematics& kin = model.kinematics();
  JointVector q = JointVector::Zero();
  for (int i = 0; i < kNumLimbs; ++i) {
    Vec3 p_BF = omni.foot_pos_B_m[i];
    p_BF.z() = caster.foot_pos_B_m[i].z();
    Vec3 qi;
    if (kin.InverseKinematics(i, p_BF, &qi) != IkStatus::kOk)
      throw ConfigError(model.robot_dir, "modes.caster", "the safe sit's foot of " + model.limbs[i].name + " is out of reach");
    q.segment<3>(3 * i) = qi;
  }
  return q;
}

}  // namespace alphred

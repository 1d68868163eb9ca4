#include "estimate/contact_stage.h"

namespace alphred {

const char* ToString(ContactSource source) {
  return source == ContactSource::kSwitch ? "switch" : "fused";
}

ContactStage::ContactStage(const RobotModel& params, const ContactStageConfig& config)
    : config_(config), kinematics_(params.kinematics()), estimator_(params, config.estimator) {}

void ContactStage::Update(double t_s, const hal::SensorFrame& s, const BodyState& x, const ContactExpectation& expect,
                          const GroundPlaneEstimate& ground, ContactReport* out) {
  out->source = config_.source;
  for (int i = 0; i < kNumLimbs; ++i) out->switch_closed[i] = s.contact[i];
  if (config_.source == ContactSource::kSwitch) {
    out->contact = out->switch_closed;
    return;
  }
  if (!started_) {
    estimator_.Reset({true, true, true, true});
    started_ = true;
  }
  ContactEstimatorInput ci;
  ci.t_s = t_s;
  ci.p_WB_m = x.p_WB_m;
  ci.R_WB = x.q_WB.toRotationMatrix();
  for (int i = 0; i < kNumLimbs; ++i) {
    FootContactInput& f = ci.feet[i];
    const FootExpectation& e = expect.feet[i];
    f.switch_closed = s.contact[i];
    f.scheduled_stance = e.scheduled_stance;
    f.elapsed_s = e.elapsed_s;
    f.remaining_s = e.remaining_s;
    f.q_rad = s.q_rad.segment<3>(3 * i);
    f.qd_radps = s.qd_radps.segment<3>(3 * i);
    f.tau_nm = s.tau_nm.segment<3>(3 * i);
    f.wing_rad = s.wing_rad[i];
    if (e.ground_from_plan) {
      // Tracking a plan: the terrain under the foothold the plan (the map) says the foot is
      // on or landing on, so a foot stepping up onto a block is in contact there.
      f.ground_z_W_m = e.ground_z_W_m;
    } else {
      // The controller's ground plane of its last cycle under where the foot is now.
      const Vec3 p_WF = x.p_WB_m + ci.R_WB * kinematics_.FootPosition(i, f.q_rad);
      f.ground_z_W_m = ground.At(p_WF.head<2>());
    }
  }
  out->estimates = estimator_.Update(ci);
  for (int i = 0; i < kNumLimbs; ++i) out->contact[i] = out->estimates[i].contact;
}

std::array<double, kNumLimbs> AnchorProbabilities(const ContactReport& report, const SupportState* support) {
  std::array<double, kNumLimbs> p{};
  for (int i = 0; i < kNumLimbs; ++i) {
    if (report.source == ContactSource::kSwitch) {
      p[i] = report.switch_closed[i] ? 1.0 : 0.0;
      continue;
    }
    const FootContactEstimate& e = report.estimates[i];
    const bool held = support == nullptr || support->stance_owned[i];
    p[i] = e.contact && held ? e.probability : 0.0;
  }
  return p;
}

std::array<double, kNumLimbs> SwitchProbabilities(const hal::SensorFrame& sensors) {
  std::array<double, kNumLimbs> p{};
  for (int i = 0; i < kNumLimbs; ++i) p[i] = sensors.contact[i] ? 1.0 : 0.0;
  return p;
}

}  // namespace alphred

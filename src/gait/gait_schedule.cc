#include "gait/gait_schedule.h"

#include <cmath>
#include <limits>

#include "core/check.h"
#include "core/config_error.h"

namespace alphred {

const char* ToString(GaitType gait) {
  switch (gait) {
    case GaitType::kStand: return "stand";
    case GaitType::kWalk: return "walk";
    case GaitType::kTrot: return "trot";
    case GaitType::kPace: return "pace";
    case GaitType::kBound: return "bound";
    case GaitType::kAmble: return "amble";
    case GaitType::kPronk: return "pronk";
    case GaitType::kFlyingTrot: return "flying_trot";
  }
  FailCheck("valid GaitType", __FILE__, __LINE__, std::to_string(static_cast<int>(gait)));
}

std::array<double, kNumLimbRoles> GaitPhaseOffsetsByRole(GaitType gait) {
  // In LimbRole order: front-left, front-right, hind-left, hind-right.
  switch (gait) {
    case GaitType::kStand:
    case GaitType::kPronk: return {0.0, 0.0, 0.0, 0.0};
    case GaitType::kTrot:
    case GaitType::kFlyingTrot: return {0.0, 0.5, 0.5, 0.0};
    case GaitType::kPace: return {0.0, 0.5, 0.0, 0.5};
    case GaitType::kBound: return {0.0, 0.0, 0.5, 0.5};
    case GaitType::kWalk:
    case GaitType::kAmble: return {0.25, 0.75, 0.0, 0.5};
  }
  FailCheck("valid GaitType", __FILE__, __LINE__, std::to_string(static_cast<int>(gait)));
}

std::array<double, kNumLimbs> GaitPhaseOffsets(GaitType gait, const LimbRoles& roles) {
  for (int i = 0; i < kNumLimbs; ++i)
    ALPHRED_CHECK(roles.Limb(roles.Role(i)) == i, "every limb needs a role of its own");
  const std::array<double, kNumLimbRoles> by_role = GaitPhaseOffsetsByRole(gait);
  std::array<double, kNumLimbs> out{};
  for (int i = 0; i < kNumLimbs; ++i) out[i] = by_role[static_cast<int>(roles.Role(i))];
  return out;
}

GaitSchedule::GaitSchedule(GaitType gait, const LimbRoles& roles, double stance_s, double swing_s,
                           double t_start_s)
    : gait_(gait), stance_s_(stance_s), swing_s_(swing_s), t_start_s_(t_start_s),
      offsets_(GaitPhaseOffsets(gait, roles)) {
  if (gait_ == GaitType::kStand) return;
  if (!(stance_s > 0.0) || !std::isfinite(stance_s))
    throw ConfigError("gait", "gait.stance_s", "must be a finite time > 0 s, got " + std::to_string(stance_s));
  if (!(swing_s > 0.0) || !std::isfinite(swing_s))
    throw ConfigError("gait", "gait.swing_s", "must be a finite time > 0 s, got " + std::to_string(swing_s));
  if (!std::isfinite(t_start_s)) throw ConfigError("gait", "t_start_s", "must be finite");
}

double GaitSchedule::duty_factor() const {
  return gait_ == GaitType::kStand ? 1.0 : stance_s_ / period_s();
}

double GaitSchedule::CyclePhase(int leg, double t_s) const {
  const double x = (t_s - t_start_s_) / period_s() - offsets_[leg];
  double theta = x - std::floor(x);
  if (theta >= 1.0) theta = 0.0;   // rounding of x just below an integer
  return theta;
}

bool GaitSchedule::Contact(int leg, double t_s) const { return Phase(leg, t_s).in_stance; }

ContactPattern GaitSchedule::Contacts(double t_s) const {
  ContactPattern c{};
  for (int i = 0; i < kNumLimbs; ++i) c[i] = Contact(i, t_s);
  return c;
}

LegPhase GaitSchedule::Phase(int leg, double t_s) const {
  ALPHRED_CHECK(leg >= 0 && leg < kNumLimbs, "leg index");
  LegPhase p;
  if (gait_ == GaitType::kStand) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    p.in_stance = true;
    p.remaining_s = p.duration_s = p.time_to_touchdown_s = p.time_to_liftoff_s = kInf;
    return p;
  }
  const double T = period_s();
  const double beta = stance_s_ / T;
  const double theta = CyclePhase(leg, t_s);
  if (theta < beta) {
    p.in_stance = true;
    p.duration_s = stance_s_;
    p.elapsed_s = theta * T;
    p.remaining_s = stance_s_ - p.elapsed_s;
    p.time_to_liftoff_s = p.remaining_s;
    p.time_to_touchdown_s = p.remaining_s + swing_s_;
  } else {
    p.in_stance = false;
    p.duration_s = swing_s_;
    p.elapsed_s = (theta - beta) * T;
    p.remaining_s = swing_s_ - p.elapsed_s;
    p.time_to_touchdown_s = p.remaining_s;
    p.time_to_liftoff_s = p.remaining_s + stance_s_;
  }
  p.phase = p.elapsed_s / p.duration_s;
  if (p.phase >= 1.0) p.phase = std::nextafter(1.0, 0.0);
  if (p.phase < 0.0) p.phase = 0.0;
  return p;
}

void GaitSchedule::Predict(double t_s, double dt_s, int num_stages, GaitPrediction* out) const {
  ALPHRED_CHECK(num_stages > 0 && num_stages <= kMaxGaitHorizon, "prediction stages");
  out->num_stages = num_stages;
  out->t0_s = t_s;
  out->dt_s = dt_s;
  for (int k = 0; k < num_stages; ++k)
    for (int i = 0; i < kNumLimbs; ++i) out->stages[k][i] = Phase(i, t_s + k * dt_s);
}

}  // namespace alphred

#include "behavior/mode_factory.h"

#include "behavior/biped_mode.h"
#include "behavior/caster_mode.h"
#include "behavior/dynamic_mode.h"
#include "behavior/pronk_mode.h"
#include "behavior/tripod_mode.h"
#include "control/stand_controller.h"
#include "core/check.h"

namespace alphred {

std::unique_ptr<ModeBehavior> MakeModeBehavior(LocomotionMode mode, const ModeFactoryInput& in) {
  const RobotModel& model = *in.model;
  switch (mode) {
    case LocomotionMode::kOmni: return nullptr;   // the hub
    case LocomotionMode::kDynamic: return std::make_unique<DynamicMode>(model, in.legged(ModePoseId::kDynamic));
    // One line per mode helper: case LocomotionMode::kX: return std::make_unique<XMode>(...);
    case LocomotionMode::kTripod: return std::make_unique<TripodMode>(model, TripodConfig{}, in.terrain);
    case LocomotionMode::kPronk: return std::make_unique<PronkMode>(model, in.legged(ModePoseId::kDynamic));
    case LocomotionMode::kCaster: return std::make_unique<CasterMode>(model);
    case LocomotionMode::kBiped: return std::make_unique<BipedMode>(model);
  }
  return nullptr;
}

bool ModeRunsOnSchedule(LocomotionMode mode) { return mode == LocomotionMode::kDynamic; }

ModeSet MakeModes(const ModeFactoryInput& in) {
  ALPHRED_CHECK(in.model != nullptr && in.legged, "the mode factory needs the model and the legged builder");
  ModeSet set;
  set.omni = in.legged(ModePoseId::kOmni);
  for (int i = 0; i < kNumLocomotionModes; ++i) {
    const auto mode = static_cast<LocomotionMode>(i);
    set.on_schedule[i] = ModeRunsOnSchedule(mode);
    if (in.wanted[i]) set.modes[i] = MakeModeBehavior(mode, in);
  }
  // Lying without a caster mode: the stand controller's stand-up from the casters, unless the
  // hub is the stand controller (it rises by itself).
  if (in.lying_start && !set.modes[static_cast<int>(LocomotionMode::kCaster)] && !in.stand_controller)
    set.rise = std::make_unique<StandController>(*in.model, ModePoseId::kOmni);
  return set;
}

}  // namespace alphred

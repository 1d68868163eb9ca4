// Names of the scenario enums, spelled exactly as in a scenario file (DESIGN.md), so the
// loader can parse by comparing against ToString and messages and logs use the same words.
#include "core/check.h"
#include "runtime/scenario.h"

namespace alphred {

const char* ToString(Mode m) {
  switch (m) {
    case Mode::kOmni: return "omni";
    case Mode::kDynamic: return "dynamic";
    case Mode::kCaster: return "caster";
    case Mode::kTripod: return "tripod";
    case Mode::kBiped: return "biped";
    case Mode::kPronk: return "pronk";
  }
  // Only a value cast from an out-of-range integer gets here: a programming error.
  FailCheck("valid Mode", __FILE__, __LINE__, std::to_string(static_cast<int>(m)));
}

const char* ToString(ControllerKind c) {
  switch (c) {
    case ControllerKind::kStand: return "stand";
    case ControllerKind::kMpc: return "mpc";
    case ControllerKind::kPd: return "pd";
  }
  FailCheck("valid ControllerKind", __FILE__, __LINE__, std::to_string(static_cast<int>(c)));
}

const char* ToString(EstimatorKind e) {
  switch (e) {
    case EstimatorKind::kGroundTruth: return "ground_truth";
    case EstimatorKind::kEkf: return "ekf";
    case EstimatorKind::kUkf: return "ukf";
  }
  FailCheck("valid EstimatorKind", __FILE__, __LINE__, std::to_string(static_cast<int>(e)));
}

}  // namespace alphred

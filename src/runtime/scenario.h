// A scenario: everything `alphred run` needs, loaded from YAML (DESIGN.md "Scenario file").
// SI units; commands are in the body frame. LoadScenario() rejects unknown keys, wrong types
// and out-of-range values with a ConfigError naming the file and the key.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "control/control_command.h"
#include "control/pd_stance.h"
#include "estimate/contact_stage.h"
#include "gait/gait_config.h"
#include "hal/depth_camera_config.h"
#include "hal/sensor_config.h"
#include "mpc/mpc_config.h"
#include "planner/planning_config.h"
#include "qp/qp_types.h"
#include "runtime/faults.h"
#include "sim/disturbance.h"
#include "sim/plant_variation.h"
#include "sim/package.h"
#include "sim/terrain.h"

namespace alphred {

using Mode = LocomotionMode;   // control/control_command.h, one enum for the scenario and the commands
enum class ControllerKind { kStand, kMpc, kPd };
enum class PdOutput { kPosition, kTorque };
enum class EstimatorKind { kGroundTruth, kEkf, kUkf };
enum class StartPose { kStanding, kLying };   // lying: on the belly casters, legs folded

const char* ToString(Mode m);
const char* ToString(ControllerKind c);
const char* ToString(EstimatorKind e);

// The enums of the modules that own them, spelled by those modules: the gait (GaitType,
// gait/gait_config.h), the MPC's form (mpc::MpcForm) and QP backend (qp::QpBackendKind),
// the measured contact's source (ContactSource, estimate/contact_stage.h).

// `mpc.weights: {theta, position, omega, velocity, force}`: the entries a scenario gives
// replace the robot's own (robot.yaml `mpc_weights`, D Table 4.1 for ALPHRED-2).
struct MpcWeightOverrides {
  std::optional<Vec3> theta, position, omega, velocity;
  std::optional<double> force;
  mpc::MpcWeights Over(mpc::MpcWeights w) const {
    if (theta) w.theta = *theta;
    if (position) w.position = *position;
    if (omega) w.omega = *omega;
    if (velocity) w.velocity = *velocity;
    if (force) w.force = *force;
    return w;
  }
};

// `mpc:` (docs/scenarios.md): the MPC's own configuration (mpc/mpc_config.h), of which a
// file sets horizon, dt_s, form, backend, swing_dynamics, swing_reaction, swing_prediction_delay_s and swing_force_reference (their
// defaults are the MPC's);
// the stack adds the robot's body and weights (mpc::MakeMpcConfig) with `weights:` over them,
// and runs the MPC unit at rate_hz. The direct form's backend: active_set by default, IPOPT
// the reference (correct but ~1000x slower, for comparisons); the indirect form always
// condenses onto our dense solver.
struct MpcConfig : mpc::MpcConfig {
  double rate_hz = 250.0;
  MpcWeightOverrides weight_overrides;   // `weights:`, over the robot's MPC weights
  // `payload_model`: a package latched on the back (after a pick) goes into the MPC's body
  // (behavior/manip_carry.h); false: the MPC plans for the robot alone, for comparison.
  bool payload_model = true;
};

struct PdConfig {
  PdOutput mode = PdOutput::kTorque;
  double rate_hz = 700.0;
  PdStanceConfig gains;   // D (4.11) gains; `pose` of it is set from the scenario's mode
};

// Desired body velocity, piecewise constant from t_s until the next entry; an entry may also
// request a mode or a gait from its t on (requests are edges, made once: DESIGN.md).
struct Command {
  double t_s = 0.0;
  double vx_mps = 0.0;
  double vy_mps = 0.0;
  double yaw_rate_radps = 0.0;
  bool has_mode = false;   // `mode:` (routed through omni by the mode machine, D 2.1)
  Mode mode = Mode::kOmni;
  bool has_gait = false;   // `gait:` a name or {name, stance_s, swing_s}; times default to the scenario's gait
  GaitConfig gait;
};

// One entry of the scenario's `tasks:` (DESIGN.md): handed to the behaviour layer as a
// TaskRequest from t_s on (the default: the previous entry's t; tasks run in order, each
// waiting for the one before it to end).
struct ScenarioTask {
  double t_s = 0.0;
  TaskRequest request;   // request.index: the entry's index
};

// `runtime:` (docs/runtime.md): how the loops run. processes: the estimator, the MPC unit and
// (ControllerProcessFits, runtime/simulation.h) the controller each in its own process over
// shared memory (ipc/), in lockstep with the rest: the same log.csv.
struct RuntimeConfig {
  bool processes = false;
};

struct Scenario {
  std::string file;          // where it was loaded from, for messages
  std::string name;
  std::string robot;         // as written in the file
  std::string robot_dir;     // resolved folder holding robot.yaml and the MJCF
  double duration_s = 5.0;
  unsigned seed = 1;
  StartPose start = StartPose::kStanding;
  sim::GroundConfig ground;
  std::vector<sim::TerrainItem> terrain;
  Mode mode = Mode::kOmni;
  GaitConfig gait;
  ControllerKind controller = ControllerKind::kStand;
  MpcConfig mpc;
  PdConfig pd;
  PlannerKind planner = PlannerKind::kStraightLine;
  PlanningConfig planning;             // `planning:` block (planner/planning_config.h)
  EstimatorKind estimator = EstimatorKind::kEkf;   // fused IMU + leg kinematics (D 2.3.1)
  // Measured contact for the locomotion stack: the contact estimator (switch, schedule, foot
  // height, leg force fused) or the raw foot switch, for comparison.
  ContactSource contact_estimator = ContactSource::kFused;
  hal::SensorConfig sensors;
  hal::DepthCameraConfig camera;       // `camera:` block; present means on (docs/perception.md)
  std::vector<Command> commands;       // sorted by t_s, first at t = 0
  std::vector<sim::Disturbance> disturbances;
  std::vector<ScenarioTask> tasks;     // in file order, non-decreasing t_s
  sim::PayloadConfig payload;          // `payload:`, unmodelled mass on the body (sim only)
  double actuator_strength = 1.0;      // delivered / commanded torque of every leg actuator (sim only)
  std::vector<sim::PackageConfig> packages;   // `packages:` (runtime/scenario_packages.h)
  double estimator_rate_hz = 400.0;    // D 2.3
  // The filters' zero-rate update while the body lies still on its casters
  // (estimate::FilterConfig::still_update). Off unless asked: on it changed mode_tour's heading
  // after its roll on the casters (docs/estimation.md "Lying still"), not yet understood.
  bool estimator_still_update = false;
  double planner_rate_hz = 700.0;      // D 2.3
  double log_rate_hz = 200.0;          // rows per simulated second in the time-series log
  RuntimeConfig runtime;               // `runtime:` block
  std::vector<Fault> faults;           // `faults:` (runtime/faults.h), in file order
};

// Loads and validates `path`. A robot name resolves to the nearest robots/<name> at or above
// the scenario's folder, then <working directory>/robots/<name>, then <name> beside the
// scenario; a value with a '/' is a path from the scenario's folder (docs/scenarios.md).
// Throws ConfigError on any problem.
Scenario LoadScenario(const std::string& path);

}  // namespace alphred

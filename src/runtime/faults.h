// Fault injection (DESIGN.md `faults:`, issue 14 item 5): what goes wrong, when, for how long.
// In lockstep (`alphred run`, the tests) every fault acts on the simulated clock, so a faulty
// run is as deterministic as any other; `alphred serve` applies the same schedule, and with
// `--processes` a kill of a loop that is a process is a real SIGKILL (docs/runtime.md "Faults").
//   kill  process: estimator | controller | planner | mpc | teleop   the loop stops for good
//   stall process: (the same), duration_s                           the loop stops, then resumes
//   delay stream: sensors, delay_s [, duration_s]                   the stack sees frames late
//   drop  stream: sensors | command | teleop [, duration_s]         messages lost
//   nan   stream: command | estimate [, duration_s]                 the joint command or the state
//                                                                   estimate made NaN
// A fault without duration_s lasts to the end of the run (nan: one command). A "killed" loop in
// lockstep is one that stops running and so stops publishing its heartbeat (runtime/heartbeat.h).
// FaultSchedule answers "is this loop running / this stream dropped now" from a fixed list:
// no allocation after construction.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "core/yaml_reader.h"

namespace alphred {

enum class FaultType : std::uint8_t { kKill, kStall, kDelay, kDrop, kNan };
enum class FaultProcess : std::uint8_t { kNone, kEstimator, kController, kPlanner, kMpc, kTeleop };
enum class FaultStream : std::uint8_t { kNone, kSensors, kCommand, kTeleop, kEstimate };
const char* ToString(FaultType t);
const char* ToString(FaultProcess p);
const char* ToString(FaultStream s);

inline constexpr int kMaxFaults = 64;
inline constexpr double kMaxSensorDelayS = 0.5;   // the stack's delay line holds this much

struct Fault {
  double t_s = 0.0;
  FaultType type = FaultType::kKill;
  FaultProcess process = FaultProcess::kNone;
  FaultStream stream = FaultStream::kNone;
  double duration_s = std::numeric_limits<double>::infinity();   // kill: always infinite
  double delay_s = 0.0;                                          // delay only
  bool Active(double t) const { return t >= t_s - 1e-12 && t < t_s + duration_s - 1e-12; }
};

// `faults:` of a scenario: a list of maps as above; ConfigError naming `faults[i].key`.
std::vector<Fault> ReadFaults(const YamlMap& top, double duration_s);

class FaultSchedule {
 public:
  FaultSchedule() = default;
  // `latency_s`: the plain sensor latency (`sensors.latency_s`), a delay from t = 0 on.
  FaultSchedule(std::vector<Fault> faults, double latency_s);

  bool empty() const { return faults_.empty() && latency_s_ == 0.0; }
  // The loop is killed (from its t on) or stalled (within its duration) at t.
  bool Stopped(FaultProcess p, double t) const;
  bool Killed(FaultProcess p, double t) const;
  bool Dropped(FaultStream s, double t) const;
  bool NanCommand(double t) const;
  bool NanEstimate(double t) const;
  // The sensor frames' delay at t: the largest active delay fault, or latency_s.
  double SensorDelayS(double t) const;
  double MaxSensorDelayS() const;   // over the whole run (the delay line's length)
  const std::vector<Fault>& faults() const { return faults_; }
  bool Has(FaultStream s) const;
  bool Has(FaultProcess p) const;

 private:
  bool Nan(FaultStream s, double t) const;
  std::vector<Fault> faults_;
  double latency_s_ = 0.0;
};

}  // namespace alphred

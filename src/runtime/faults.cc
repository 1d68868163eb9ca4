#include "runtime/faults.h"

#include <algorithm>
#include <string>

namespace alphred {

const char* ToString(FaultType t) {
  switch (t) {
    case FaultType::kKill: return "kill";
    case FaultType::kStall: return "stall";
    case FaultType::kDelay: return "delay";
    case FaultType::kDrop: return "drop";
    case FaultType::kNan: return "nan";
  }
  return "?";
}

const char* ToString(FaultProcess p) {
  switch (p) {
    case FaultProcess::kNone: return "none";
    case FaultProcess::kEstimator: return "estimator";
    case FaultProcess::kController: return "controller";
    case FaultProcess::kPlanner: return "planner";
    case FaultProcess::kMpc: return "mpc";
    case FaultProcess::kTeleop: return "teleop";
  }
  return "?";
}

const char* ToString(FaultStream s) {
  switch (s) {
    case FaultStream::kNone: return "none";
    case FaultStream::kSensors: return "sensors";
    case FaultStream::kCommand: return "command";
    case FaultStream::kTeleop: return "teleop";
    case FaultStream::kEstimate: return "estimate";
  }
  return "?";
}

namespace {

FaultProcess ReadProcess(const YamlMap& m) {
  if (!m.Has("process")) m.Fail("process", "required for this fault type (estimator | controller | planner | mpc | teleop)");
  const std::string p = m.Choice("process", {"estimator", "controller", "planner", "mpc", "teleop"}, "");
  if (p == "estimator") return FaultProcess::kEstimator;
  if (p == "controller") return FaultProcess::kController;
  if (p == "planner") return FaultProcess::kPlanner;
  if (p == "mpc") return FaultProcess::kMpc;
  return FaultProcess::kTeleop;
}

FaultStream ReadStream(const YamlMap& m, const std::vector<std::string>& allowed, const char* type) {
  if (!m.Has("stream")) {
    std::string list;
    for (const std::string& a : allowed) list += (list.empty() ? "" : " | ") + a;
    m.Fail("stream", std::string("required for type: ") + type + " (" + list + ")");
  }
  const std::string s = m.Choice("stream", allowed, "");
  if (s == "sensors") return FaultStream::kSensors;
  if (s == "command") return FaultStream::kCommand;
  if (s == "estimate") return FaultStream::kEstimate;
  return FaultStream::kTeleop;
}

Fault ReadFault(const YamlMap& m, double duration_s) {
  Fault f;
  f.t_s = m.RequiredDouble("t");
  m.CheckRange("t", f.t_s, 0.0, duration_s);
  if (!m.Has("type")) m.Fail("type", "required: kill | stall | delay | drop | nan");
  const std::string type = m.Choice("type", {"kill", "stall", "delay", "drop", "nan"}, "");
  const bool has_duration = m.Has("duration_s");
  if (has_duration) {
    f.duration_s = m.Double("duration_s", 0.0);
    m.CheckRange("duration_s", f.duration_s, 0.0, 1e6);
  }
  if (type == "kill" || type == "stall") {
    f.type = type == "kill" ? FaultType::kKill : FaultType::kStall;
    f.process = ReadProcess(m);
    if (f.type == FaultType::kKill && has_duration) m.Fail("duration_s", "a killed loop stays dead (use type: stall)");
    if (f.type == FaultType::kStall && !has_duration) m.Fail("duration_s", "required for type: stall");
    if (f.type == FaultType::kStall && !(f.duration_s > 0.0)) m.Fail("duration_s", "a stall must last > 0 s");
  } else if (type == "delay") {
    f.type = FaultType::kDelay;
    f.stream = ReadStream(m, {"sensors"}, "delay");
    f.delay_s = m.RequiredDouble("delay_s");
    m.CheckRange("delay_s", f.delay_s, 0.0, kMaxSensorDelayS);
  } else if (type == "drop") {
    f.type = FaultType::kDrop;
    f.stream = ReadStream(m, {"sensors", "command", "teleop"}, "drop");
  } else {
    f.type = FaultType::kNan;
    f.stream = ReadStream(m, {"command", "estimate"}, "nan");
    if (!has_duration) f.duration_s = 0.0;   // one command
  }
  m.Finish();
  return f;
}

}  // namespace

std::vector<Fault> ReadFaults(const YamlMap& top, double duration_s) {
  const std::vector<YamlMap> items = top.MapList("faults");
  if (items.size() > static_cast<std::size_t>(kMaxFaults))
    top.Fail("faults", std::to_string(items.size()) + " entries; at most " + std::to_string(kMaxFaults));
  std::vector<Fault> out;
  for (const YamlMap& m : items) out.push_back(ReadFault(m, duration_s));
  return out;
}

FaultSchedule::FaultSchedule(std::vector<Fault> faults, double latency_s) : faults_(std::move(faults)), latency_s_(latency_s) {}

bool FaultSchedule::Stopped(FaultProcess p, double t) const {
  for (const Fault& f : faults_)
    if (f.process == p && (f.type == FaultType::kKill || f.type == FaultType::kStall) && f.Active(t)) return true;
  return false;
}

bool FaultSchedule::Killed(FaultProcess p, double t) const {
  for (const Fault& f : faults_)
    if (f.process == p && f.type == FaultType::kKill && f.Active(t)) return true;
  return false;
}

bool FaultSchedule::Dropped(FaultStream s, double t) const {
  for (const Fault& f : faults_)
    if (f.stream == s && f.type == FaultType::kDrop && f.Active(t)) return true;
  return false;
}

bool FaultSchedule::NanCommand(double t) const { return Nan(FaultStream::kCommand, t); }
bool FaultSchedule::NanEstimate(double t) const { return Nan(FaultStream::kEstimate, t); }

bool FaultSchedule::Nan(FaultStream s, double t) const {
  for (const Fault& f : faults_)
    if (f.type == FaultType::kNan && f.stream == s && t >= f.t_s - 1e-12 && t <= f.t_s + f.duration_s + 1e-12) return true;
  return false;
}

double FaultSchedule::SensorDelayS(double t) const {
  double d = latency_s_;
  for (const Fault& f : faults_)
    if (f.type == FaultType::kDelay && f.Active(t)) d = std::max(d, f.delay_s);
  return d;
}

double FaultSchedule::MaxSensorDelayS() const {
  double d = latency_s_;
  for (const Fault& f : faults_)
    if (f.type == FaultType::kDelay) d = std::max(d, f.delay_s);
  return d;
}

bool FaultSchedule::Has(FaultStream s) const {
  return std::any_of(faults_.begin(), faults_.end(), [s](const Fault& f) { return f.stream == s; });
}

bool FaultSchedule::Has(FaultProcess p) const {
  return std::any_of(faults_.begin(), faults_.end(), [p](const Fault& f) { return f.process == p; });
}

}  // namespace alphred

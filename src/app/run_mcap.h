// DIR/run.mcap of `alphred run`: the run as an MCAP file that Foxglove opens (3D, plot and
// table panels), built after the run from what it kept (the log buffer's rows, the plan
// records, the scenario's terrain, the robot model's kinematics), so nothing is added to the
// control cycle. Channels, topics, schemas and fields: docs/log_format.md "run.mcap".
// Message log times are simulated time (ns from the run's start), so the same scenario and
// seed give the same messages. Offline: allocates, does I/O.
#pragma once

#include <string>
#include <vector>

#include "record/mcap_writer.h"
#include "runtime/plan_record_io.h"
#include "runtime/simulation.h"

namespace alphred::app {

// Writes `path` atomically (PATH.tmp, then rename). `plans`: the run's plans in the world
// frame (WritePlanRecords' result; empty without a planner). False with `error` set on an
// I/O failure.
bool WriteRunMcap(const Simulation& sim, const std::vector<PlanRecordW>& plans, const std::string& path,
                  std::string* error, const record::McapWriterOptions& options = {});

}  // namespace alphred::app

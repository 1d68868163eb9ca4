// summary.json `safety_trips` entries of the teleop rules (teleop/teleop_safety.h), for
// `serve --teleop` and for `run` with teleop faults (teleop/teleop_timeline_source.h).
#pragma once

#include "core/json.h"
#include "teleop/teleop_safety.h"

namespace alphred::app {

// Appends {t_s, kind, detail} for each kept trip to `trips` (a JSON array).
void AppendTeleopTrips(const teleop::TeleopSafety& safety, Json* trips);

}  // namespace alphred::app

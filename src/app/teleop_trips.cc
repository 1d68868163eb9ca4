#include "app/teleop_trips.h"

#include <algorithm>
#include <string>

namespace alphred::app {

void AppendTeleopTrips(const teleop::TeleopSafety& safety, Json* trips) {
  for (std::size_t i = 0; i < std::min(safety.trips(), teleop::TeleopSafety::kMaxTrips); ++i) {
    const teleop::SafetyTrip& t = safety.trip(i);
    trips->push_back({{"t_s", t.t_s}, {"kind", teleop::ToString(t.kind)},
                      {"detail", std::string("teleop: from ") + teleop::ToString(t.from)}});
  }
}

}  // namespace alphred::app

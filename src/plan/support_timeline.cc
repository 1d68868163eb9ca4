#include "plan/support_timeline.h"

#include "plan/segment_basis.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace alphred::plan {
namespace {

constexpr double kEventMerge_s = 1e-9;
constexpr double kMinLever_m = 0.05;

// Events per foot: liftoff and touchdown of every step.
constexpr int kMaxEvents = 2 * kNumLimbs * kMaxStepsPerFoot;

}  // namespace

const char* ToString(TimelineStatus status) {
  switch (status) {
    case TimelineStatus::kOk: return "ok";
    case TimelineStatus::kTooManySegments: return "too_many_segments";
    case TimelineStatus::kBadHeight: return "bad_height";
  }
  return "?";
}

bool FootInContact(const FootSchedule& foot, double t) {
  for (int i = 0; i < foot.num_steps; ++i) {
    if (t > foot.steps[i].liftoff_s && t < foot.steps[i].touchdown_s) return false;
  }
  return true;
}

int FootholdIndex(const FootSchedule& foot, double t) {
  int index = 0;
  for (int i = 0; i < foot.num_steps; ++i) {
    if (t >= foot.steps[i].touchdown_s) index = i + 1;
  }
  return index;
}

HeightSample HeightAt(const HeightKnot* knots, int num_knots, double t) {
  HeightSample h;
  if (num_knots == 0) return h;
  if (t <= knots[0].t_s) {
    h.z_m = knots[0].z_m;
    return h;
  }
  for (int i = 1; i < num_knots; ++i) {
    if (t < knots[i].t_s) {
      const double T = knots[i].t_s - knots[i - 1].t_s;
      const double dz = knots[i].z_m - knots[i - 1].z_m;
      const double sdot = 2.0 * std::numbers::pi / T;
      const double s = sdot * (t - knots[i - 1].t_s);
      h.z_m = knots[i - 1].z_m + dz * (s - std::sin(s)) / (2.0 * std::numbers::pi);
      h.zd_mps = dz * (1.0 - std::cos(s)) / T;
      h.zdd_mps2 = dz * std::sin(s) * sdot / T;
      return h;
    }
  }
  h.z_m = knots[num_knots - 1].z_m;
  return h;
}

TimelineStatus BuildSupportTimeline(const PlanProblem& pb, SupportTimeline* tl) {
  const double T = pb.duration_s;
  // Contact events inside (0, T), sorted and merged.
  std::array<double, kMaxEvents> events{};
  int ne = 0;
  for (const FootSchedule& f : pb.feet) {
    for (int i = 0; i < f.num_steps; ++i) {
      for (double t : {f.steps[i].liftoff_s, f.steps[i].touchdown_s}) {
        if (t > kEventMerge_s && t < T - kEventMerge_s) events[ne++] = t;
      }
    }
  }
  std::sort(events.begin(), events.begin() + ne);
  ne = static_cast<int>(std::unique(events.begin(), events.begin() + ne,
                                    [](double a, double b) { return b - a < kEventMerge_s; }) -
                        events.begin());

  // Breakpoints: events plus the grid, walking forward.
  tl->num_segments = 0;
  double t = 0.0;
  int next_event = 0;
  while (t < T - kEventMerge_s) {
    while (next_event < ne && events[next_event] <= t + kEventMerge_s) ++next_event;
    double end = t + pb.segment_s;
    // An event before the grid point ends the segment there; one just past it stretches the
    // segment to it rather than leave a sliver.
    if (next_event < ne && events[next_event] < end + 0.3 * pb.segment_s) end = events[next_event];
    bool event_after_end = false;
    for (int e = next_event; e < ne; ++e) event_after_end |= events[e] > end + kEventMerge_s;
    if (end > T || (T - end < 0.3 * pb.segment_s && !event_after_end)) end = T;
    if (tl->num_segments == kMaxPlanSegments) return TimelineStatus::kTooManySegments;
    Segment& s = tl->segments[tl->num_segments++];
    s.t0_s = t;
    s.duration_s = end - t;
    t = end;
  }

  // Height knots D (3.22): one per distinct touchdown time.
  tl->num_knots = 0;
  tl->knots[tl->num_knots++] = {0.0, pb.z0_P_m};
  std::array<double, kMaxEvents> touchdowns{};
  int nt = 0;
  for (const FootSchedule& f : pb.feet) {
    for (int i = 0; i < f.num_steps; ++i) {
      const double td = f.steps[i].touchdown_s;
      if (td > kEventMerge_s && td <= T + kEventMerge_s) touchdowns[nt++] = td;
    }
  }
  std::sort(touchdowns.begin(), touchdowns.begin() + nt);
  nt = static_cast<int>(std::unique(touchdowns.begin(), touchdowns.begin() + nt,
                                    [](double a, double b) { return b - a < kEventMerge_s; }) -
                        touchdowns.begin());
  for (int i = 0; i < nt; ++i) {
    const double after = touchdowns[i] + 1e-6;
    double sum = 0.0;
    int count = 0;
    for (const FootSchedule& f : pb.feet) {
      if (!FootInContact(f, after)) continue;
      sum += f.Foothold(FootholdIndex(f, after)).z();
      ++count;
    }
    if (count == 0) continue;   // a flight phase starts: keep the height
    tl->knots[tl->num_knots++] = {touchdowns[i], pb.com_height_m + sum / count};
  }

  // Per-segment contacts, loads, CoP height and omega^2.
  for (int k = 0; k < tl->num_segments; ++k) {
    Segment& s = tl->segments[k];
    const double mid = s.t0_s + 0.5 * s.duration_s;
    s.num_contacts = 0;
    double z_sum = 0.0;
    for (int j = 0; j < kNumLimbs; ++j) {
      const FootSchedule& f = pb.feet[j];
      s.contact[j] = FootInContact(f, mid);
      s.foothold[j] = FootholdIndex(f, mid);
      if (s.contact[j]) {
        ++s.num_contacts;
        z_sum += f.Foothold(s.foothold[j]).z();
      }
    }
    for (int j = 0; j < kNumLimbs; ++j) {
      s.lambda_star[j] = s.contact[j] ? 1.0 / s.num_contacts : 0.0;
    }
    s.z_cop_m = s.num_contacts > 0 ? z_sum / s.num_contacts : 0.0;
    const std::array<double, 3> tc = CollocationTimes(s.duration_s);
    for (int c = 0; c < 3; ++c) {
      if (s.num_contacts == 0) {
        s.omega2[c] = 0.0;
        continue;
      }
      // z, z' and z'' are continuous (the cycloid's z'' is 0 at the knots): evaluate anywhere.
      const HeightSample h = tl->Height(s.t0_s + tc[c]);
      const double lever = h.z_m - s.z_cop_m;
      const double accel = kGravity + h.zdd_mps2;
      if (lever < kMinLever_m || accel <= 0.0) return TimelineStatus::kBadHeight;
      s.omega2[c] = accel / lever;
    }
  }
  return TimelineStatus::kOk;
}

}  // namespace alphred::plan

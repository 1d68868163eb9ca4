// `alphred bench plan`: the CoM planners on a recorded sequence of stitched plans (D 3.4.3.2).
//
// Recording: an 8-step (2 per foot) 0.25/0.25 s trot at 0.3 m/s is planned by the NLP plan
// after plan, each stitched at the previous plan's t_s1 in a new local frame (NextGaitSpec),
// with first-step alphas drawn from [0, 0.9] (seeded) as a vision adjuster would score flat
// ground. Every case then replays the same recorded problems:
//   zmp_qp     the ZMP QP of D 3.2 on the problem's target footholds (our dense IPM); also
//              on pace plans (0.05 s four-foot transitions, 0 .. 0.3 m/s), where rows bind
//   nlp cold   the NLP of D 3.4 from the straight-line start
//   nlp warm   the NLP warm-started from the previous plan moved into the new frame
// Then the vision cases, on the depth frames of a closed-loop run of `perception_scenario`
// (default scenarios/perception_trot.yaml, the recording of `alphred bench perception`):
//   map_update  one depth frame fused into the elevation map (perception/elevation_map.h)
//   adjust      the vision adjustment of a plan's 8 footholds (perception/foothold_adjuster.h)
// Cases are rows of a table (`cases` in BenchPlan(), bench_plan.cc): add one with a name,
// its parameters and a function that solves one recorded problem.
#pragma once

#include <string>

#include "core/json.h"

namespace alphred::app {

struct BenchPlanOptions {
  int plans = 100;       // recorded stitched plans
  int repeats = 3;       // each case times every plan (and every depth frame) this many times
  std::string perception_scenario;   // with a camera: block; empty: no vision cases
  bool quiet = false;
};

int BenchPlan(const BenchPlanOptions& options, Json* cases);

}  // namespace alphred::app

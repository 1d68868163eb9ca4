// What `alphred serve --view NAME` publishes for `alphred view SCENARIO --attach NAME` (issue 14
// item 6): the simulation's generalized positions each HAL tick, over shared memory (the topic
// /alphred.<NAME>.view_state, ipc/shm_topic.h: one writer, the viewer never blocks serve). The
// viewer builds the same scenario's model, copies qpos in and draws; it steps nothing itself.
#pragma once

#include <array>
#include <cstdint>

namespace alphred::app {

inline constexpr int kMaxViewQpos = 256;            // the robot, its casters and packages
inline constexpr std::uint32_t kViewStateLayout = 1;  // bump with ViewState

struct ViewState {
  std::uint32_t nq = 0;   // mjModel::nq of the served scenario (the viewer checks its own)
  double t_s = 0.0;       // simulated time
  std::array<double, kMaxViewQpos> qpos{};
};

}  // namespace alphred::app

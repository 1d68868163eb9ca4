#include "app/view_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "app/view_state.h"
#include "core/config_error.h"
#include "ipc/shm_topic.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"
#if ALPHRED_HAVE_VIEWER
#include "render/viewer.h"
#endif

namespace alphred::app {
namespace {

const char* kHelp =
    "Runs the scenario in real time in the MuJoCo viewer (needs a display; GLFW). Mouse:\n"
    "left drag rotates, right drag pans, scroll zooms; space pauses; F toggles the\n"
    "camera's following the robot (on unless --fixed-camera); Esc quits.\n"
    "With --attach NAME it runs nothing itself: it shows the robot of a running\n"
    "`alphred serve SCENARIO --view NAME` (the same scenario), live, until Esc.\n";

struct ViewOptions {
  std::string scenario;
  std::string attach;   // the serve's --view NAME
  double attach_timeout_s = 30.0;
  bool fixed_camera = false;   // the camera stays where the robot started
};

int View(const ViewOptions& o) {
  const std::string& path = o.scenario;
  std::unique_ptr<Simulation> sim;
  try {
    sim = std::make_unique<Simulation>(LoadScenario(path));
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "alphred view: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "alphred view: %s: %s\n", path.c_str(), e.what());
    return 1;
  }
#if ALPHRED_HAVE_VIEWER
  sim::MujocoRobot& robot = sim->robot();
  // Simulated time follows the wall clock from `anchor`, re-anchored after a pause.
  using Clock = std::chrono::steady_clock;
  Clock::time_point anchor = Clock::now();
  double anchor_sim_s = sim->time_s();
  render::ViewerOptions options;
  options.title = "alphred: " + sim->scenario().name;
  options.follow_body = !o.fixed_camera;
  options.on_pause = [&](bool paused) {
    if (!paused) {
      anchor = Clock::now();
      anchor_sim_s = sim->time_s();
    }
  };
  if (!o.attach.empty()) {   // another process simulates: copy its state in and draw
    std::unique_ptr<ipc::ShmReader<ViewState>> in;
    try {
      in = std::make_unique<ipc::ShmReader<ViewState>>(ipc::TopicName(o.attach, "view_state"), kViewStateLayout,
                                                       o.attach_timeout_s, "ViewState");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "alphred view: --attach %s: %s\n", o.attach.c_str(), e.what());
      return 1;
    }
    const mjModel* m = robot.model();
    auto state = std::make_unique<ViewState>();
    options.title += " (attached to " + o.attach + ")";
    std::uint64_t seen = 0;
    double last_print = -1.0;
    return render::RunViewer(const_cast<mjModel*>(m), robot.data(), [&](mjData* d) {
      std::uint64_t count = 0;
      if (in->Read(state.get(), nullptr, &count) != ipc::ReadStatus::kOk || count == seen) return true;
      seen = count;
      if (state->nq != static_cast<std::uint32_t>(m->nq)) {
        std::fprintf(stderr, "alphred view: --attach %s: the served model has %u positions, %s has %d (another scenario?)\n",
                     o.attach.c_str(), state->nq, path.c_str(), m->nq);
        return false;
      }
      std::copy(state->qpos.begin(), state->qpos.begin() + m->nq, d->qpos);
      d->time = state->t_s;
      mj_forward(m, d);
      if (state->t_s >= last_print + 0.25) {   // what the viewer shows, for a person or a test
        std::printf("attached to %s: t = %.3f s, base x %.3f m, y %.3f m\n", o.attach.c_str(), state->t_s,
                    d->qpos[0], d->qpos[1]);
        std::fflush(stdout);
        last_print = state->t_s;
      }
      return true;
    }, options);
  }
  return render::RunViewer(const_cast<mjModel*>(robot.model()), robot.data(), [&](mjData*) {
    const double target = anchor_sim_s + std::chrono::duration<double>(Clock::now() - anchor).count();
    while (!sim->Done() && sim->time_s() < target) sim->Tick();
    return !sim->Done();
  }, options);
#else
  std::fputs("alphred view: this build has no viewer (GLFW 3 and OpenGL were not found; "
             "install libglfw3-dev and rebuild)\n", stderr);
  return 1;
#endif
}

}  // namespace

CommandRunner SetUpViewCommand(Arguments& sub) {
  auto o = std::make_shared<ViewOptions>();
  sub.Option("scenario", o->scenario, "the scenario file").Required().TypeName("FILE.yaml");
  sub.Option("--attach", o->attach, "show a running `alphred serve SCENARIO --view NAME` instead").TypeName("NAME");
  sub.Option("--attach-timeout", o->attach_timeout_s, "wait this long for the serve to publish")
      .TypeName("S")
      .Check(ValueCheck::PositiveNumber());
  sub.Flag("--fixed-camera", o->fixed_camera, "the camera stays where the robot started (F toggles following)");
  sub.Footer(kHelp);
  return [o] { return View(*o); };
}

}  // namespace alphred::app

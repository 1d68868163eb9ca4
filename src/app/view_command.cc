#include "app/view_command.h"

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "core/config_error.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"
#if ALPHRED_HAVE_VIEWER
#include "render/viewer.h"
#endif

namespace alphred::app {
namespace {

const char* kHelp =
    "Runs the scenario in real time in the MuJoCo viewer (needs a display; GLFW). Mouse:\n"
    "left drag rotates, right drag pans, scroll zooms; space pauses; Esc quits.\n";

int View(const std::string& path) {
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
  options.on_pause = [&](bool paused) {
    if (!paused) {
      anchor = Clock::now();
      anchor_sim_s = sim->time_s();
    }
  };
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

CommandRunner SetUpViewCommand(CLI::App& sub) {
  auto path = std::make_shared<std::string>();
  sub.add_option("scenario", *path, "the scenario file")->required()->type_name("FILE.yaml");
  sub.footer(kHelp);
  return [path] { return View(*path); };
}

}  // namespace alphred::app

// A minimal interactive MuJoCo viewer in a GLFW window (`alphred view`).
//
// Mouse: left drag rotates the camera, right drag pans it, middle drag or the wheel zooms;
// with Shift the drags act in the horizontal plane. Space pauses and resumes, Backspace resets
// (only when ViewerOptions::reset is given), F toggles following the body, Esc or closing the
// window quits.
//
// Needs a display (X11 DISPLAY or WAYLAND_DISPLAY). MuJoCo binds its GL functions once per
// process, so do not use an OffscreenRenderer in the same process before or after the viewer.
#pragma once

#include <functional>
#include <string>

#include <mujoco/mujoco.h>

namespace alphred::render {

struct ViewerOptions {
  std::string title = "alphred";
  int width_px = 1280;
  int height_px = 800;
  // Body the free camera initially looks at (by name); unknown or empty: the model's centre.
  std::string look_at_body = "body";
  // The camera follows that body's horizontal motion (a walk, a roll on the casters leaves a
  // fixed camera's picture within metres); a pan or zoom by the mouse is kept as an offset.
  // F toggles it while the window is open.
  bool follow_body = true;
  // Called on Backspace to put d back to the scenario's initial state; then mj_forward runs.
  std::function<void(mjData*)> reset;
  // Called with true when the user pauses and false when they resume: the step callback is
  // not called while paused, so a caller that maps wall time to simulated time re-anchors its
  // clock on resume instead of racing to catch up.
  std::function<void(bool paused)> on_pause;
};

// Opens a window and, every frame until the user quits, calls step_to_wall_time(d) (unless
// paused), which advances the simulation to the current wall-clock time and returns false to
// end the session (scenario over or failed); then draws d. Returns 0 after a normal end and 1,
// with a one-line message on stderr, when no display is available or no window or GL
// context can be made. Never exits the process.
int RunViewer(mjModel* m, mjData* d, std::function<bool(mjData*)> step_to_wall_time,
              const ViewerOptions& options = {});

}  // namespace alphred::render

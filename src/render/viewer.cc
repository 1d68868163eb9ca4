#include "render/viewer.h"

#include <GLFW/glfw3.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace alphred::render {
namespace {

struct ViewerState {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  const ViewerOptions* options = nullptr;
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  bool paused = false;
  bool follow = false;
  int follow_body_id = -1;
  double followed_xy[2] = {0.0, 0.0};   // the body's world x, y (m) when the camera last moved with it
  bool left = false;
  bool middle = false;
  bool right = false;
  double last_x = 0.0;
  double last_y = 0.0;
};

ViewerState* State(GLFWwindow* window) {
  return static_cast<ViewerState*>(glfwGetWindowUserPointer(window));
}

void OnKey(GLFWwindow* window, int key, int /*scancode*/, int action, int /*mods*/) {
  if (action != GLFW_PRESS) return;
  ViewerState* s = State(window);
  switch (key) {
    case GLFW_KEY_ESCAPE:
      glfwSetWindowShouldClose(window, GLFW_TRUE);
      break;
    case GLFW_KEY_SPACE:
      s->paused = !s->paused;
      if (s->options->on_pause) s->options->on_pause(s->paused);
      break;
    case GLFW_KEY_F:
      s->follow = !s->follow && s->follow_body_id >= 0;
      break;
    case GLFW_KEY_BACKSPACE:
      if (s->options->reset) {
        s->options->reset(s->d);
        mj_forward(s->m, s->d);
      }
      break;
    default:
      break;
  }
}

void OnButton(GLFWwindow* window, int /*button*/, int /*action*/, int /*mods*/) {
  ViewerState* s = State(window);
  s->left = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  s->middle = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  s->right = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  glfwGetCursorPos(window, &s->last_x, &s->last_y);
}

void OnCursor(GLFWwindow* window, double x, double y) {
  ViewerState* s = State(window);
  const double dx = x - s->last_x;
  const double dy = y - s->last_y;
  s->last_x = x;
  s->last_y = y;
  if (!s->left && !s->middle && !s->right) return;
  const bool shift = glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                     glfwGetKey(window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  mjtMouse action = mjMOUSE_ZOOM;
  if (s->right) {
    action = shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V;
  } else if (s->left) {
    action = shift ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V;
  }
  int width = 0;
  int height = 0;
  glfwGetWindowSize(window, &width, &height);
  if (height <= 0) return;
  // mjv_moveCamera expects displacements relative to the window height.
  mjv_moveCamera(s->m, action, dx / height, dy / height, &s->scene, &s->camera);
}

void OnScroll(GLFWwindow* window, double /*x_offset*/, double y_offset) {
  ViewerState* s = State(window);
  mjv_moveCamera(s->m, mjMOUSE_ZOOM, 0.0, -0.05 * y_offset, &s->scene, &s->camera);
}

void PrintGlfwError(int code, const char* description) {
  std::fprintf(stderr, "alphred view: GLFW error %d: %s\n", code, description);
}

[[noreturn]] void ThrowMujocoError(const char* msg) {
  throw std::runtime_error(std::string("MuJoCo: ") + msg);
}

bool HasDisplay() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (x11 != nullptr && *x11 != '\0') || (wayland != nullptr && *wayland != '\0');
}

// Moves the camera's look-at point by the followed body's horizontal displacement since the
// last frame: the view keeps the user's pan, rotation and zoom, the height stays.
void FollowBody(ViewerState* s) {
  const int body = s->follow_body_id;
  if (body < 0) return;
  const double* xy = s->d->xpos + 3 * body;
  if (s->follow) {
    s->camera.lookat[0] += xy[0] - s->followed_xy[0];
    s->camera.lookat[1] += xy[1] - s->followed_xy[1];
  }
  s->followed_xy[0] = xy[0];
  s->followed_xy[1] = xy[1];
}

}  // namespace

int RunViewer(mjModel* m, mjData* d, std::function<bool(mjData*)> step_to_wall_time,
              const ViewerOptions& options) {
  // Checked before glfwInit: some GLFW builds abort instead of failing without a display.
  if (!HasDisplay()) {
    std::fprintf(stderr,
                 "alphred view: no display (DISPLAY and WAYLAND_DISPLAY are unset); "
                 "use `alphred run --video` to render a video offscreen instead\n");
    return 1;
  }
  if (m == nullptr || d == nullptr || !step_to_wall_time) {
    std::fprintf(stderr, "alphred view: model, data and step callback are required\n");
    return 1;
  }
  glfwSetErrorCallback(PrintGlfwError);
  if (glfwInit() != GLFW_TRUE) {
    std::fprintf(stderr, "alphred view: cannot connect to the display (glfwInit failed)\n");
    return 1;
  }
  glfwWindowHint(GLFW_SAMPLES, 4);
  GLFWwindow* window = glfwCreateWindow(options.width_px, options.height_px,
                                        options.title.c_str(), nullptr, nullptr);
  if (window == nullptr) {
    std::fprintf(stderr, "alphred view: cannot open an OpenGL window on this display\n");
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);

  ViewerState state;
  state.m = m;
  state.d = d;
  state.options = &options;
  mjv_defaultCamera(&state.camera);
  mjv_defaultOption(&state.option);
  mjv_defaultScene(&state.scene);
  mjrContext context;
  mjr_defaultContext(&context);

  // MuJoCo's default error handler would wait on stdin; report and return instead.
  void (*previous_handler)(const char*) = mju_user_error;
  if (previous_handler == nullptr) mju_user_error = ThrowMujocoError;
  int code = 0;
  try {
    mjv_makeScene(m, &state.scene, 4000);
    mjr_makeContext(m, &context, mjFONTSCALE_150);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "alphred view: cannot set up rendering: %s\n", e.what());
    code = 1;
  }
  mju_user_error = previous_handler;

  if (code == 0) {
    state.camera.type = mjCAMERA_FREE;
    state.camera.distance = 2.5;
    state.camera.azimuth = 135.0;
    state.camera.elevation = -20.0;
    const int body =
        options.look_at_body.empty() ? -1 : mj_name2id(m, mjOBJ_BODY, options.look_at_body.c_str());
    mj_forward(m, d);
    for (int i = 0; i < 3; ++i) {
      state.camera.lookat[i] = body >= 0 ? d->xpos[3 * body + i] : m->stat.center[i];
    }
    state.follow_body_id = body;
    state.follow = options.follow_body && body >= 0;
    FollowBody(&state);
    glfwSetWindowUserPointer(window, &state);
    glfwSetKeyCallback(window, OnKey);
    glfwSetMouseButtonCallback(window, OnButton);
    glfwSetCursorPosCallback(window, OnCursor);
    glfwSetScrollCallback(window, OnScroll);

    while (glfwWindowShouldClose(window) == GLFW_FALSE) {
      if (!state.paused && !step_to_wall_time(d)) break;
      FollowBody(&state);
      mjrRect viewport = {0, 0, 0, 0};
      glfwGetFramebufferSize(window, &viewport.width, &viewport.height);
      mjv_updateScene(m, d, &state.option, nullptr, &state.camera, mjCAT_ALL, &state.scene);
      mjr_render(viewport, &state.scene, &context);
      glfwSwapBuffers(window);
      glfwPollEvents();
    }
  }

  mjr_freeContext(&context);
  mjv_freeScene(&state.scene);
  glfwDestroyWindow(window);
  glfwTerminate();
  return code;
}

}  // namespace alphred::render

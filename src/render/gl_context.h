// A headless OpenGL context made current on the calling thread, from OSMesa or surfaceless EGL.
// Internal to the render module: OffscreenRenderer is the public face.
#pragma once

#include <memory>

#include "render/offscreen_renderer.h"

namespace alphred::render {

class GlContext {
 public:
  virtual ~GlContext() = default;
  // Makes the context current on this thread; false if the platform refused.
  virtual bool MakeCurrent() = 0;
  virtual GlBackend backend() const = 0;

  // Creates a context for `requested` (kAuto: MUJOCO_GL, else OSMesa, else EGL) and makes it
  // current. Throws std::runtime_error listing why each backend tried failed, and
  // std::invalid_argument for a MUJOCO_GL value that names no backend.
  static std::unique_ptr<GlContext> Create(GlBackend requested, int width, int height);

  // Called once mjr_makeContext has succeeded: from then on MuJoCo's GL function pointers
  // belong to this backend for the rest of the process.
  static void BindProcessBackend(GlBackend backend);
};

}  // namespace alphred::render

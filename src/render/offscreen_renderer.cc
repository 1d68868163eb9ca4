#include "render/offscreen_renderer.h"

#include <cstring>
#include <stdexcept>
#include <string>

#include "render/gl_context.h"

namespace alphred::render {
namespace {

// MuJoCo's default error handler prints and waits for Enter, which hangs a headless run. While
// the render context is made, a handler that throws is installed if the application has none,
// so a GL failure becomes the std::runtime_error the constructor documents.
[[noreturn]] void ThrowMujocoError(const char* msg) {
  throw std::runtime_error(std::string("OffscreenRenderer: MuJoCo: ") + msg);
}

class ScopedErrorHandler {
 public:
  ScopedErrorHandler() : previous_(mju_user_error) {
    if (previous_ == nullptr) mju_user_error = ThrowMujocoError;
  }
  ~ScopedErrorHandler() { mju_user_error = previous_; }
  ScopedErrorHandler(const ScopedErrorHandler&) = delete;
  ScopedErrorHandler& operator=(const ScopedErrorHandler&) = delete;

 private:
  void (*previous_)(const char*);
};

void ApplyCamera(const mjModel* m, const TrackingCamera& spec, mjvCamera* cam) {
  const int body = mj_name2id(m, mjOBJ_BODY, spec.body.c_str());
  if (body < 0) {
    throw std::invalid_argument("OffscreenRenderer: camera.body '" + spec.body +
                                "' is not a body of the model");
  }
  if (!(spec.distance_m > 0.0)) {
    throw std::invalid_argument("OffscreenRenderer: camera.distance_m must be > 0, got " +
                                std::to_string(spec.distance_m));
  }
  cam->type = mjCAMERA_TRACKING;
  cam->trackbodyid = body;
  cam->fixedcamid = -1;
  cam->distance = spec.distance_m;
  cam->azimuth = spec.azimuth_deg;
  cam->elevation = spec.elevation_deg;
}

}  // namespace

std::string_view to_string(GlBackend backend) {
  switch (backend) {
    case GlBackend::kAuto:
      return "auto";
    case GlBackend::kOsmesa:
      return "osmesa";
    case GlBackend::kEgl:
      return "egl";
  }
  return "unknown";
}

GlBackend ParseGlBackend(std::string_view name) {
  for (GlBackend b : {GlBackend::kAuto, GlBackend::kOsmesa, GlBackend::kEgl}) {
    if (name == to_string(b)) return b;
  }
  throw std::invalid_argument("unknown GL backend '" + std::string(name) +
                              "' (expected auto, osmesa or egl)");
}

OffscreenRenderer::OffscreenRenderer(const mjModel* m, int width, int height,
                                     RendererOptions options)
    : model_(m), width_(width), height_(height) {
  if (m == nullptr) throw std::invalid_argument("OffscreenRenderer: model is null");
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("OffscreenRenderer: image size must be positive, got " +
                                std::to_string(width) + "x" + std::to_string(height));
  }
  // MuJoCo silently shrinks the viewport to its offscreen buffer, which would return a frame
  // with garbage outside the drawn corner; refuse instead and say what to change.
  if (m->vis.global.offwidth < width || m->vis.global.offheight < height) {
    throw std::invalid_argument(
        "OffscreenRenderer: requested " + std::to_string(width) + "x" + std::to_string(height) +
        " but the model's offscreen buffer is " + std::to_string(m->vis.global.offwidth) + "x" +
        std::to_string(m->vis.global.offheight) + "; set <visual><global offwidth=\"" +
        std::to_string(width) + "\" offheight=\"" + std::to_string(height) +
        "\"/></visual> (or larger) in the model");
  }
  if (options.max_geoms <= 0) {
    throw std::invalid_argument("OffscreenRenderer: max_geoms must be positive, got " +
                                std::to_string(options.max_geoms));
  }

  mjv_defaultScene(&scene_);
  mjr_defaultContext(&context_);
  mjv_defaultOption(&option_);
  mjv_defaultCamera(&camera_);
  ApplyCamera(m, options.camera, &camera_);

  gl_ = GlContext::Create(options.backend, width, height);
  {
    ScopedErrorHandler handler;
    mjv_makeScene(m, &scene_, options.max_geoms);
    try {
      mjr_makeContext(m, &context_, mjFONTSCALE_100);
    } catch (...) {
      mjv_freeScene(&scene_);
      throw;
    }
  }
  GlContext::BindProcessBackend(gl_->backend());
  if (context_.offWidth < width || context_.offHeight < height) {
    const std::string got =
        std::to_string(context_.offWidth) + "x" + std::to_string(context_.offHeight);
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    throw std::runtime_error("OffscreenRenderer: the GL driver gave an offscreen buffer of " +
                             got + ", smaller than the requested " + std::to_string(width) +
                             "x" + std::to_string(height));
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  bottom_up_.resize(static_cast<std::size_t>(width) * height * 3);
  rgb_.resize(bottom_up_.size());
}

OffscreenRenderer::~OffscreenRenderer() {
  // The GL objects must be deleted while their context is current.
  gl_->MakeCurrent();
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

GlBackend OffscreenRenderer::backend() const { return gl_->backend(); }

void OffscreenRenderer::SetCamera(const TrackingCamera& camera) {
  ApplyCamera(model_, camera, &camera_);
}

const std::uint8_t* OffscreenRenderer::Render(const mjData* d) {
  // Another renderer may have made its own context current on this thread since the last call.
  if (!gl_->MakeCurrent()) return nullptr;
  // MuJoCo's tracking camera eases its look-at point towards the body (a low-pass filter
  // meant for interactive viewing), so after a jump, or in the first frame, it would lag. The
  // video is meant to keep the robot centred: start each frame on the target already.
  const int body = camera_.trackbodyid;
  for (int i = 0; i < 3; ++i) camera_.lookat[i] = d->subtree_com[3 * body + i];
  // MuJoCo 2.2.2 declares the data non-const here although building the scene only reads it.
  mjv_updateScene(model_, const_cast<mjData*>(d), &option_, nullptr, &camera_, mjCAT_ALL,
                  &scene_);
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  mjr_render(viewport, &scene_, &context_);
  mjr_readPixels(bottom_up_.data(), nullptr, viewport, &context_);
  // OpenGL's origin is the bottom-left corner; images (and ffmpeg's rawvideo) start at the top.
  const std::size_t row = static_cast<std::size_t>(width_) * 3;
  for (int y = 0; y < height_; ++y) {
    std::memcpy(rgb_.data() + static_cast<std::size_t>(y) * row,
                bottom_up_.data() + static_cast<std::size_t>(height_ - 1 - y) * row, row);
  }
  return rgb_.data();
}

}  // namespace alphred::render

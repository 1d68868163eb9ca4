// Offscreen rendering of a MuJoCo model on the CPU, for `alphred run --video` and for tests.
//
// No display and no GPU are needed: the GL context comes from OSMesa (Mesa's software
// rasteriser, llvmpipe) or from EGL on Mesa's surfaceless platform. MuJoCo draws into its own
// offscreen framebuffer, whose size is fixed by the model:
//
//   <visual><global offwidth="W" offheight="H"/></visual>
//
// must be at least the requested image size (MuJoCo's default is 640 x 480). The robot MJCF
// does not set it; the arena XML that composes floor, terrain and robot does. The constructor
// checks it and says which attribute to raise.
//
// Backend choice: RendererOptions::backend, else the environment variable MUJOCO_GL
// (`osmesa` or `egl`, the variable MuJoCo's own Python bindings read), else OSMesa with EGL
// as the fallback. MuJoCo binds its GL entry points once per process, so every renderer in a
// process uses the backend the first one chose; asking for another one throws.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <mujoco/mujoco.h>

namespace alphred::render {

enum class GlBackend {
  kAuto,    // MUJOCO_GL if set, else OSMesa, else EGL
  kOsmesa,  // libOSMesa (Mesa software rendering)
  kEgl,     // libEGL on the surfaceless platform (EGL_MESA_platform_surfaceless)
};

std::string_view to_string(GlBackend backend);
// Accepts "auto", "osmesa", "egl"; throws std::invalid_argument naming the value otherwise.
GlBackend ParseGlBackend(std::string_view name);

// A camera that looks at the centre of mass of a body's subtree and keeps a fixed distance,
// azimuth and elevation in the world frame W, so the robot stays in the middle of the frame
// while it walks.
struct TrackingCamera {
  std::string body = "body";   // name of the tracked body; must exist in the model
  double distance_m = 2.0;     // camera to look-at point, m (> 0)
  double azimuth_deg = 135.0;  // about +z_W, measured from +x_W, degrees
  double elevation_deg = -20;  // negative looks down on the robot, degrees
};

struct RendererOptions {
  GlBackend backend = GlBackend::kAuto;
  TrackingCamera camera;
  // Capacity of the abstract scene (mjvScene); geoms beyond it are not drawn. Random-block
  // terrain adds one geom per block, so raise this for large block fields.
  int max_geoms = 4000;
};

class GlContext;

class OffscreenRenderer {
 public:
  // Allocates the GL context, scene and MuJoCo render context. m must outlive the renderer.
  // Throws std::invalid_argument for a bad size, an unknown tracked body or a model whose
  // offscreen buffer is smaller than width x height, and std::runtime_error when no GL
  // context can be created (the message lists what each backend reported).
  OffscreenRenderer(const mjModel* m, int width, int height, RendererOptions options = {});
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Draws d as seen by the tracking camera and returns width * height * 3 bytes of RGB, row
  // by row from the top of the image (mjr_readPixels' bottom-up rows are flipped here). The
  // buffer is owned by the renderer and overwritten by the next call. d must belong to the
  // model given to the constructor and be forwarded (mj_forward or mj_step) already.
  // The camera is put on the tracked subtree's centre of mass every frame (MuJoCo's own
  // tracking eases towards it and would lag). Returns nullptr, the one failure, if the GL
  // context cannot be made current on this thread. Allocates nothing after construction.
  const std::uint8_t* Render(const mjData* d);

  // Changes the view; throws std::invalid_argument for an unknown body or distance <= 0.
  void SetCamera(const TrackingCamera& camera);

  int width() const { return width_; }
  int height() const { return height_; }
  // The backend actually in use (never kAuto).
  GlBackend backend() const;

 private:
  const mjModel* model_;
  int width_;
  int height_;
  std::unique_ptr<GlContext> gl_;
  mjvScene scene_;
  mjrContext context_;
  mjvOption option_;
  mjvCamera camera_;
  std::vector<std::uint8_t> bottom_up_;  // as mjr_readPixels writes it
  std::vector<std::uint8_t> rgb_;        // top row first, returned by Render
};

}  // namespace alphred::render

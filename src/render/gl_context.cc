#include "render/gl_context.h"

#include <dlfcn.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#if ALPHRED_HAVE_OSMESA
#include <GL/osmesa.h>
#endif
#if ALPHRED_HAVE_EGL
#include <EGL/egl.h>
#include <EGL/eglext.h>
#endif

namespace alphred::render {
namespace {

std::mutex g_backend_mutex;
std::optional<GlBackend> g_bound_backend;  // guarded by g_backend_mutex

// The libraries are opened RTLD_GLOBAL because MuJoCo looks its GetProcAddress up in the
// process' global symbol table, and never closed because MuJoCo keeps the function pointers.
void* OpenFirst(std::initializer_list<const char*> names, std::string* error) {
  for (const char* name : names) {
    if (void* handle = dlopen(name, RTLD_NOW | RTLD_GLOBAL)) return handle;
    const char* why = dlerror();
    *error += std::string(name) + ": " + (why ? why : "not found") + "; ";
  }
  return nullptr;
}

template <typename Fn>
Fn Symbol(void* handle, const char* name) {
  return reinterpret_cast<Fn>(dlsym(handle, name));
}

// MuJoCo 2.2.2 takes eglGetProcAddress in preference to OSMesaGetProcAddress when both are in
// the global symbol table, and would then call EGL's dispatch stubs with an OSMesa context.
bool EglVisibleInProcess() {
  void* self = dlopen(nullptr, RTLD_NOW);
  const bool visible = self != nullptr && dlsym(self, "eglGetProcAddress") != nullptr;
  if (self) dlclose(self);
  return visible;
}

#if ALPHRED_HAVE_OSMESA
class OsmesaContext final : public GlContext {
 public:
  using CreateFn = decltype(&OSMesaCreateContextExt);
  using MakeCurrentFn = decltype(&OSMesaMakeCurrent);
  using DestroyFn = decltype(&OSMesaDestroyContext);

  // Returns nullptr and appends to *error when OSMesa is unavailable.
  static std::unique_ptr<GlContext> Create(int width, int height, std::string* error) {
    if (EglVisibleInProcess()) {
      *error += "osmesa: libEGL is already loaded into this process, so MuJoCo would bind its "
                "GL calls to EGL; use MUJOCO_GL=egl; ";
      return nullptr;
    }
    std::string open_error;
    void* lib = OpenFirst({"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"}, &open_error);
    if (lib == nullptr) {
      *error += "osmesa: " + open_error + "install libosmesa6; ";
      return nullptr;
    }
    auto create = Symbol<CreateFn>(lib, "OSMesaCreateContextExt");
    auto make_current = Symbol<MakeCurrentFn>(lib, "OSMesaMakeCurrent");
    auto destroy = Symbol<DestroyFn>(lib, "OSMesaDestroyContext");
    if (!create || !make_current || !destroy) {
      *error += "osmesa: the library lacks OSMesaCreateContextExt/MakeCurrent/DestroyContext; ";
      return nullptr;
    }
    // 24-bit depth and 8-bit stencil: MuJoCo's shadows and reflections need the stencil.
    OSMesaContext ctx = create(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (ctx == nullptr) {
      *error += "osmesa: OSMesaCreateContextExt failed; ";
      return nullptr;
    }
    std::unique_ptr<OsmesaContext> result(
        new OsmesaContext(ctx, width, height, make_current, destroy));
    if (!result->MakeCurrent()) {
      *error += "osmesa: OSMesaMakeCurrent failed; ";
      return nullptr;
    }
    return result;
  }

  ~OsmesaContext() override { destroy_(ctx_); }

  bool MakeCurrent() override {
    return make_current_(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_) == GL_TRUE;
  }
  GlBackend backend() const override { return GlBackend::kOsmesa; }

 private:
  OsmesaContext(OSMesaContext ctx, int width, int height, MakeCurrentFn make_current,
                DestroyFn destroy)
      : ctx_(ctx),
        width_(width),
        height_(height),
        // The default framebuffer; MuJoCo renders into its own FBO, but OSMesa requires one.
        buffer_(static_cast<std::size_t>(width) * height * 4),
        make_current_(make_current),
        destroy_(destroy) {}

  OSMesaContext ctx_;
  int width_;
  int height_;
  std::vector<std::uint8_t> buffer_;
  MakeCurrentFn make_current_;
  DestroyFn destroy_;
};
#endif  // ALPHRED_HAVE_OSMESA

#if ALPHRED_HAVE_EGL
class EglContext final : public GlContext {
 public:
  static std::unique_ptr<GlContext> Create(std::string* error) {
    std::string open_error;
    void* lib = OpenFirst({"libEGL.so.1", "libEGL.so"}, &open_error);
    if (lib == nullptr) {
      *error += "egl: " + open_error + "install libegl1 and libegl-mesa0; ";
      return nullptr;
    }
    Api api;
    api.get_proc = Symbol<decltype(&eglGetProcAddress)>(lib, "eglGetProcAddress");
    api.get_display = Symbol<decltype(&eglGetDisplay)>(lib, "eglGetDisplay");
    api.initialize = Symbol<decltype(&eglInitialize)>(lib, "eglInitialize");
    api.choose_config = Symbol<decltype(&eglChooseConfig)>(lib, "eglChooseConfig");
    api.bind_api = Symbol<decltype(&eglBindAPI)>(lib, "eglBindAPI");
    api.create_context = Symbol<decltype(&eglCreateContext)>(lib, "eglCreateContext");
    api.make_current = Symbol<decltype(&eglMakeCurrent)>(lib, "eglMakeCurrent");
    api.destroy_context = Symbol<decltype(&eglDestroyContext)>(lib, "eglDestroyContext");
    api.query_string = Symbol<decltype(&eglQueryString)>(lib, "eglQueryString");
    api.get_error = Symbol<decltype(&eglGetError)>(lib, "eglGetError");
    if (!api.get_proc || !api.get_display || !api.initialize || !api.choose_config ||
        !api.bind_api || !api.create_context || !api.make_current || !api.destroy_context ||
        !api.query_string || !api.get_error) {
      *error += "egl: libEGL lacks a core EGL 1.4 function; ";
      return nullptr;
    }

    // The surfaceless platform needs no X server, no Wayland compositor and no DRM device;
    // without the extension, eglGetDisplay honours EGL_PLATFORM=surfaceless.
    EGLDisplay display = EGL_NO_DISPLAY;
    const char* client_ext = api.query_string(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        api.get_proc("eglGetPlatformDisplayEXT"));
    if (client_ext != nullptr &&
        std::string(client_ext).find("EGL_MESA_platform_surfaceless") != std::string::npos &&
        get_platform_display != nullptr) {
      display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    } else {
      display = api.get_display(EGL_DEFAULT_DISPLAY);
    }
    if (display == EGL_NO_DISPLAY || !api.initialize(display, nullptr, nullptr)) {
      *error += "egl: no display could be initialised (" + ErrorName(api) + "); ";
      return nullptr;
    }
    const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                                     EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
                                     EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8,
                                     EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint num_configs = 0;
    if (!api.choose_config(display, config_attribs, &config, 1, &num_configs) ||
        num_configs < 1) {
      *error += "egl: no RGBA8/depth24/stencil8 desktop-GL config (" + ErrorName(api) + "); ";
      return nullptr;
    }
    // MuJoCo 2.2.2 uses the fixed-function pipeline: desktop GL, compatibility profile.
    if (!api.bind_api(EGL_OPENGL_API)) {
      *error += "egl: desktop OpenGL is not supported (" + ErrorName(api) + "); ";
      return nullptr;
    }
    EGLContext ctx = api.create_context(display, config, EGL_NO_CONTEXT, nullptr);
    if (ctx == EGL_NO_CONTEXT) {
      *error += "egl: eglCreateContext failed (" + ErrorName(api) + "); ";
      return nullptr;
    }
    std::unique_ptr<EglContext> result(new EglContext(api, display, ctx));
    if (!result->MakeCurrent()) {
      *error += "egl: surfaceless eglMakeCurrent failed (" + ErrorName(api) + "); ";
      return nullptr;
    }
    return result;
  }

  // The display is left initialised: eglTerminate would destroy every other renderer's
  // context on the same display, and EGL displays are process-wide singletons.
  ~EglContext() override {
    api_.make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    api_.destroy_context(display_, ctx_);
  }

  bool MakeCurrent() override {
    return api_.make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_) == EGL_TRUE;
  }
  GlBackend backend() const override { return GlBackend::kEgl; }

 private:
  struct Api {
    decltype(&eglGetProcAddress) get_proc = nullptr;
    decltype(&eglGetDisplay) get_display = nullptr;
    decltype(&eglInitialize) initialize = nullptr;
    decltype(&eglChooseConfig) choose_config = nullptr;
    decltype(&eglBindAPI) bind_api = nullptr;
    decltype(&eglCreateContext) create_context = nullptr;
    decltype(&eglMakeCurrent) make_current = nullptr;
    decltype(&eglDestroyContext) destroy_context = nullptr;
    decltype(&eglQueryString) query_string = nullptr;
    decltype(&eglGetError) get_error = nullptr;
  };

  static std::string ErrorName(const Api& api) {
    const EGLint code = api.get_error();
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%04X", static_cast<unsigned>(code));
    return std::string("EGL error ") + hex;
  }

  EglContext(const Api& api, EGLDisplay display, EGLContext ctx)
      : api_(api), display_(display), ctx_(ctx) {}

  Api api_;
  EGLDisplay display_;
  EGLContext ctx_;
};
#endif  // ALPHRED_HAVE_EGL

std::unique_ptr<GlContext> TryBackend(GlBackend backend, int width, int height,
                                      std::string* error) {
  switch (backend) {
    case GlBackend::kOsmesa:
#if ALPHRED_HAVE_OSMESA
      return OsmesaContext::Create(width, height, error);
#else
      *error += "osmesa: not compiled in (GL/osmesa.h was missing at build time); ";
      return nullptr;
#endif
    case GlBackend::kEgl:
#if ALPHRED_HAVE_EGL
      return EglContext::Create(error);
#else
      *error += "egl: not compiled in (EGL/egl.h was missing at build time); ";
      return nullptr;
#endif
    case GlBackend::kAuto:
      break;
  }
  return nullptr;
}

}  // namespace

std::unique_ptr<GlContext> GlContext::Create(GlBackend requested, int width, int height) {
  std::lock_guard<std::mutex> lock(g_backend_mutex);
  std::string source = "RendererOptions::backend";
  if (requested == GlBackend::kAuto) {
    if (const char* env = std::getenv("MUJOCO_GL"); env != nullptr && *env != '\0') {
      requested = ParseGlBackend(env);
      source = "MUJOCO_GL";
    }
  }
  if (g_bound_backend.has_value()) {
    if (requested != GlBackend::kAuto && requested != *g_bound_backend) {
      throw std::runtime_error(
          "OffscreenRenderer: " + source + " asks for " + std::string(to_string(requested)) +
          ", but this process already renders with " +
          std::string(to_string(*g_bound_backend)) +
          " and MuJoCo binds its GL functions once per process");
    }
    requested = *g_bound_backend;
  }

  std::vector<GlBackend> order;
  if (requested == GlBackend::kAuto) {
    order = {GlBackend::kOsmesa, GlBackend::kEgl};
  } else {
    order = {requested};
  }
  std::string errors;
  for (GlBackend backend : order) {
    if (auto context = TryBackend(backend, width, height, &errors)) return context;
  }
  throw std::runtime_error("OffscreenRenderer: no offscreen OpenGL context could be created: " +
                           errors.substr(0, errors.size() - 2));
}

void GlContext::BindProcessBackend(GlBackend backend) {
  std::lock_guard<std::mutex> lock(g_backend_mutex);
  g_bound_backend = backend;
}

}  // namespace alphred::render

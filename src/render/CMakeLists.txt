# Offscreen rendering, video and plots. The GL platform libraries (OSMesa, EGL) are opened at
# run time rather than linked: MuJoCo 2.2.2 binds its GL entry points through the first
# *GetProcAddress it finds in the process, EGL before OSMesa, so a binary that links both
# would drive an OSMesa context through EGL's dispatch. Only the headers are needed here.
find_path(ALPHRED_OSMESA_INCLUDE_DIR GL/osmesa.h)
find_path(ALPHRED_EGL_INCLUDE_DIR EGL/egl.h)

if(NOT ALPHRED_OSMESA_INCLUDE_DIR AND NOT ALPHRED_EGL_INCLUDE_DIR)
  message(STATUS "render: neither GL/osmesa.h (libosmesa6-dev) nor EGL/egl.h (libegl-dev) "
                 "found; the render module is not built")
  return()
endif()

alphred_module(render
  SOURCES offscreen_renderer.cc gl_context.cc video_writer.cc plot.cc child_process.cc
          gnuplot_util.cc footstep_plot.cc mode_plot.cc
  DEPS alphred::core alphred::runtime mujoco::mujoco ${CMAKE_DL_LIBS})
if(ALPHRED_OSMESA_INCLUDE_DIR)
  target_include_directories(alphred_render PRIVATE ${ALPHRED_OSMESA_INCLUDE_DIR})
  target_compile_definitions(alphred_render PRIVATE ALPHRED_HAVE_OSMESA=1)
endif()
if(ALPHRED_EGL_INCLUDE_DIR)
  target_include_directories(alphred_render PRIVATE ${ALPHRED_EGL_INCLUDE_DIR})
  target_compile_definitions(alphred_render PRIVATE ALPHRED_HAVE_EGL=1)
endif()

# The interactive viewer is a separate target so that headless users (CI, `alphred run
# --video`) never load X11. GLFW opens libGL itself and MuJoCo finds it there, so the viewer
# links GLFW only; OpenGL is required to be present, not linked.
if(TARGET glfw AND OpenGL_OpenGL_FOUND)
  alphred_module(render_viewer SOURCES viewer.cc DEPS alphred::core mujoco::mujoco glfw)
else()
  message(STATUS "render: GLFW 3 or OpenGL not found; alphred::render_viewer is not built")
endif()

if(NOT TARGET alphred_render)
  return()
endif()

alphred_test(render_test
  SOURCES offscreen_renderer_test.cc video_writer_test.cc video_of_robot_test.cc plot_test.cc
          footstep_plot_test.cc
  DEPS alphred::render alphred::runtime mujoco::mujoco)   # the plan fixture runs the planner

# MuJoCo binds its GL functions once per process, so the second backend gets its own process.
add_test(NAME render_test_egl_backend
         COMMAND render_test --gtest_filter=OffscreenRendererTest.*)
set_tests_properties(render_test_egl_backend PROPERTIES ENVIRONMENT "MUJOCO_GL=egl")
add_test(NAME render_test_osmesa_backend
         COMMAND render_test --gtest_filter=OffscreenRendererTest.*)
set_tests_properties(render_test_osmesa_backend PROPERTIES ENVIRONMENT "MUJOCO_GL=osmesa")

if(TARGET alphred_render_viewer)
  alphred_test(render_viewer_test SOURCES viewer_test.cc
    DEPS alphred::render_viewer mujoco::mujoco)
endif()

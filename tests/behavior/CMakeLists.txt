alphred_test(behavior_test SOURCES support_polygon_test.cc bar_balance_test.cc DEPS alphred::behavior)
# The biped mode on MuJoCo (driven directly, tests/behavior/biped_driver.h).
add_library(alphred_biped_driver STATIC biped_driver.cc)
target_link_libraries(alphred_biped_driver PUBLIC alphred::behavior alphred::sim alphred::estimate)
target_include_directories(alphred_biped_driver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
alphred_warnings(alphred_biped_driver)
alphred_test(biped_mode_test SOURCES biped_mode_test.cc DEPS alphred_biped_driver)
# Hold rates over seeds, push directions and sizes, frictions (docs/modes.md):
#   build/tests/behavior/biped_robustness [--quick]
add_executable(biped_robustness biped_robustness.cc)
target_link_libraries(biped_robustness PRIVATE alphred_biped_driver)
target_compile_definitions(biped_robustness PRIVATE ALPHRED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
alphred_warnings(biped_robustness)

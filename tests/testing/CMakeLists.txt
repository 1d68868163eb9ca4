# alphred_testing: what tests and benches share and production code never uses (issue 11
# item 5; tests/architecture's NoSourceFileServesOnlyTestsOrBenches keeps it out of src/):
# the synthetic gait of the MPC tests and benches, random stagewise QPs, the elevation map's
# CSV dump, the MuJoCo fixture (mujoco_fixture.h), an MJCF string's loader
# (mujoco_from_string.h) and a body carrying a box in MuJoCo (box_on_body_mjcf.h), and the
# header-only allocation counter, default robot, still robot, still stack, plan-record fixture
# and IPOPT skip. Headers are included as "testing/<name>.h" (or "../testing/<name>.h" from a
# test folder).
add_library(alphred_testing STATIC synthetic_gait.cc random_qp.cc elevation_map_csv.cc mujoco_fixture.cc
            mujoco_from_string.cc box_on_body_mjcf.cc)
add_library(alphred::testing ALIAS alphred_testing)
target_include_directories(alphred_testing PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(alphred_testing PUBLIC alphred::mpc alphred::qp alphred::model alphred::perception alphred::sim
                      mujoco::mujoco GTest::gtest)
target_compile_definitions(alphred_testing PRIVATE ALPHRED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
alphred_warnings(alphred_testing)
alphred_precompiled_headers(alphred_testing TEST)

# alphred_module(<name> SOURCES ... [DEPS ...]): library alphred_<name>, alias alphred::<name>.
function(alphred_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(alphred_${name} ${ARG_SOURCES})
  add_library(alphred::${name} ALIAS alphred_${name})
  target_include_directories(alphred_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(alphred_${name} PUBLIC ${ARG_DEPS})
  alphred_warnings(alphred_${name})
  alphred_precompiled_headers(alphred_${name} SRC)
endfunction()

# alphred_test(<name> SOURCES ... DEPS ...): a GoogleTest binary registered with ctest, with
# the shared test support (alphred::testing, tests/testing/CMakeLists.txt).
function(alphred_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} alphred::testing GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ALPHRED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  alphred_warnings(${name})
  alphred_precompiled_headers(${name} TEST)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

function(alphred_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  # GCC 12 reports false -Wrestrict positives inside libstdc++'s string concatenation at -O3
  # (GCC bug 105329); nothing of ours is involved.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(ALPHRED_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

include(GoogleTest)

# Precompiled headers (issue 11: CI time). Eigen's headers are parsed by 271 of the 341
# translation units, GoogleTest's by 152 and yaml-cpp's by 122, about a second of CPU each at
# -O3 before a line of ours is compiled. Two precompiled headers hold them: one for the
# production code and the benches, one (adding GoogleTest) for the tests. Each is built once,
# by a host target, and every other target reuses it (REUSE_FROM), so the saving is not spent
# again building one header per target. A precompiled header changes no generated code;
# GCC falls back to the header text if a target's flags make it unusable.
# -DALPHRED_PCH=OFF builds without them (e.g. to check that every file includes what it uses).
# Off by default under ccache: ccache does not cache a compile that uses a precompiled header
# unless told to be sloppy about it, and its cache hits save more than the header does.
if(CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache")
  set(_alphred_pch_default OFF)
else()
  set(_alphred_pch_default ON)
endif()
option(ALPHRED_PCH "Build with precompiled headers for Eigen, yaml-cpp and GoogleTest" ${_alphred_pch_default})

set(_alphred_pch_headers
  <algorithm> <array> <cmath> <cstdint> <functional> <memory> <optional> <string>
  <string_view> <vector>
  <Eigen/Core> <Eigen/Geometry> <Eigen/Cholesky> <Eigen/LU> <Eigen/QR>
  <yaml-cpp/yaml.h>)

if(ALPHRED_PCH)
  # The hosts: one empty source each, the same compile options as every target of ours.
  add_library(alphred_pch_src OBJECT ${PROJECT_SOURCE_DIR}/cmake/pch_host.cc)
  target_link_libraries(alphred_pch_src PRIVATE Eigen3::Eigen yaml-cpp)
  target_precompile_headers(alphred_pch_src PRIVATE ${_alphred_pch_headers})
  alphred_warnings(alphred_pch_src)

  add_library(alphred_pch_test OBJECT ${PROJECT_SOURCE_DIR}/cmake/pch_host.cc)
  target_link_libraries(alphred_pch_test PRIVATE Eigen3::Eigen yaml-cpp GTest::gtest)
  target_precompile_headers(alphred_pch_test PRIVATE ${_alphred_pch_headers} <gtest/gtest.h>)
  alphred_warnings(alphred_pch_test)
endif()

# alphred_precompiled_headers(<target> SRC|TEST): <target> reuses the production or the test
# precompiled header.
function(alphred_precompiled_headers target kind)
  if(NOT ALPHRED_PCH)
    return()
  endif()
  # With a precompiled header GCC 12 reports false -Wstringop-overflow / -Wstringop-overread /
  # -Warray-bounds positives in libstdc++'s std::string and std::filesystem::path code
  # (char_traits.h's memcpy; the GCC 12 family of bug 105329, as -Wrestrict in
  # alphred_warnings): 16 in a full build, none without the header (CI's -Werror stopped on
  # the overread one). Off only where the header is used: -DALPHRED_PCH=OFF keeps them.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-stringop-overflow -Wno-stringop-overread -Wno-array-bounds)
  endif()
  if(kind STREQUAL "TEST")
    target_precompile_headers(${target} REUSE_FROM alphred_pch_test)
  else()
    target_precompile_headers(${target} REUSE_FROM alphred_pch_src)
  endif()
endfunction()

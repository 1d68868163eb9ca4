cmake_minimum_required(VERSION 3.22)
project(alphred VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: the control cycle's timing is part of what we ship.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Warnings are errors in CI (CI=true in the environment) and for anyone who asks.
if(DEFINED ENV{CI})
  set(_werror_default ON)
else()
  set(_werror_default OFF)
endif()
option(ALPHRED_WERROR "Treat warnings as errors" ${_werror_default})

# AVX2 + FMA for this machine's CPU: the control cycle's small fixed-size Eigen products gain
# ~20 % (mpc_bench, docs/performance.md). Off by default for now: with AVX, Eigen and
# std::allocator use over-aligned (32-byte) allocations, and the allocation counter of
# tests/testing/allocation_counter.h replaces only the unaligned operator new / delete, so
# three runtime/app tests abort in free() with it on. Global on purpose: translation units
# compiled with different instruction sets would disagree on Eigen's alignment and inline
# functions (ODR). AVX-512 stays off: 13-state vectors gain nothing from 8-wide packets, and
# GCC 12 reports false -Wmaybe-uninitialized inside Eigen's AVX-512 code (-Werror).
option(ALPHRED_NATIVE "Compile for this machine's CPU (-march=native without AVX-512)" OFF)
if(ALPHRED_NATIVE)
  add_compile_options(-march=native -mno-avx512f)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)   # JSON files (core/json.h)
find_package(CLI11 2.1 REQUIRED)           # the command line (app/cli.h)
find_package(mujoco REQUIRED)
find_package(PkgConfig REQUIRED)
# IPOPT (Debian's coinor-libipopt-dev) serves the QP reference backend (qp/ipopt_solver.h),
# the CoM + footstep NLP (plan/footstep_nlp.h) and the benches' references; nothing of the
# control cycle. OFF: those parts say "not in this build" by name (exit 2), and the tests
# that need them are skipped (tests/testing/ipopt.h).
option(ALPHRED_WITH_IPOPT "Build the parts that use IPOPT (reference QP backend, NLP planner)" ON)
if(ALPHRED_WITH_IPOPT)
  pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
endif()
find_package(GTest REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(glfw3 QUIET)
find_package(OpenGL QUIET COMPONENTS OpenGL EGL)

include(cmake/alphred_module.cmake)
include(cmake/alphred_pch.cmake)
enable_testing()

add_subdirectory(src)
add_subdirectory(bench)   # the benches, apart from src/ (issue 11 item 5)
add_subdirectory(tests)

# What each target of src/ and bench/ is made of and links, for the architecture test.
include(${PROJECT_SOURCE_DIR}/cmake/alphred_module_deps.cmake)
alphred_write_module_deps(${PROJECT_BINARY_DIR}/module_deps.tsv
  core ipc record model hal qp sim render gait estimate perception plan mpc control behavior task planner eval runtime teleop
  app bench)

# `cmake --install build --prefix DIR`: DIR/bin/alphred with its robots in
# DIR/share/alphred/robots, where the installed binary looks for them (robot lookup order:
# src/runtime/scenario_loader.cc, docs/scenarios.md "robot").
include(GNUInstallDirs)
install(TARGETS alphred RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/alphred/robots
        FILES_MATCHING PATTERN "robot.yaml" PATTERN "*.xml")

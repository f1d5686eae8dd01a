cmake_minimum_required(VERSION 3.25)
project(ritstar VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RITSTAR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RITSTAR_SANITIZE_THREAD "Build with ThreadSanitizer (needs RITSTAR_PARALLEL_BACKEND=threads)" OFF)
# core/model/parallel.hpp's backend: oneTBB, or plain std::thread for the ThreadSanitizer build
# (Debian's oneTBB is not instrumented, so TSan would report races through every TBB task).
# Both give bit-identical results.
set(RITSTAR_PARALLEL_BACKEND "tbb" CACHE STRING "Threads of the engine: tbb or threads")
set_property(CACHE RITSTAR_PARALLEL_BACKEND PROPERTY STRINGS tbb threads)
if(NOT RITSTAR_PARALLEL_BACKEND MATCHES "^(tbb|threads)$")
  message(FATAL_ERROR "RITSTAR_PARALLEL_BACKEND is '${RITSTAR_PARALLEL_BACKEND}': use tbb or threads")
endif()
option(RITSTAR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RITSTAR_BUILD_BENCH "Build the Google Benchmark executable" ON)
# The libFuzzer targets of the input readers (tests/fuzz/, run by scripts/ci/fuzz.sh): a clang
# build of those programs alone, under AddressSanitizer and UndefinedBehaviorSanitizer.
option(RITSTAR_FUZZ "Build the libFuzzer targets (clang; no tests or benchmarks)" OFF)

# Warnings are part of the build contract: -Wall -Wextra must stay silent.
add_compile_options(-Wall -Wextra -Wpedantic)
# No contraction of a * b + c into a fused multiply-add: GCC's default (-ffp-contract=fast) fuses
# wherever the target has FMA, which Highway's AVX2/AVX-512 code paths do, and a fused result
# rounds differently. The cascade's SIMD kernels promise their scalar references' results bit for
# bit (kernels/simd_quadrature.cpp), on every target; this keeps that promise under an opt-in
# -march preset as well. The baseline x86-64 build has no FMA, so scalar code is unaffected.
add_compile_options(-ffp-contract=off)
if(RITSTAR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(RITSTAR_SANITIZE_THREAD)
  if(RITSTAR_SANITIZE)
    message(FATAL_ERROR "RITSTAR_SANITIZE_THREAD and RITSTAR_SANITIZE cannot be combined")
  endif()
  if(NOT RITSTAR_PARALLEL_BACKEND STREQUAL "threads")
    message(FATAL_ERROR "RITSTAR_SANITIZE_THREAD needs RITSTAR_PARALLEL_BACKEND=threads: TSan cannot see "
                        "the synchronisation of an uninstrumented oneTBB")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(RITSTAR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RITSTAR_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  # Every library carries libFuzzer's coverage instrumentation (fuzzer-no-link); the fuzz programs
  # alone link the fuzzer's main (tests/fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Dependencies: Debian 12 packages only, nothing downloaded at configure time.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
if(RITSTAR_PARALLEL_BACKEND STREQUAL "tbb")
  find_package(TBB REQUIRED)
endif()
find_package(embree 3.13 REQUIRED)
find_package(nanoflann REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
# COLLADA (.dae) meshes of URDF collision elements, through geometry/mesh.cpp only.
find_package(assimp REQUIRED)
find_package(hwy REQUIRED)
# Optional: ompl_adapter/, OMPL's own planners (ompl_*) on our problems for validation and RIT* as
# an OMPL planner (ritstar::ompl::RITstar). Debian's libompl-dev exposes OMPL_INCLUDE_DIRS /
# OMPL_LIBRARIES (no imported target).
find_package(ompl QUIET)
option(RITSTAR_WITH_OMPL "Build ompl_adapter/: the ompl_* planners and RIT* as an OMPL planner (needs libompl-dev)" ${ompl_FOUND})
if(RITSTAR_WITH_OMPL AND NOT ompl_FOUND)
  message(FATAL_ERROR "RITSTAR_WITH_OMPL is ON but OMPL was not found: install libompl-dev")
endif()
# OMPL as one imported target, ritstar::ompl_library (cmake/ritstar_ompl_library.cmake), which the
# installed package configuration defines the same way on the consumer's machine.
if(RITSTAR_WITH_OMPL)
  include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/ritstar_ompl_library.cmake)
endif()

# Where the shipped environment files live; the binary also honours RITSTAR_DATA_DIR at run time.
set(RITSTAR_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/experiments/environments")

# The folder names are the architecture: kernels <- core <- geometry <- experiments, and inside
# core model <- evaluation <- search <- planners; ompl_adapter (the OMPL wrapper) builds on core
# (docs/architecture.md). Each wing is a library
# that links only the wings below it; since they share one include root, the build also runs
# scripts/check_layering.py, which refuses an include into a higher wing (or of a third-party
# header outside the one file that wraps it) before anything compiles.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_custom_target(ritstar_layering ALL
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_layering.py ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "Checking the include layering (scripts/check_layering.py)")
add_subdirectory(kernels)
add_subdirectory(core)
add_subdirectory(geometry)
if(RITSTAR_WITH_OMPL)
  add_subdirectory(ompl_adapter)
endif()
add_subdirectory(experiments)

if(RITSTAR_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
include(cmake/install.cmake)

if(RITSTAR_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(RITSTAR_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
  # What scripts/ci/tsan.sh runs, as one target so that make builds it all in parallel (a list of
  # --target names is built one after another).
  if(RITSTAR_SANITIZE_THREAD)
    add_custom_target(ritstar_tsan_pass)
    add_dependencies(ritstar_tsan_pass ritstar test_parallel test_carm test_planner test_k_nearest_connection)
  endif()
endif()

# tests/ mirrors the sources: one GoogleTest executable per test file, each linked against the
# smallest library that holds what it tests, so the tests check the layering too (a kernels test
# cannot link core, a geometry test cannot link the planners). tests/support/ holds what several
# test files share (problem builders, test metrics, the one runner of the `ritstar` binary), as
# headers that need nothing above the wing of the tests that include them.
include(GoogleTest)

# ritstar_add_test(<source> LINK <targets>... [COST <n>] [SOURCE_DIR] [BINARY])
#   LINK        the wing under test (plus a lower or sibling wing a support builder needs)
#   COST        ctest's COST: higher starts first (default 1)
#   SOURCE_DIR  defines RITSTAR_SOURCE_DIR, for tests that read the shipped data files
#   BINARY      defines RITSTAR_BINARY (the `ritstar` program) for tests/support/binary_runner.hpp
function(ritstar_add_test source)
  cmake_parse_arguments(PARSE_ARGV 1 arg "SOURCE_DIR;BINARY" "COST" "LINK")
  get_filename_component(name ${source} NAME_WE)
  if(TARGET ${name})
    message(FATAL_ERROR "two test files are named ${name}: test executables are named by file")
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${arg_LINK} GTest::gtest GTest::gtest_main)
  if(arg_SOURCE_DIR)
    target_compile_definitions(${name} PRIVATE RITSTAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
  if(arg_BINARY)
    target_compile_definitions(${name} PRIVATE RITSTAR_BINARY="$<TARGET_FILE:ritstar>")
    add_dependencies(${name} ritstar)
  endif()
  if(NOT arg_COST)
    set(arg_COST 1)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "RITSTAR_DATA_DIR=${RITSTAR_DATA_DIR}" COST ${arg_COST})
endfunction()

# kernels/: numerics alone (the tests draw their inputs from tests/support/test_random.hpp, not
# from core's RandomStream). Eigen is the independent reference of the quadratic forms and the
# hyperspheroid transform, as a test-only dependency: the kernels themselves do not use it.
foreach(component gauss_legendre interpolation kde kde_index simd_dispatch simd_distances simd_quadrature simd_kde
                  simd_transforms simd_mass_diagonal)
  ritstar_add_test(kernels/test_${component}.cpp LINK ritstar_kernels)
endforeach()
ritstar_add_test(kernels/test_quadrature.cpp LINK ritstar_kernels Eigen3::Eigen)
ritstar_add_test(kernels/test_hyperspheroid.cpp LINK ritstar_kernels Eigen3::Eigen)

# core/: each wing on its own library.
ritstar_add_test(core/model/test_rng.cpp LINK ritstar_model)
ritstar_add_test(core/model/test_run_clock.cpp LINK ritstar_model)
ritstar_add_test(core/model/test_parallel.cpp LINK ritstar_model)
ritstar_add_test(core/model/test_metric.cpp LINK ritstar_model)
ritstar_add_test(core/model/test_metric_fields.cpp LINK ritstar_model)
# The one text rule, and the scene reader's YAML scalars following it (hence the scenes wing).
ritstar_add_test(core/model/test_key_value.cpp LINK ritstar_scenes)
ritstar_add_test(core/evaluation/test_metric_cache.cpp LINK ritstar_evaluation)
ritstar_add_test(core/evaluation/test_carm.cpp LINK ritstar_evaluation)
ritstar_add_test(core/evaluation/test_edge_evaluator.cpp LINK ritstar_evaluation)
ritstar_add_test(core/search/test_sampler.cpp LINK ritstar_search)
ritstar_add_test(core/search/test_neighbours.cpp LINK ritstar_search)
ritstar_add_test(core/search/test_path_refinement.cpp LINK ritstar_search ritstar_geometry)
# The containment test measures the true informed set with the volume-mismatch study's relaxed
# geodesics (experiments/app/volume_mismatch.hpp).
ritstar_add_test(core/search/test_admissible_set.cpp LINK ritstar_search ritstar_app)
# The bidirectional graph on a hand-built box problem (tests/support/box_problems.hpp: a point
# robot in an Embree scene, hence geometry).
ritstar_add_test(core/planners/informed_trees/test_bidirectional_graph.cpp LINK ritstar_planners ritstar_geometry)
# The planners run with their published defaults from core's registry
# (tests/support/planner_registry.hpp); scenes from files need the scenes wing, hand-built ones
# geometry.
# The abstract planner suite holds the longest cases (the baselines' 200-batch runs): a high
# COST makes ctest start them first on a fresh build, which has no timing history.
ritstar_add_test(core/planners/test_planner.cpp LINK ritstar_planners ritstar_geometry COST 1000)
ritstar_add_test(core/planners/test_reliability.cpp LINK ritstar_planners ritstar_geometry COST 100)
# Resolves a manipulator scene's planner defaults (key = value in the scene file), which only the
# app's settings table reads.
ritstar_add_test(core/planners/test_batch_informed_trees.cpp LINK ritstar_app)
# The 3-D reference optimum (tests/support/reference_optimum.hpp) and the planners against it, run
# as the app runs them (the scene's planner defaults resolved by the app's settings table).
ritstar_add_test(core/planners/test_reference_optimum.cpp LINK ritstar_app COST 500)
ritstar_add_test(core/planners/test_informed_set_forms.cpp LINK ritstar_planners ritstar_geometry)
# The k-nearest connection rule on every batch planner (hand-built box scenes).
ritstar_add_test(core/planners/test_k_nearest_connection.cpp LINK ritstar_planners ritstar_geometry COST 50)
# Descendant re-sorting: the built-in scenes' batch-limited runs, against main's numbers.
ritstar_add_test(core/planners/test_descendant_resorting.cpp LINK ritstar_app COST 100)
ritstar_add_test(core/planners/test_informed_rrt_star.cpp LINK ritstar_planners ritstar_scenes)
ritstar_add_test(core/planners/informed_trees/test_ait_eit_star.cpp LINK ritstar_planners ritstar_scenes)
ritstar_add_test(core/planners/informed_trees/test_apt_star.cpp LINK ritstar_planners ritstar_geometry)

# geometry/: on the model wing alone.
ritstar_add_test(geometry/test_mesh.cpp LINK ritstar_geometry)
ritstar_add_test(geometry/test_embree_scene.cpp LINK ritstar_geometry)
ritstar_add_test(geometry/test_moveit_scene.cpp LINK ritstar_geometry)
ritstar_add_test(geometry/test_sphere_cover.cpp LINK ritstar_geometry SOURCE_DIR)
ritstar_add_test(geometry/test_point_robot.cpp LINK ritstar_geometry)
ritstar_add_test(geometry/test_urdf_model.cpp LINK ritstar_geometry SOURCE_DIR)
ritstar_add_test(geometry/test_robot_kinematics.cpp LINK ritstar_geometry SOURCE_DIR)
ritstar_add_test(geometry/test_inertia_metric.cpp LINK ritstar_geometry ritstar_evaluation SOURCE_DIR)
# orocos KDL is a test-only dependency: test_robot_kinematics checks our CRBA mass matrix against
# KDL::ChainDynParam on chains built from the same URDF models.
find_package(orocos_kdl REQUIRED)
target_include_directories(test_robot_kinematics PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(test_robot_kinematics PRIVATE ${orocos_kdl_LIBRARIES})

# experiments/scenes/: the manipulator scenes, with the metric cache and cascade on their metric.
ritstar_add_test(experiments/scenes/test_robot_environment.cpp LINK ritstar_scenes ritstar_evaluation)
# What the fuzzing of the scene loader found (tests/fuzz/), refused in-process.
ritstar_add_test(experiments/scenes/test_scene_inputs.cpp LINK ritstar_scenes SOURCE_DIR)

# experiments/app/: the program, through its library and through the binary.
ritstar_add_test(experiments/app/test_planners.cpp LINK ritstar_app)
ritstar_add_test(experiments/app/test_runner.cpp LINK ritstar_app)
# The report's statistics on hand-made numbers (issue 17): intervals, U tests, Holm.
ritstar_add_test(experiments/app/test_statistics.cpp LINK ritstar_app)
# `ritstar thin` copies and the committed experiments/results/ regenerate their reports (issue 17).
ritstar_add_test(experiments/app/test_committed_results.cpp LINK ritstar_app SOURCE_DIR BINARY)
ritstar_add_test(experiments/app/test_budgets.cpp LINK ritstar_app)
ritstar_add_test(experiments/app/test_volume_mismatch.cpp LINK ritstar_app SOURCE_DIR BINARY)
ritstar_add_test(experiments/app/test_ompl_bridge.cpp LINK ritstar_app BINARY)
ritstar_add_test(experiments/app/test_cli.cpp LINK ritstar_app SOURCE_DIR BINARY)
ritstar_add_test(experiments/app/test_outputs.cpp LINK ritstar_app SOURCE_DIR BINARY)
# Memory refusals, the time limit in set-up, 10^5 boxes and a 10^6-triangle mesh, a campaign
# killed five times, a filesystem filling up mid-campaign (issue 14; about a minute in all).
ritstar_add_test(experiments/app/test_resources.cpp LINK ritstar_app BINARY COST 400)
ritstar_add_test(experiments/app/test_time_limit.cpp LINK ritstar_app BINARY COST 50)
# MoveIt scene files and URDFs with mesh collision geometry, end to end through the binary.
ritstar_add_test(experiments/app/test_imported_scenes.cpp LINK ritstar_app SOURCE_DIR BINARY)
# `ritstar plan` on a few hundred mutated shipped scenes (issue 14's black-box fuzzing): exit 0, 1 or
# 2, a message and no output with 2, no hang. Release pass only: under the sanitizers each run is
# about ten times slower, and tests/fuzz/ fuzzes the same loaders there.
if(NOT RITSTAR_SANITIZE)
  ritstar_add_test(experiments/app/test_mutated_scenes.cpp LINK ritstar_app SOURCE_DIR BINARY COST 200)
endif()
# Every key of every shipped scene and config renamed in turn is refused (in-process, seconds).
ritstar_add_test(experiments/app/test_strict_keys.cpp LINK ritstar_app SOURCE_DIR)

# The report's figures and tables.tex (issue 16): sizes, fonts, obstacles, sampled sets, the
# convergence median against the table, LaTeX columns and bold; skipped (77) without matplotlib.
add_test(NAME Figures
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/experiments/app/test_figures.py $<TARGET_FILE:ritstar> ${PROJECT_SOURCE_DIR})
set_tests_properties(Figures PROPERTIES ENVIRONMENT "RITSTAR_DATA_DIR=${RITSTAR_DATA_DIR}" SKIP_RETURN_CODE 77 TIMEOUT 120)
# ompl_adapter/: RIT* as an OMPL planner, through OMPL's API as its users call it (Release pass
# only: scripts/test.sh builds the sanitizer pass without OMPL). The comparison with `ritstar plan`
# takes the scene and its resolved settings from the app.
if(RITSTAR_WITH_OMPL)
  ritstar_add_test(ompl_adapter/test_rit_star.cpp LINK ritstar_ompl ritstar_app BINARY)
  ritstar_add_test(ompl_adapter/test_ompl_benchmark.cpp LINK ritstar_ompl COST 20)
  # Debian's ompl-demos installs it (scripts/install-deps.sh).
  find_program(RITSTAR_OMPL_BENCHMARK_STATISTICS NAMES ompl_benchmark_statistics ompl_benchmark_statistics.py REQUIRED)
  target_compile_definitions(test_ompl_benchmark PRIVATE
    RITSTAR_OMPL_BENCHMARK_STATISTICS="${RITSTAR_OMPL_BENCHMARK_STATISTICS}")
endif()

# CI runs every campaign config of experiments/configs/ in quick mode, and renders its report.
add_test(NAME ConfigsQuick
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiments/app/run_configs_quick.sh $<TARGET_FILE:ritstar> ${PROJECT_SOURCE_DIR})
set_tests_properties(ConfigsQuick PROPERTIES ENVIRONMENT "RITSTAR_DATA_DIR=${RITSTAR_DATA_DIR}" TIMEOUT 1200)

# experiments/RESULTS.md's claims table (issue 17): its script's statistics and verdict rules on
# known answers, and the committed table regenerated from the committed results.
add_test(NAME ResultsClaimsStatistics
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/experiments/app/test_results_claims.py)
# issue 13's time per valid sample against BIT* (bench/README.md), on a hand-made trials.csv.
add_test(NAME TimePerSampleKnownAnswers
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/experiments/app/test_time_per_sample.py)
add_test(NAME ResultsTableMatchesCommittedResults
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/results-claims.py --check ${PROJECT_SOURCE_DIR}/experiments/RESULTS.md)

# An installed copy (cmake --install into a temporary prefix) finds the environments under its prefix.
add_test(NAME InstalledProgramFindsItsEnvironments
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ci/test_installed_environments.sh ${PROJECT_BINARY_DIR})
set_tests_properties(InstalledProgramFindsItsEnvironments PROPERTIES TIMEOUT 300)
# The installed headers include only installed headers (the outside project's build, fast).
add_test(NAME PublicHeadersAreClosedUnderIncludes
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/ci/test_public_headers.py ${PROJECT_SOURCE_DIR})
# scripts/ci/fuzz.sh refuses a FUZZ_RUNS_SCALE that is no whole number before it builds (seconds).
add_test(NAME FuzzRunsScaleIsValidated
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ci/test_fuzz_runs_scale.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(FuzzRunsScaleIsValidated PROPERTIES TIMEOUT 300)

# The fuzz targets' replay programs on their seeds and regression inputs (tests/fuzz/).
add_subdirectory(fuzz)

# Every tests/test_*.cpp is one GoogleTest executable registered with ctest.
file(GLOB RITSTAR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
include(GoogleTest)
foreach(source ${RITSTAR_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ritstar_app GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    RITSTAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RITSTAR_BINARY="$<TARGET_FILE:ritstar>")
  # The abstract planner suite holds the longest cases (the baselines' 200-batch runs): a high
  # COST makes ctest start them first on a fresh build, which has no timing history.
  set(cost 1)
  if(name STREQUAL "test_planner")
    set(cost 1000)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "RITSTAR_DATA_DIR=${RITSTAR_DATA_DIR}" COST ${cost})
endforeach()

# orocos KDL is a test-only dependency: test_robots checks our CRBA mass matrix against
# KDL::ChainDynParam on chains built from the same URDF models.
find_package(orocos_kdl REQUIRED)
target_include_directories(test_robots PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(test_robots PRIVATE ${orocos_kdl_LIBRARIES})

# CI runs every campaign config of experiments/configs/ in quick mode, and renders its report.
add_test(NAME ConfigsQuick COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_configs_quick.sh $<TARGET_FILE:ritstar> ${PROJECT_SOURCE_DIR})
set_tests_properties(ConfigsQuick PROPERTIES ENVIRONMENT "RITSTAR_DATA_DIR=${RITSTAR_DATA_DIR}" TIMEOUT 1200)

# The model: types, errors, seeded RNG streams, the parallel wrapper (the one door to
# threads: oneTBB or std::thread, RITSTAR_PARALLEL_BACKEND), the
# metric-field and validity interfaces with the closed-form fields, the problem and the result.
# geometry/ builds on this wing alone.
add_library(ritstar_model STATIC
  rng.cpp
  parallel_${RITSTAR_PARALLEL_BACKEND}.cpp
  metric.cpp
  metric_fields.cpp
  problem.cpp)
target_include_directories(ritstar_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ritstar_model PUBLIC ritstar_kernels Eigen3::Eigen)
if(RITSTAR_PARALLEL_BACKEND STREQUAL "tbb")
  target_link_libraries(ritstar_model PRIVATE TBB::tbb)
else()
  find_package(Threads REQUIRED)
  target_link_libraries(ritstar_model PRIVATE Threads::Threads)
endif()

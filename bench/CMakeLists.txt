# One Google Benchmark executable: kernels, the cascade's pieces and whole planner runs.
# ritstar_bench.cpp holds BENCHMARK_MAIN; the other files register their benchmarks at start-up.
add_executable(ritstar_bench ritstar_bench.cpp bench_kernels.cpp bench_neighbours.cpp bench_collision.cpp
               bench_carm.cpp)
target_link_libraries(ritstar_bench PRIVATE ritstar_app benchmark::benchmark)
target_compile_definitions(ritstar_bench PRIVATE RITSTAR_DATA_DIR_DEFAULT="${RITSTAR_DATA_DIR}")
set_target_properties(ritstar_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Types, seeded RNG streams, the parallel wrapper, samplers, graph, neighbours and the planners.
# Metric fields and validity checkers are interfaces here; geometry/ implements them.
add_library(ritstar_core STATIC
  rng.cpp
  parallel.cpp
  metric.cpp
  metric_cache.cpp
  carm.cpp
  edge_evaluator.cpp
  sampler.cpp
  neighbours.cpp
  path_cost.cpp
  planning_support.cpp
  tree.cpp
  problem.cpp
  planner.cpp
  batch_informed_trees.cpp
  snapshot_recorder.cpp
  apt_star.cpp
  bidirectional_graph.cpp
  ait_star.cpp
  eit_star.cpp
  informed_rrt_star.cpp)
target_include_directories(ritstar_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ritstar_core PUBLIC ritstar_kernels Eigen3::Eigen PRIVATE TBB::tbb nanoflann::nanoflann)

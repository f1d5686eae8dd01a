# Search: informed samplers, the neighbour index (the one door to nanoflann), the state tree,
# the heuristic geometry and whitening, the solution record, path refinement, and plot
# snapshots.
add_library(ritstar_search STATIC
  sampler.cpp
  neighbours.cpp
  tree.cpp
  planning_support.cpp
  admissible_set.cpp
  path_refinement.cpp
  snapshot_recorder.cpp)
target_link_libraries(ritstar_search PUBLIC ritstar_evaluation PRIVATE nanoflann::nanoflann)

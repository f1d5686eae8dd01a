# Evaluation: what an edge costs and whether it is free -- the metric cache, CARM, the effective
# metric s G that owns both, the L1/L2/L3 cascade with the collision check, the speculative edge
# batcher over it, and the a-posteriori path cost under the base metric.
add_library(ritstar_evaluation STATIC
  metric_cache.cpp
  carm.cpp
  effective_metric.cpp
  edge_evaluator.cpp
  edge_batcher.cpp
  path_cost.cpp)
target_link_libraries(ritstar_evaluation PUBLIC ritstar_model)

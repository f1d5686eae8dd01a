# The planners: the Planner interface, the settings (common + one aggregate per family) and their
# key = value table (setting_keys), the registry of planners by name, the per-run kit every search
# derives from (RunContext), RIT*/BIT*, Informed RRT*, and the asymmetric bidirectional informed
# trees (AIT*, EIT*, APT*) in informed_trees/.
add_library(ritstar_planners STATIC
  planner.cpp
  settings.cpp
  memory_budget.cpp
  setting_keys.cpp
  registry.cpp
  run_context.cpp
  batch_informed_trees.cpp
  informed_rrt_star.cpp
  informed_trees/bidirectional_graph.cpp
  informed_trees/ait_star.cpp
  informed_trees/eit_star.cpp
  informed_trees/apt_star.cpp)
target_link_libraries(ritstar_planners PUBLIC ritstar_search)

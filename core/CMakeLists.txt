# core/ in four wings, one library each, in the order a batch flows through them
# (docs/architecture.md): model <- evaluation <- search <- planners. A wing links only the wings
# below it, so an include from a lower wing into a higher one fails to build.
add_subdirectory(model)
add_subdirectory(evaluation)
add_subdirectory(search)
add_subdirectory(planners)

# Everything core offers, for a program that plans (the app, the OMPL adapter, benchmarks).
add_library(ritstar_core INTERFACE)
target_link_libraries(ritstar_core INTERFACE ritstar_planners)

# Our one OMPL wrapper, both directions: OMPL's planners on our problems (ompl_bridge, the ompl_*
# planners of the app) and RIT* as an OMPL planner for OMPL's and MoveIt's users (rit_star,
# riemannian_objective: ritstar::ompl in the installed package). The only wing that includes
# OMPL; it plans with core and knows nothing of geometry or the app (scripts/check_layering.py).
add_library(ritstar_ompl STATIC
  ompl_bridge.cpp
  riemannian_objective.cpp
  rit_star.cpp)
target_link_libraries(ritstar_ompl PUBLIC ritstar_core ritstar::ompl_library)
# ompl_bridge.hpp declares the bridge's planners only under it (the app defines it for itself).
target_compile_definitions(ritstar_ompl PRIVATE RITSTAR_HAVE_OMPL)
set_target_properties(ritstar_ompl PROPERTIES EXPORT_NAME ompl)
add_library(ritstar::ompl ALIAS ritstar_ompl)

# The installed public headers compile as C++17 (MoveIt's and many OMPL users' standard): one
# translation unit that includes them all, built as C++17 with every build.
add_library(ritstar_public_headers_cxx17 OBJECT public_headers_cxx17.cpp)
set_target_properties(ritstar_public_headers_cxx17 PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_include_directories(ritstar_public_headers_cxx17 PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(ritstar_public_headers_cxx17 PRIVATE Eigen3::Eigen ritstar::ompl_library)
add_dependencies(ritstar_ompl ritstar_public_headers_cxx17)

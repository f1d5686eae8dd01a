# Meshes, the Embree scene, validity checkers and robots (URDF through urdfdom, kinematics, the
# inertia metric). Built on core's model wing alone: a checker or a metric field needs the
# interfaces, never the planners.
add_library(ritstar_geometry STATIC
  mesh.cpp
  embree_scene.cpp
  point_robot.cpp
  urdf_model.cpp
  robot_kinematics.cpp
  inertia_metric.cpp
  manipulator_checker.cpp
  moveit_scene.cpp
  sphere_cover.cpp)
target_include_directories(ritstar_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ritstar_geometry PUBLIC ritstar_model PRIVATE embree urdfdom::urdfdom_model tinyxml assimp::assimp)

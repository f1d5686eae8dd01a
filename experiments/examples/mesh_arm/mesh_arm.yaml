# A 2-DOF arm whose links are STL, COLLADA and OBJ meshes (mesh_arm.urdf), each covered by
# robot.mesh_spheres spheres, swinging past a pillar it can clear only with the elbow folded.
name: mesh_arm_2d
description: "2-DOF arm with mesh collision links (STL, DAE, OBJ) around a pillar"
robot:
  urdf: mesh_arm.urdf
  mesh_spheres: 24
  armature: 0.05
start: [-1.2, 0.3]
goal: [1.2, -0.3]
planner: {collision.mode: discrete, collision.checks_per_edge: 10, collision.max_step: 0.05}
obstacles:
  - box: {min: [0.68, -0.05, 0.0], max: [0.78, 0.05, 0.4]}

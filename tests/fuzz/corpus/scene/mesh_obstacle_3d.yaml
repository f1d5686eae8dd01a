# A 3-D scene with mesh obstacles beside a box (the fuzz target reads it as a file in
# experiments/environments/, hence the relative paths), and a radial metric.
name: mesh_obstacle_3d
bounds: {lower: [-1, -1, -1], upper: [2, 2, 2]}
start: [-0.5, -0.5, -0.5]
goal: [1.5, 1.5, 1.5]
metric: {type: radial, diagonal: [1, 2, 3], center: [0.5, 0.5, 0.5], beta: 2}
planner:
  collision.max_step: 0.05
obstacles:
  - mesh: {file: ../../tests/fuzz/corpus/obj/cube_quads.obj, scale: 0.5, translate: [0.2, 0.2, 0.2]}
  - mesh: {file: ../../tests/fuzz/corpus/stl/tetra_binary.stl, translate: [0.6, 0.9, 0.1]}
  - box: {min: [1.0, -1.0, -1.0], max: [1.2, 0.5, 2.0]}

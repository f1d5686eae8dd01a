# A 3-D point robot among the obstacles of two MoveIt planning-scene files: every shape kind, in
# the newer layout (object poses, subframes) and the older one (world shape poses). The format and
# the tessellation: experiments/README.md, "MoveIt planning scenes".
name: moveit_every_shape
description: "3-D point robot among MoveIt .scene obstacles (every shape kind, both layouts)"
bounds: {lower: [0, -1, 0], upper: [1, 1, 1]}
start: [0.05, -0.9, 0.5]
goal: [0.95, 0.9, 0.5]
planner: {collision.max_step: 0.02}
obstacles:
  - moveit_scene: {file: every_shape.scene}
  - moveit_scene: {file: every_shape_old_layout.scene, segments: 16}

# 6-D UR10 Drill (Sec. V-A, Table III): a UR10e with a Robotiq 85 gripper standing on a table
# reaches from above a bin beside it into a cluttered shelf, to a pre-grasp of a drill on the
# lower board (gripper base 0.2 m in front of the drill's grip, approaching along -x). The paper's
# scene is "retrieve a drill from a cluttered shelf"; the authors' public code uses a wall on a
# table instead, so this shelf, its clutter and the two configurations are our own (see
# experiments/README.md). Start and goal were found by damped-least-squares inverse kinematics:
#   start: robotiq_85_base_link at (0.07, 0.67, 1.15), approach straight down, above the bin;
#   goal:  robotiq_85_base_link at (-0.60, 0.08, 1.14), approach -x, in front of the drill.
# Metric: G(q) = diag(M(q)) with 1.2 kg m^2 of armature per joint (kappa ~ 12, see README).
name: ur10_drill_6d
description: "6-D UR10 Drill (Table III): UR10e + Robotiq 85 reaching a drill in a cluttered shelf, G(q) = diag(M(q)) with armature"
robot:
  urdf: ../robots/ur10e_robotiq85.urdf
  base: {xyz: [0.0, 0.0, 0.75], rpy: [0, 0, 0]}
  armature: 1.2                 # reflected motor inertia per joint (kg m^2), MuJoCo-style
  metric: diag
  collision_margin: 0.005
  # Body pairs whose bounding capsules overlap in most configurations (1.0, 0.71 and 0.35 of
  # random samples) although the links clear each other, as an SRDF's disable list would.
  ignore_self_collision: [[base_link_inertia, upper_arm_link], [forearm_link, wrist_2_link], [wrist_1_link, wrist_3_link]]
  joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
planner:
  collision.mode: discrete
  collision.checks_per_edge: 10
  collision.max_step: 0.1
  cache_resolution: 3
obstacles:
  # Table (the robot stands on it).
  - box: {min: [-1.10, -0.80, 0.70], max: [0.40, 0.80, 0.75]}
  # Shelf, open towards the robot (+x): sides, back, two boards and the top; the table is its floor.
  - box: {min: [-1.05, -0.47, 0.75], max: [-0.70, -0.45, 1.65]}
  - box: {min: [-1.05, 0.45, 0.75], max: [-0.70, 0.47, 1.65]}
  - box: {min: [-1.07, -0.47, 0.75], max: [-1.05, 0.47, 1.65]}
  - box: {min: [-1.05, -0.45, 1.03], max: [-0.70, 0.45, 1.05]}
  - box: {min: [-1.05, -0.45, 1.35], max: [-0.70, 0.45, 1.37]}
  - box: {min: [-1.05, -0.45, 1.63], max: [-0.70, 0.45, 1.65]}
  # The drill on the lower board: battery, grip, motor housing with the chuck towards the robot.
  - box: {min: [-0.93, 0.04, 1.05], max: [-0.84, 0.12, 1.09]}
  - box: {min: [-0.905, 0.06, 1.09], max: [-0.865, 0.10, 1.20]}
  - box: {min: [-0.95, 0.055, 1.20], max: [-0.80, 0.105, 1.26]}
  # Clutter: boxes and a bottle beside the drill and on the upper board.
  - box: {min: [-1.00, -0.38, 1.05], max: [-0.80, -0.16, 1.21]}
  - box: {min: [-0.95, 0.26, 1.05], max: [-0.86, 0.35, 1.27]}
  - box: {min: [-1.00, -0.20, 1.37], max: [-0.78, 0.10, 1.52]}
  # A bin on the table beside the robot, where the drill is to go.
  - box: {min: [-0.10, 0.55, 0.75], max: [0.25, 0.57, 0.95]}
  - box: {min: [-0.10, 0.78, 0.75], max: [0.25, 0.80, 0.95]}
start: [1.205202, -1.521069, 2.025199, -2.074921, -1.570792, 1.205200]
goal: [0.199341, -1.862762, -2.334286, 1.055455, 1.371453, 0.000000]

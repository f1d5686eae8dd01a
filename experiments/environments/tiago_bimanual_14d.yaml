# 14-D Tiago Pro Bimanual (Sec. V-A, Table III): both 7-DOF arms move from a raised pose beside
# the body to a coordinated pre-grasp of a tall box on the table, with two pillars between the
# robot and the box blocking the direct paths. Base pose, torso height, table and box are the
# authors' (shared/reference/scenes.md); their goal comes from run-time IK and their pillars stand
# beyond the box's sides, out of the arms' way, so the pillars' place and both configurations are
# ours (damped-least-squares IK, position error < 1e-5 m):
#   start: gripper_*_grasping_link at (0.45, -/+0.55, 1.25), approach -x;
#   goal:  the authors' pre-grasp targets, left (0.10, -0.3125, 1.07) rpy (0, 0, pi/2),
#          right (0.10, 0.3125, 1.023) rpy (0, 0, -pi/2).
# Pillars: 0.06 x 0.06 x 0.70 m at x 0.30..0.36, |y| 0.62..0.68, where the grippers sweep on the
# straight start-goal motion.
# Metric: G(q) = diag(M(q)) of both arms (block-diagonal M with base and torso fixed) with
# 0.1 kg m^2 of armature per joint (kappa ~ 18, see README).
name: tiago_bimanual_14d
description: "14-D Tiago Pro Bimanual (Table III): both arms to a pre-grasp of a tall box between pillars, G(q) = diag(M(q)) with armature"
robot:
  urdf: ../robots/tiago_pro.urdf
  base: {xyz: [0.90, 0.0, 0.0], rpy: [0, 0, 3.141592653589793]}
  fixed_joints: {torso_lift_joint: 0.175}
  armature: 0.1                 # reflected motor inertia per joint (kg m^2), MuJoCo-style
  metric: diag
  # The spherical wrist: link 5's and link 7's capsules overlap in every configuration.
  ignore_self_collision: [[arm_left_5_link, arm_left_7_link], [arm_right_5_link, arm_right_7_link]]
  collision_margin: 0.005
planner:
  collision.mode: discrete
  collision.checks_per_edge: 10
  collision.max_step: 0.1
  cache_resolution: 3
obstacles:
  # Table, tall box, and the two pillars.
  - box: {min: [-0.79, -0.82, 0.70], max: [0.21, 0.68, 0.75]}
  - box: {min: [0.04, -0.2425, 0.75], max: [0.16, 0.2425, 1.13]}
  - box: {min: [0.30, 0.62, 0.75], max: [0.36, 0.68, 1.45]}
  - box: {min: [0.30, -0.68, 0.75], max: [0.36, -0.62, 1.45]}
start: [2.009345, -2.131369, -1.092596, -1.191863, 0.377532, -1.015554, 0.411392, -2.008901, -2.130527, 1.094459, -1.191853, -0.373308, -1.015940, -0.410083]
goal: [2.379563, -0.694122, -1.757041, -0.722902, -2.606559, 1.793207, -2.135657, -2.216678, -0.654464, 1.578302, -0.837084, 2.619386, 1.756517, 2.090051]

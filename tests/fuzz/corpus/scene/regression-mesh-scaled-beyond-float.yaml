# A mesh scaled beyond float's range: the same vanishing obstacle as a box beyond it. Now an
# InputError. The path is as seen from experiments/environments/, where the fuzz target places
# its input.
bounds: {lower: [-1, -1, -1], upper: [2, 2, 2]}
start: [-0.5, -0.5, -0.5]
goal: [1.5, 1.5, 1.5]
obstacles:
  - mesh: {file: ../../tests/fuzz/corpus/obj/cube_quads.obj, scale: 1e300}

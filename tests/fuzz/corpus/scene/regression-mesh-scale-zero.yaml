# A mesh scaled by 0 collapsed to a point and vanished from the collision checks. Now an
# InputError.
bounds: {lower: [-1, -1, -1], upper: [2, 2, 2]}
start: [-0.5, -0.5, -0.5]
goal: [1.5, 1.5, 1.5]
obstacles:
  - mesh: {file: ../../tests/fuzz/corpus/stl/tetra_ascii.stl, scale: 0}

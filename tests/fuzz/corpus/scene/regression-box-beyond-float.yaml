# A wall from -1e308 to 1e308: its float vertices were infinite and the wall vanished from the
# collision checks (a path through it, exit 0). Now an InputError.
bounds: {lower: [-1, -1], upper: [1, 1]}
start: [-0.9, -0.9]
goal: [0.9, 0.9]
obstacles:
  - box: {min: [-1e308, 0.1], max: [1e308, 0.2]}

# A planner setting whose key is a list: yaml-cpp's bad-conversion error escaped the loader
# (YamlNode::keys). Now an InputError naming the file, the section and the line.
bounds: {lower: [-1, -1], upper: [1, 1]}
start: [-0.9, -0.9]
goal: [0.9, 0.9]
planner: {[collision.max_step]: 0.05, ~: 1}

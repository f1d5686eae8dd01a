// libFuzzer target: the URDF loader (geometry/urdf_model.hpp) and what a robot scene builds from
// the model right after it (experiments/scenes/robot_environment.cpp): the kinematic tree with its
// collision spheres and bounds, then one evaluation of the sphere centres and the mass matrix at
// the middle of the joint limits. The seeds are the shipped robots (experiments/robots/).
#include <vector>

#include "geometry/robot_kinematics.hpp"
#include "geometry/urdf_model.hpp"
#include "tests/fuzz/fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return ritstar::fuzz::expect_only_input_errors([&] {
    const ritstar::RobotModel model =
        ritstar::parse_urdf_string(ritstar::fuzz::input_text(data, size), "fuzz-input.urdf");
    const ritstar::KinematicTree tree(model, ritstar::KinematicOptions{});
    const auto dof = static_cast<std::size_t>(tree.dof());
    std::vector<double> q(dof);
    for (std::size_t i = 0; i < dof; ++i)
      q[i] = 0.5 * (tree.lower(static_cast<int>(i)) + tree.upper(static_cast<int>(i)));
    std::vector<double> centres(3 * static_cast<std::size_t>(tree.sphere_count()));
    tree.sphere_centres(q.data(), 1, centres.data());
    std::vector<double> mass(dof * dof);
    tree.mass_matrix(q.data(), mass.data());
  });
}

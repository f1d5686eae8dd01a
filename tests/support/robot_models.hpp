#pragma once
// The shipped robot models and helpers over them, for the URDF, kinematics and inertia-metric tests.
// RITSTAR_SOURCE_DIR is the project's source directory (tests/CMakeLists.txt defines it).
#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <vector>

#include "core/model/rng.hpp"
#include "core/model/types.hpp"
#include "geometry/robot_kinematics.hpp"

namespace ritstar::test_support {

inline std::string robot_file(const std::string& name) { return std::string(RITSTAR_SOURCE_DIR) + "/experiments/robots/" + name; }

inline std::vector<double> random_configuration(const KinematicTree& tree, RandomStream& rng) {
  std::vector<double> q(static_cast<std::size_t>(tree.dof()));
  for (int i = 0; i < tree.dof(); ++i) q[static_cast<std::size_t>(i)] = rng.uniform(tree.lower(i), tree.upper(i));
  return q;
}

inline KinematicOptions tiago_options() {
  KinematicOptions o;
  o.base.translation() = Eigen::Vector3d(0.9, 0.0, 0.0);
  o.base.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  o.fixed_joints = {{"torso_lift_joint", 0.175}};
  return o;
}

inline MatrixX our_mass(const KinematicTree& tree, const double* q) {
  const int d = tree.dof();
  std::vector<double> m(static_cast<std::size_t>(d * d));
  tree.mass_matrix(q, m.data());
  return Eigen::Map<const Eigen::Matrix<double, -1, -1, Eigen::RowMajor>>(m.data(), d, d);
}

}  // namespace ritstar::test_support

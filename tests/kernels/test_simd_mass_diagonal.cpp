// The SIMD diag(M(q)) kernel against its scalar reference bit for bit (kernels/simd_mass_diagonal.hpp),
// on batch sizes that are not multiples of any vector width and on every compiled target, for
// random trees with revolute and prismatic joints and branches. The reference against the Eigen
// recursion it reproduces, and against KDL, is in tests/geometry/test_robot_kinematics.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "kernels/simd_mass_diagonal.hpp"
#include "tests/support/simd_targets.hpp"
#include "tests/support/test_random.hpp"

namespace ritstar {
namespace {

using namespace test_support;

// A random tree's arrays: rotations orthonormal (Gram-Schmidt on random rows), unit axes,
// positive masses, symmetric inertias; every third joint prismatic; parents anywhere above.
struct RandomTree {
  std::vector<int> parent;
  std::vector<unsigned char> prismatic;
  std::vector<double> base_rotation, base_position, tree_rotation, tree_translation, axis, mass, com, inertia, armature;

  static void unit(double* v) {
    const double norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int i = 0; i < 3; ++i) v[i] /= norm;
  }
  static void rotation(TestRandom& rng, double* r) {
    double a[3] = {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    double b[3] = {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    unit(a);
    const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    for (int i = 0; i < 3; ++i) b[i] -= dot * a[i];
    unit(b);
    const double c[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    for (int i = 0; i < 3; ++i) {
      r[i] = a[i];
      r[3 + i] = b[i];
      r[6 + i] = c[i];
    }
  }

  RandomTree(int bodies, std::uint64_t seed) {
    TestRandom rng(seed);
    base_rotation.resize(9);
    rotation(rng, base_rotation.data());
    base_position = {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    for (int b = 0; b < bodies; ++b) {
      parent.push_back(b == 0 ? -1 : static_cast<int>(rng.below(static_cast<std::uint64_t>(b))));
      prismatic.push_back(b > 0 && b % 3 == 0 ? 1 : 0);
      double r[9];
      rotation(rng, r);
      tree_rotation.insert(tree_rotation.end(), r, r + 9);
      double a[3] = {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
      unit(a);
      axis.insert(axis.end(), a, a + 3);
      for (int i = 0; i < 3; ++i) {
        tree_translation.push_back(rng.uniform(-0.5, 0.5));
        com.push_back(rng.uniform(-0.2, 0.2));
      }
      mass.push_back(rng.uniform(0.1, 5.0));
      const double d[3] = {rng.uniform(0.01, 0.1), rng.uniform(0.01, 0.1), rng.uniform(0.01, 0.1)};
      const double o[3] = {rng.uniform(-0.005, 0.005), rng.uniform(-0.005, 0.005), rng.uniform(-0.005, 0.005)};
      const double in[9] = {d[0], o[0], o[1], o[0], d[1], o[2], o[1], o[2], d[2]};
      inertia.insert(inertia.end(), in, in + 9);
      if (b > 0) armature.push_back(rng.uniform(0.0, 0.5));
    }
  }

  kernels::MassTree view() const {
    kernels::MassTree t;
    t.bodies = static_cast<int>(parent.size());
    t.parent = parent.data();
    t.prismatic = prismatic.data();
    t.base_rotation = base_rotation.data();
    t.base_position = base_position.data();
    t.tree_rotation = tree_rotation.data();
    t.tree_translation = tree_translation.data();
    t.axis = axis.data();
    t.mass = mass.data();
    t.com = com.data();
    t.inertia = inertia.data();
    t.armature = armature.data();
    return t;
  }
};

TEST(SimdMassDiagonal, MatchesScalarReferenceBitForBitOnAwkwardSizes) {
  for_each_target([&] {
    for (const int bodies : {2, 4, 7, 15, kernels::kMaxMassTreeBodies}) {
      const RandomTree tree(bodies, 300 + static_cast<std::uint64_t>(bodies));
      const int dof = bodies - 1;
      for (const std::size_t n : kAwkwardSizes) {
        // Rows of stride n + 1: the last entry of each output row is the guard.
        const auto q = uniform_values(static_cast<std::size_t>(dof) * (n + 1),
                                      17 * n + static_cast<std::uint64_t>(bodies), -3.2, 3.2);
        std::vector<double> simd_out(static_cast<std::size_t>(dof) * (n + 1), kGuard), scalar_out = simd_out;
        kernels::simd::mass_diagonals(tree.view(), q.data(), n + 1, n, simd_out.data(), n + 1);
        kernels::scalar::mass_diagonals(tree.view(), q.data(), n + 1, n, scalar_out.data(), n + 1);
        for (int i = 0; i < dof; ++i) {
          for (std::size_t k = 0; k < n; ++k) {
            const std::size_t at = static_cast<std::size_t>(i) * (n + 1) + k;
            ASSERT_GT(scalar_out[at], 0.0) << "bodies " << bodies << " n " << n;
            ASSERT_EQ(std::memcmp(&simd_out[at], &scalar_out[at], sizeof(double)), 0)
                << "bodies " << bodies << " n " << n << " M_" << i << i << " at " << k << ": " << simd_out[at] << " vs "
                << scalar_out[at];
          }
          EXPECT_EQ(simd_out[static_cast<std::size_t>(i) * (n + 1) + n], kGuard) << "wrote past the batch, n " << n;
        }
      }
    }
  });
}

TEST(SimdMassDiagonal, TreeTooLargeWritesNothing) {
  const RandomTree tree(kernels::kMaxMassTreeBodies + 1, 5);
  const std::vector<double> q(static_cast<std::size_t>(kernels::kMaxMassTreeBodies) * 3, 0.5);
  std::vector<double> out(q.size(), kGuard);
  kernels::simd::mass_diagonals(tree.view(), q.data(), 3, 3, out.data(), 3);
  kernels::scalar::mass_diagonals(tree.view(), q.data(), 3, 3, out.data(), 3);
  for (const double v : out) EXPECT_EQ(v, kGuard);
}

}  // namespace
}  // namespace ritstar

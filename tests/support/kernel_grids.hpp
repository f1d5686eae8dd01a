#pragma once
// Random regular grids for the tests of the interpolation and KDE kernels.
#include <cstddef>
#include <vector>

#include "kernels/interpolation.hpp"
#include "tests/support/test_random.hpp"

namespace ritstar::test_support {

struct GridStorage {
  std::vector<double> lower, upper;
  kernels::RegularGrid grid;
};

inline GridStorage random_grid(TestRandom& rng, int d, int res) {
  GridStorage g;
  for (int i = 0; i < d; ++i) {
    const double lo = rng.uniform(-3.0, 1.0);
    g.lower.push_back(lo);
    g.upper.push_back(lo + rng.uniform(0.5, 4.0));
  }
  g.grid = kernels::RegularGrid{d, res, g.lower.data(), g.upper.data()};
  return g;
}

inline std::vector<double> node_coordinates(const kernels::RegularGrid& grid, std::size_t node) {
  std::vector<double> x(static_cast<std::size_t>(grid.dim));
  for (int i = grid.dim - 1; i >= 0; --i) {
    const auto j = static_cast<int>(node % static_cast<std::size_t>(grid.res));
    node /= static_cast<std::size_t>(grid.res);
    x[static_cast<std::size_t>(i)] = grid.lower[i] + (grid.upper[i] - grid.lower[i]) * j / (grid.res - 1);
  }
  return x;
}

}  // namespace ritstar::test_support

// Unit tests of multilinear interpolation on regular grids (kernels/interpolation.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "kernels/interpolation.hpp"
#include "tests/support/kernel_grids.hpp"
#include "tests/support/test_random.hpp"

namespace ritstar {
namespace {

using kernels::RegularGrid;
using namespace test_support;

// ----------------------------------------------------------------------------------------------
// Multilinear interpolation
// ----------------------------------------------------------------------------------------------

TEST(MultilinearStencil, ConvexWeightsAndAffineReproductionIn1To4D) {
  TestRandom rng(21);
  for (int d = 1; d <= 4; ++d) {
    for (int trial = 0; trial < 20; ++trial) {
      const int res = 2 + static_cast<int>(rng.below(6));
      const GridStorage g = random_grid(rng, d, res);
      const std::size_t node_count = kernels::grid_node_count(g.grid);
      // An affine function sampled at the nodes.
      std::vector<double> a(static_cast<std::size_t>(d));
      for (auto& ai : a) ai = rng.uniform(-5.0, 5.0);
      const double a0 = rng.uniform(-5.0, 5.0);
      auto affine = [&](const std::vector<double>& x) {
        double f = a0;
        for (int i = 0; i < d; ++i) f += a[static_cast<std::size_t>(i)] * x[static_cast<std::size_t>(i)];
        return f;
      };
      std::vector<double> values(node_count);
      for (std::size_t node = 0; node < node_count; ++node) values[node] = affine(node_coordinates(g.grid, node));

      std::vector<std::size_t> nodes(1u << d);
      std::vector<double> weights(1u << d);
      for (int p = 0; p < 100; ++p) {
        std::vector<double> x(static_cast<std::size_t>(d));
        for (int i = 0; i < d; ++i) x[static_cast<std::size_t>(i)] = rng.uniform(g.lower[static_cast<std::size_t>(i)], g.upper[static_cast<std::size_t>(i)]);
        const int corners = kernels::multilinear_stencil(g.grid, x.data(), nodes.data(), weights.data());
        ASSERT_EQ(corners, 1 << d);
        double weight_sum = 0.0, interpolated = 0.0;
        for (int c = 0; c < corners; ++c) {
          const auto k = static_cast<std::size_t>(c);
          EXPECT_GE(weights[k], 0.0);
          ASSERT_LT(nodes[k], node_count);
          weight_sum += weights[k];
          interpolated += weights[k] * values[nodes[k]];
        }
        EXPECT_NEAR(weight_sum, 1.0, 1e-14);
        EXPECT_NEAR(interpolated, affine(x), 1e-12 * (1.0 + std::abs(affine(x)) + 20.0)) << "d=" << d;
      }
    }
  }
}

TEST(MultilinearStencil, ReproducesBilinearFunctionAndNodeValues) {
  // Multilinear interpolation is exact for x*y (it is in the tensor-product space) and returns
  // node values at nodes: this catches a wrong corner/weight pairing that affine tests can miss.
  TestRandom rng(22);
  const GridStorage g = random_grid(rng, 2, 5);
  const std::size_t node_count = kernels::grid_node_count(g.grid);
  std::vector<double> values(node_count);
  for (std::size_t node = 0; node < node_count; ++node) {
    const auto x = node_coordinates(g.grid, node);
    values[node] = 1.5 * x[0] * x[1] - x[0] + 2.0;
  }
  std::size_t nodes[4];
  double weights[4];
  for (int p = 0; p < 500; ++p) {
    const double x[2] = {rng.uniform(g.lower[0], g.upper[0]), rng.uniform(g.lower[1], g.upper[1])};
    kernels::multilinear_stencil(g.grid, x, nodes, weights);
    double v = 0.0;
    for (int c = 0; c < 4; ++c) v += weights[c] * values[nodes[c]];
    EXPECT_NEAR(v, 1.5 * x[0] * x[1] - x[0] + 2.0, 1e-12);
  }
  for (std::size_t node = 0; node < node_count; ++node) {
    const auto x = node_coordinates(g.grid, node);
    kernels::multilinear_stencil(g.grid, x.data(), nodes, weights);
    double v = 0.0;
    for (int c = 0; c < 4; ++c) v += weights[c] * values[nodes[c]];
    EXPECT_NEAR(v, values[node], 1e-12);
  }
}

TEST(MultilinearStencil, ClampsPointsOutsideTheGrid) {
  TestRandom rng(23);
  for (int d = 1; d <= 4; ++d) {
    const GridStorage g = random_grid(rng, d, 4);
    std::vector<std::size_t> nodes_out(1u << d), nodes_in(1u << d);
    std::vector<double> weights_out(1u << d), weights_in(1u << d);
    for (int p = 0; p < 200; ++p) {
      std::vector<double> x(static_cast<std::size_t>(d)), clamped(static_cast<std::size_t>(d));
      for (int i = 0; i < d; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const double span = g.upper[k] - g.lower[k];
        x[k] = rng.uniform(g.lower[k] - span, g.upper[k] + span);
        clamped[k] = std::clamp(x[k], g.lower[k], g.upper[k]);
      }
      kernels::multilinear_stencil(g.grid, x.data(), nodes_out.data(), weights_out.data());
      kernels::multilinear_stencil(g.grid, clamped.data(), nodes_in.data(), weights_in.data());
      // Same interpolated value of an arbitrary node field.
      double v_out = 0.0, v_in = 0.0, w_sum = 0.0;
      for (std::size_t c = 0; c < nodes_out.size(); ++c) {
        EXPECT_GE(weights_out[c], 0.0);
        EXPECT_LT(nodes_out[c], kernels::grid_node_count(g.grid));
        w_sum += weights_out[c];
        v_out += weights_out[c] * std::sin(1.0 + static_cast<double>(nodes_out[c]));
        v_in += weights_in[c] * std::sin(1.0 + static_cast<double>(nodes_in[c]));
      }
      EXPECT_NEAR(w_sum, 1.0, 1e-14);
      EXPECT_NEAR(v_out, v_in, 1e-12) << "d=" << d;
    }
    // NaN coordinates are clamped to the lower face rather than producing garbage indices.
    std::vector<double> nan_point(static_cast<std::size_t>(d), std::nan(""));
    kernels::multilinear_stencil(g.grid, nan_point.data(), nodes_out.data(), weights_out.data());
    for (std::size_t c = 0; c < nodes_out.size(); ++c) {
      EXPECT_LT(nodes_out[c], kernels::grid_node_count(g.grid));
      EXPECT_FALSE(std::isnan(weights_out[c]));
    }
  }
}

TEST(MultilinearStencil, GridCountsAndIndices) {
  const double lo[3] = {0.0, 0.0, 0.0}, hi[3] = {1.0, 2.0, 3.0};
  const RegularGrid grid{3, 5, lo, hi};
  EXPECT_EQ(kernels::grid_node_count(grid), 125u);
  EXPECT_EQ(kernels::grid_cell_count(grid), 64u);
  const int cell[3] = {1, 2, 3};
  EXPECT_EQ(kernels::grid_corner_node(grid, cell), static_cast<std::size_t>((1 * 5 + 2) * 5 + 3));
  EXPECT_EQ(kernels::grid_cell_index(grid, cell), static_cast<std::size_t>((1 * 4 + 2) * 4 + 3));
  int located[3];
  double local[3];
  const double x[3] = {0.3, 2.0, 0.0};
  kernels::grid_locate(grid, x, located, local);
  EXPECT_EQ(located[0], 1);  // 0.3 * 4 = 1.2
  EXPECT_NEAR(local[0], 0.2, 1e-14);
  EXPECT_EQ(located[1], 3);  // the upper face belongs to the last cell
  EXPECT_DOUBLE_EQ(local[1], 1.0);
  EXPECT_EQ(located[2], 0);
  EXPECT_DOUBLE_EQ(local[2], 0.0);
}

}  // namespace
}  // namespace ritstar

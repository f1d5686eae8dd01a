// Unit tests of the KDE sums of CARM (kernels/kde.hpp): direct, truncated, in a ball and on a grid
// with per-cell bounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "kernels/interpolation.hpp"
#include "kernels/kde.hpp"
#include "tests/support/kernel_grids.hpp"
#include "tests/support/simd_targets.hpp"
#include "tests/support/test_random.hpp"

namespace ritstar {
namespace {

using kernels::RegularGrid;
using namespace test_support;

// ----------------------------------------------------------------------------------------------
// KDE sums
// ----------------------------------------------------------------------------------------------

// Centres stored structure-of-arrays with the given stride (>= n).
std::vector<double> random_centres(TestRandom& rng, const GridStorage& g, std::size_t n, std::size_t stride,
                                   double margin) {
  const int d = g.grid.dim;
  std::vector<double> soa(stride * static_cast<std::size_t>(d), std::nan(""));
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < d; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      soa[kk * stride + i] = rng.uniform(g.lower[kk] - margin, g.upper[kk] + margin);
    }
  return soa;
}

double direct_kde(const std::vector<double>& soa, std::size_t stride, std::size_t n, int d, const double* x,
                  double inv_two_sigma_sq) {
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double r2 = 0.0;
    for (int k = 0; k < d; ++k) {
      const double diff = x[k] - soa[static_cast<std::size_t>(k) * stride + i];
      r2 += diff * diff;
    }
    sum += std::exp(-r2 * inv_two_sigma_sq);
  }
  return sum;
}

TEST(Kde, SumMatchesDirectLoop) {
  TestRandom rng(31);
  for (int d = 1; d <= 5; ++d) {
    const GridStorage g = random_grid(rng, d, 3);
    for (std::size_t n : {std::size_t{1}, std::size_t{7}, std::size_t{33}}) {
      const std::size_t stride = n + 3;  // a stride larger than n: padding must be skipped
      const auto soa = random_centres(rng, g, n, stride, 0.3);
      const double sigma = rng.uniform(0.1, 1.0);
      const double inv = 1.0 / (2.0 * sigma * sigma);
      for (int p = 0; p < 50; ++p) {
        std::vector<double> x(static_cast<std::size_t>(d));
        for (int k = 0; k < d; ++k) x[static_cast<std::size_t>(k)] = rng.uniform(g.lower[static_cast<std::size_t>(k)], g.upper[static_cast<std::size_t>(k)]);
        const double expected = direct_kde(soa, stride, n, d, x.data(), inv);
        const double got = kernels::kde_sum(soa.data(), stride, n, d, x.data(), inv);
        EXPECT_NEAR(got, expected, 1e-13 * (1.0 + expected)) << "d=" << d << " n=" << n;
        EXPECT_GE(got, 0.0);
        EXPECT_LE(got, static_cast<double>(n) * (1.0 + 1e-15));
      }
    }
  }
  // Zero centres: zero.
  const double x[2] = {0.0, 0.0};
  EXPECT_EQ(kernels::kde_sum(nullptr, 0, 0, 2, x, 1.0), 0.0);
}

TEST(Kde, SkippingNegligibleTermsChangesTheSumByLessThanTheBound) {
  // Terms below e^-46 are skipped: the absolute change of the sum is at most n e^-46.
  TestRandom rng(32);
  for (int d : {1, 2, 3, 6, 14}) {
    const GridStorage g = random_grid(rng, d, 3);
    for (std::size_t n : {std::size_t{1}, std::size_t{9}, std::size_t{300}, std::size_t{700}}) {
      const std::size_t stride = n + 5;
      const auto soa = random_centres(rng, g, n, stride, 0.3);
      const double sigma = rng.uniform(0.05, 0.5);
      const double inv = 1.0 / (2.0 * sigma * sigma);
      for (int p = 0; p < 20; ++p) {
        std::vector<double> x(static_cast<std::size_t>(d));
        for (int k = 0; k < d; ++k) x[static_cast<std::size_t>(k)] = rng.uniform(g.lower[static_cast<std::size_t>(k)], g.upper[static_cast<std::size_t>(k)]);
        if (p % 2 == 0)  // next to a centre, where the sum is not negligible
          for (int k = 0; k < d; ++k) x[static_cast<std::size_t>(k)] = soa[static_cast<std::size_t>(k) * stride + static_cast<std::size_t>(p) % n] + 0.3 * sigma;
        const double expected = direct_kde(soa, stride, n, d, x.data(), inv);
        const double got = kernels::kde_sum_skipping_negligible(soa.data(), stride, n, d, x.data(), inv);
        EXPECT_NEAR(got, expected, 1e-13 * expected + static_cast<double>(n) * std::exp(-kernels::kKdeNegligibleExponent))
            << "d=" << d << " n=" << n;
        EXPECT_LE(got, expected * (1 + 1e-13));
      }
    }
  }
}

TEST(Kde, SumsInABallEqualThePerPointSumsBitForBit) {
  // The points of an edge around its midpoint, as EdgeEvaluator passes them.
  TestRandom rng(33);
  for (int d : {2, 3, 6, 14}) {
    const GridStorage g = random_grid(rng, d, 3);
    for (std::size_t n : {std::size_t{0}, std::size_t{5}, std::size_t{257}, std::size_t{1100}}) {
      const std::size_t stride = n + 1;
      const auto soa = random_centres(rng, g, n, stride, 0.2);
      const double sigma = rng.uniform(0.05, 0.4);
      const double inv = 1.0 / (2.0 * sigma * sigma);
      std::vector<double> u(static_cast<std::size_t>(d)), v(static_cast<std::size_t>(d)), mid(static_cast<std::size_t>(d));
      double length = 0.0;
      for (int k = 0; k < d; ++k) {
        const auto kk = static_cast<std::size_t>(k);
        u[kk] = rng.uniform(g.lower[kk], g.upper[kk]);
        v[kk] = u[kk] + rng.uniform(-0.5, 0.5);
        mid[kk] = 0.5 * (u[kk] + v[kk]);
        length += (v[kk] - u[kk]) * (v[kk] - u[kk]);
      }
      const int m = 11;
      std::vector<double> points(static_cast<std::size_t>(m * d)), sums(static_cast<std::size_t>(m));
      for (int p = 0; p < m; ++p)
        for (int k = 0; k < d; ++k) {
          const auto kk = static_cast<std::size_t>(k);
          points[static_cast<std::size_t>(p * d) + kk] = u[kk] + (p / (m - 1.0)) * (v[kk] - u[kk]);
        }
      kernels::kde_sums_in_ball(soa.data(), stride, n, d, points.data(), m, mid.data(), 0.5 * std::sqrt(length), inv,
                                sums.data());
      for (int p = 0; p < m; ++p)
        EXPECT_EQ(sums[static_cast<std::size_t>(p)],
                  kernels::kde_sum_skipping_negligible(soa.data(), stride, n, d, points.data() + p * d, inv))
            << "d=" << d << " n=" << n << " point " << p;
    }
  }
}

// The single-precision first pass keeps every centre with a term: centres placed just inside and
// just outside the cutoff of a node, across the line and beyond its ends (where the filter's
// limits bind), at coordinates far from the origin (where single precision rounds most), with no
// other centre, so each node's sum is a few terms of about e^-46 and one dropped term changes it.
TEST(Kde, SinglePrecisionFirstPassGivesTheSumsBitForBit) {
  for_each_target([&] {
    TestRandom rng(34);
    for (int d : {2, 3, 6, 14}) {
      const auto dd = static_cast<std::size_t>(d);
      for (double offset : {0.0, 3.0, 40.0}) {
        const double sigma = 0.1;
        const double inv = 1.0 / (2.0 * sigma * sigma);
        const double cutoff = kernels::kKdeNegligibleExponent / inv;
        std::vector<double> u(dd), v(dd), mid(dd), e(dd);
        double length = 0.0;
        for (std::size_t k = 0; k < dd; ++k) {
          u[k] = offset + rng.uniform(-1.0, 1.0);
          v[k] = u[k] + rng.uniform(-0.6, 0.6);
          mid[k] = 0.5 * (u[k] + v[k]);
          length += (v[k] - u[k]) * (v[k] - u[k]);
        }
        length = std::sqrt(length);
        for (std::size_t k = 0; k < dd; ++k) e[k] = (v[k] - u[k]) / length;
        const int m = 10;
        std::vector<double> points(static_cast<std::size_t>(m) * dd);
        for (int p = 0; p < m; ++p)
          for (std::size_t k = 0; k < dd; ++k)
            points[static_cast<std::size_t>(p) * dd + k] = u[k] + (p / (m - 1.0)) * (v[k] - u[k]);
        // Centres at distance sqrt(cutoff) (1 -/+ 1e-12) from a node: across the line (a random
        // unit direction orthogonal to e), or along it past the first or last node.
        std::vector<std::vector<double>> placed;
        for (int c = 0; c < 700; ++c) {
          const int p = static_cast<int>(rng.below(static_cast<std::uint64_t>(m)));
          const double* x = points.data() + static_cast<std::size_t>(p) * dd;
          std::vector<double> w(dd);
          const int kind = c % 3;
          if (kind == 0) {
            double along = 0.0, norm = 0.0;
            for (std::size_t k = 0; k < dd; ++k) w[k] = rng.uniform(-1.0, 1.0);
            for (std::size_t k = 0; k < dd; ++k) along += w[k] * e[k];
            for (std::size_t k = 0; k < dd; ++k) w[k] -= along * e[k];
            for (std::size_t k = 0; k < dd; ++k) norm += w[k] * w[k];
            for (std::size_t k = 0; k < dd; ++k) w[k] /= std::sqrt(norm);
          } else {
            x = points.data() + (kind == 1 ? 0 : static_cast<std::size_t>(m - 1) * dd);
            for (std::size_t k = 0; k < dd; ++k) w[k] = kind == 1 ? -e[k] : e[k];
          }
          const double r = std::sqrt(cutoff) * (c % 2 == 0 ? 1.0 - 1e-12 : 1.0 + 1e-12);
          std::vector<double> centre(dd);
          for (std::size_t k = 0; k < dd; ++k) centre[k] = x[k] + r * w[k];
          placed.push_back(centre);
        }
        const std::size_t n = placed.size();
        const std::size_t stride = n + 2;
        std::vector<double> soa(stride * dd, std::nan(""));
        std::vector<float> single(stride * dd, std::nanf(""));
        double max_abs = 0.0;
        for (std::size_t i = 0; i < n; ++i)
          for (std::size_t k = 0; k < dd; ++k) {
            soa[k * stride + i] = placed[i][k];
            single[k * stride + i] = static_cast<float>(placed[i][k]);
            max_abs = std::max(max_abs, std::abs(placed[i][k]));
          }
        std::vector<double> sums(static_cast<std::size_t>(m)), double_pass(static_cast<std::size_t>(m));
        kernels::kde_sums_in_ball(soa.data(), kernels::KdeSinglePrecisionCopy{single.data(), max_abs}, stride, n, d,
                                  points.data(), m, mid.data(), 0.5 * length, inv, sums.data());
        kernels::kde_sums_in_ball(soa.data(), stride, n, d, points.data(), m, mid.data(), 0.5 * length, inv,
                                  double_pass.data());
        int nodes_with_terms = 0;
        for (int p = 0; p < m; ++p) {
          const auto pp = static_cast<std::size_t>(p);
          const double expected =
              kernels::kde_sum_skipping_negligible(soa.data(), stride, n, d, points.data() + pp * dd, inv);
          EXPECT_EQ(sums[pp], expected) << "d=" << d << " offset " << offset << " node " << p;
          EXPECT_EQ(double_pass[pp], expected) << "d=" << d << " offset " << offset << " node " << p;
          nodes_with_terms += expected > 0.0 ? 1 : 0;
        }
        EXPECT_GE(nodes_with_terms, m / 2) << "d=" << d;  // the placed centres do contribute
      }
    }
  });
}

struct GridSums {
  std::vector<double> nodes, lower, upper;
};

GridSums accumulate(const RegularGrid& grid, const std::vector<double>& soa, std::size_t stride, std::size_t n,
                    double inv) {
  GridSums s;
  s.nodes.assign(kernels::grid_node_count(grid), 0.0);
  s.lower.assign(kernels::grid_cell_count(grid), 0.0);
  s.upper.assign(kernels::grid_cell_count(grid), 0.0);
  std::vector<double> scratch(kernels::kde_grid_scratch_size(grid, n));
  kernels::kde_accumulate_on_grid(grid, soa.data(), stride, n, inv, s.nodes.data(), s.lower.data(), s.upper.data(),
                                  scratch.data());
  return s;
}

// Decodes a flattened cell index into the cell's closed box.
void cell_box(const RegularGrid& grid, std::size_t cell, std::vector<double>& lo, std::vector<double>& hi) {
  lo.resize(static_cast<std::size_t>(grid.dim));
  hi.resize(static_cast<std::size_t>(grid.dim));
  for (int i = grid.dim - 1; i >= 0; --i) {
    const auto j = static_cast<int>(cell % static_cast<std::size_t>(grid.res - 1));
    cell /= static_cast<std::size_t>(grid.res - 1);
    const double h = (grid.upper[i] - grid.lower[i]) / (grid.res - 1);
    lo[static_cast<std::size_t>(i)] = grid.lower[i] + h * j;
    hi[static_cast<std::size_t>(i)] = grid.lower[i] + h * (j + 1);
  }
}

class KdeGrid : public ::testing::TestWithParam<std::tuple<int, std::size_t>> {};

TEST_P(KdeGrid, NodeSumsMatchKdeSumAndCellBoundsHold) {
  const int d = std::get<0>(GetParam());
  const std::size_t n = std::get<1>(GetParam());
  TestRandom rng(32 + static_cast<std::uint64_t>(d) * 100 + n);
  const int res = d == 2 ? 9 : 5;
  const GridStorage g = random_grid(rng, d, res);
  const std::size_t stride = n + 5;
  const auto soa = random_centres(rng, g, n, stride, 0.5);
  // A bandwidth comparable to the cell size, so the bounds are neither trivial nor loose.
  const double sigma = 0.5 * (g.upper[0] - g.lower[0]) / (res - 1);
  const double inv = 1.0 / (2.0 * sigma * sigma);
  const GridSums s = accumulate(g.grid, soa, stride, n, inv);

  for (std::size_t node = 0; node < s.nodes.size(); ++node) {
    const auto x = node_coordinates(g.grid, node);
    const double expected = kernels::kde_sum(soa.data(), stride, n, d, x.data(), inv);
    EXPECT_NEAR(s.nodes[node], expected, 1e-12 * (1.0 + expected)) << "node " << node;
  }

  std::vector<double> lo, hi, x(static_cast<std::size_t>(d));
  double tightest_lower_gap = 1e300, tightest_upper_gap = 1e300;
  for (std::size_t cell = 0; cell < s.lower.size(); ++cell) {
    cell_box(g.grid, cell, lo, hi);
    EXPECT_LE(s.lower[cell], s.upper[cell]) << "cell " << cell;
    EXPECT_GE(s.lower[cell], 0.0);
    for (int p = 0; p < 60; ++p) {
      for (int k = 0; k < d; ++k) {
        const auto kk = static_cast<std::size_t>(k);
        // The first 2^d points are the cell's corners, the rest uniform in the cell.
        const double u = p < (1 << d) ? static_cast<double>((p >> k) & 1) : rng.uniform01();
        x[kk] = lo[kk] + u * (hi[kk] - lo[kk]);
      }
      const double value = kernels::kde_sum(soa.data(), stride, n, d, x.data(), inv);
      EXPECT_LE(s.lower[cell], value * (1.0 + 1e-12) + 1e-300) << "cell " << cell;
      EXPECT_GE(s.upper[cell] * (1.0 + 1e-12) + 1e-300, value) << "cell " << cell;
      tightest_lower_gap = std::min(tightest_lower_gap, value - s.lower[cell]);
      tightest_upper_gap = std::min(tightest_upper_gap, s.upper[cell] - value);
    }
  }
  // The bounds are attained in the limit (at the nearest / farthest corner for a single centre);
  // a sanity check that they are not something trivial like [0, n].
  EXPECT_LT(tightest_upper_gap, 0.5 * static_cast<double>(n));
  if (n == 1) {
    // For one centre both bounds are attained at cell points (the corners or the centre's
    // projection): the gaps found by random sampling including corners are small somewhere.
    EXPECT_LT(tightest_lower_gap, 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, KdeGrid,
                         ::testing::Combine(::testing::Values(2, 3),
                                            ::testing::Values(std::size_t{1}, std::size_t{7}, std::size_t{33})));

TEST(Kde, CoarsestGridOneCellPerAxis) {
  // res = 2: one cell per axis, the nodes are the box's corners.
  TestRandom rng(35);
  for (int d = 1; d <= 4; ++d) {
    const GridStorage g = random_grid(rng, d, 2);
    const std::size_t n = 7;
    const auto soa = random_centres(rng, g, n, n, 0.5);
    const double inv = 1.0 / (2.0 * 0.7 * 0.7);
    const GridSums s = accumulate(g.grid, soa, n, n, inv);
    ASSERT_EQ(s.nodes.size(), static_cast<std::size_t>(1 << d));
    ASSERT_EQ(s.lower.size(), 1u);
    double node_min = 1e300, node_max = 0.0;
    for (std::size_t node = 0; node < s.nodes.size(); ++node) {
      const auto x = node_coordinates(g.grid, node);
      const double expected = kernels::kde_sum(soa.data(), n, n, d, x.data(), inv);
      EXPECT_NEAR(s.nodes[node], expected, 1e-12 * (1 + expected)) << "d=" << d;
      node_min = std::min(node_min, expected);
      node_max = std::max(node_max, expected);
    }
    EXPECT_LE(s.lower[0], node_min * (1 + 1e-12));
    EXPECT_GE(s.upper[0] * (1 + 1e-12), node_max);
  }
}

TEST(Kde, SingleCentreCellBoundsAreExactNearestAndFarthest) {
  // One centre inside a 2-D grid: the upper bound of the cell containing it is exp(0) = 1 and the
  // lower bound is the kernel at the farthest corner.
  const double lo[2] = {0.0, 0.0}, hi[2] = {1.0, 1.0};
  const RegularGrid grid{2, 3, lo, hi};  // cells of 0.5
  const std::vector<double> soa = {0.1, 0.2};  // centre (0.1, 0.2), stride 1
  const double inv = 1.0 / (2.0 * 0.3 * 0.3);
  const GridSums s = accumulate(grid, soa, 1, 1, inv);
  EXPECT_NEAR(s.upper[0], 1.0, 1e-15);
  const double far2 = 0.4 * 0.4 + 0.3 * 0.3;  // corner (0.5, 0.5)
  EXPECT_NEAR(s.lower[0], std::exp(-far2 * inv), 1e-15);
  // Cell (1, 1) = [0.5, 1]^2: nearest (0.5, 0.5), farthest (1, 1).
  EXPECT_NEAR(s.upper[3], std::exp(-(0.4 * 0.4 + 0.3 * 0.3) * inv), 1e-15);
  EXPECT_NEAR(s.lower[3], std::exp(-(0.9 * 0.9 + 0.8 * 0.8) * inv), 1e-15);
}

TEST(Kde, AccumulationInTwoInstalmentsEqualsOne) {
  TestRandom rng(33);
  for (int d : {2, 3}) {
    const GridStorage g = random_grid(rng, d, d == 2 ? 8 : 5);
    const std::size_t n = 33, first = 13, second = n - first;
    const auto soa = random_centres(rng, g, n, n, 0.2);
    const double inv = 1.0 / (2.0 * 0.4 * 0.4);
    const GridSums all = accumulate(g.grid, soa, n, n, inv);

    // The same centres split into two structure-of-arrays blocks.
    std::vector<double> a(first * static_cast<std::size_t>(d)), b(second * static_cast<std::size_t>(d));
    for (int k = 0; k < d; ++k)
      for (std::size_t i = 0; i < n; ++i) {
        const double c = soa[static_cast<std::size_t>(k) * n + i];
        if (i < first) a[static_cast<std::size_t>(k) * first + i] = c;
        else b[static_cast<std::size_t>(k) * second + (i - first)] = c;
      }
    GridSums two;
    two.nodes.assign(all.nodes.size(), 0.0);
    two.lower.assign(all.lower.size(), 0.0);
    two.upper.assign(all.upper.size(), 0.0);
    std::vector<double> scratch(kernels::kde_grid_scratch_size(g.grid, first));
    kernels::kde_accumulate_on_grid(g.grid, a.data(), first, first, inv, two.nodes.data(), two.lower.data(),
                                    two.upper.data(), scratch.data());
    scratch.assign(kernels::kde_grid_scratch_size(g.grid, second), 0.0);
    kernels::kde_accumulate_on_grid(g.grid, b.data(), second, second, inv, two.nodes.data(), two.lower.data(),
                                    two.upper.data(), scratch.data());
    for (std::size_t j = 0; j < all.nodes.size(); ++j) EXPECT_NEAR(two.nodes[j], all.nodes[j], 1e-12 * (1 + all.nodes[j]));
    for (std::size_t c = 0; c < all.lower.size(); ++c) {
      EXPECT_NEAR(two.lower[c], all.lower[c], 1e-12 * (1 + all.lower[c]));
      EXPECT_NEAR(two.upper[c], all.upper[c], 1e-12 * (1 + all.upper[c]));
    }
  }
}

TEST(Kde, NullOutputsAreSkippedAndZeroCentresAddNothing) {
  TestRandom rng(34);
  const GridStorage g = random_grid(rng, 3, 4);
  const std::size_t n = 7;
  const auto soa = random_centres(rng, g, n, n, 0.0);
  const double inv = 2.0;
  const GridSums full = accumulate(g.grid, soa, n, n, inv);
  std::vector<double> nodes(full.nodes.size(), 0.0);
  std::vector<double> scratch(kernels::kde_grid_scratch_size(g.grid, n));
  kernels::kde_accumulate_on_grid(g.grid, soa.data(), n, n, inv, nodes.data(), nullptr, nullptr, scratch.data());
  for (std::size_t j = 0; j < nodes.size(); ++j) EXPECT_NEAR(nodes[j], full.nodes[j], 1e-13 * (1 + full.nodes[j]));
  std::vector<double> upper(full.upper.size(), 0.0);
  kernels::kde_accumulate_on_grid(g.grid, soa.data(), n, n, inv, nullptr, nullptr, upper.data(), scratch.data());
  for (std::size_t c = 0; c < upper.size(); ++c) EXPECT_NEAR(upper[c], full.upper[c], 1e-13 * (1 + full.upper[c]));
  // n = 0 leaves the outputs untouched.
  std::vector<double> untouched(nodes);
  kernels::kde_accumulate_on_grid(g.grid, soa.data(), n, 0, inv, untouched.data(), nullptr, nullptr, scratch.data());
  EXPECT_EQ(untouched, nodes);
}

}  // namespace
}  // namespace ritstar

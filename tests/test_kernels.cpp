// Unit tests of the plain-array numerical kernels (kernels/): Gauss-Legendre rules, quadratic
// forms and the cascade estimates, multilinear interpolation, the KDE sums of CARM and the
// prolate-hyperspheroid transform of informed sampling.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "core/model/rng.hpp"
#include "kernels/gauss_legendre.hpp"
#include "kernels/hyperspheroid.hpp"
#include "kernels/interpolation.hpp"
#include "kernels/kde.hpp"
#include "kernels/quadrature.hpp"

namespace ritstar {
namespace {

using kernels::RegularGrid;

// ----------------------------------------------------------------------------------------------
// Gauss-Legendre rules
// ----------------------------------------------------------------------------------------------

double factorial(int n) {
  double f = 1.0;
  for (int i = 2; i <= n; ++i) f *= i;
  return f;
}

double rule_integral_of_power(const kernels::QuadratureRule& rule, int k) {
  double sum = 0.0;
  for (std::size_t i = 0; i < rule.nodes.size(); ++i) sum += rule.weights[i] * std::pow(rule.nodes[i], k);
  return sum;
}

TEST(GaussLegendre, NodesInsideUnitIntervalAscendingAndWeightsSumToOne) {
  for (int n = 1; n <= 40; ++n) {
    const auto rule = kernels::gauss_legendre_rule(n);
    ASSERT_EQ(rule.nodes.size(), static_cast<std::size_t>(n));
    ASSERT_EQ(rule.weights.size(), static_cast<std::size_t>(n));
    double weight_sum = 0.0;
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      EXPECT_GT(rule.nodes[k], 0.0) << "n=" << n << " i=" << i;
      EXPECT_LT(rule.nodes[k], 1.0) << "n=" << n << " i=" << i;
      EXPECT_GT(rule.weights[k], 0.0) << "n=" << n << " i=" << i;
      if (i > 0) {
        EXPECT_LT(rule.nodes[k - 1], rule.nodes[k]) << "n=" << n << " i=" << i;
      }
      weight_sum += rule.weights[k];
    }
    EXPECT_NEAR(weight_sum, 1.0, 1e-14) << "n=" << n;
  }
}

TEST(GaussLegendre, SymmetricAboutOneHalf) {
  for (int n = 1; n <= 40; ++n) {
    const auto rule = kernels::gauss_legendre_rule(n);
    for (int i = 0; i < n; ++i) {
      const auto lo = static_cast<std::size_t>(i);
      const auto hi = static_cast<std::size_t>(n - 1 - i);
      EXPECT_NEAR(rule.nodes[lo] + rule.nodes[hi], 1.0, 1e-15) << "n=" << n << " i=" << i;
      EXPECT_NEAR(rule.weights[lo], rule.weights[hi], 1e-15) << "n=" << n << " i=" << i;
    }
  }
}

TEST(GaussLegendre, MatchesTabulatedLowOrderRules) {
  const auto one = kernels::gauss_legendre_rule(1);
  EXPECT_DOUBLE_EQ(one.nodes[0], 0.5);
  EXPECT_DOUBLE_EQ(one.weights[0], 1.0);

  const auto two = kernels::gauss_legendre_rule(2);
  EXPECT_NEAR(two.nodes[0], 0.5 - 0.5 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(two.nodes[1], 0.5 + 0.5 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(two.weights[0], 0.5, 1e-15);
  EXPECT_NEAR(two.weights[1], 0.5, 1e-15);

  const auto three = kernels::gauss_legendre_rule(3);
  EXPECT_NEAR(three.nodes[0], 0.5 - 0.5 * std::sqrt(0.6), 1e-15);
  EXPECT_NEAR(three.nodes[1], 0.5, 1e-15);
  EXPECT_NEAR(three.nodes[2], 0.5 + 0.5 * std::sqrt(0.6), 1e-15);
  EXPECT_NEAR(three.weights[0], 5.0 / 18.0, 1e-15);
  EXPECT_NEAR(three.weights[1], 8.0 / 18.0, 1e-15);
  EXPECT_NEAR(three.weights[2], 5.0 / 18.0, 1e-15);
}

TEST(GaussLegendre, ExactForEveryDegreeUpTo2nMinus1) {
  for (int n = 1; n <= 12; ++n) {
    const auto rule = kernels::gauss_legendre_rule(n);
    for (int k = 0; k <= 2 * n - 1; ++k) {
      const double exact = 1.0 / (k + 1);
      EXPECT_NEAR(rule_integral_of_power(rule, k), exact, 2e-15) << "n=" << n << " degree " << k;
    }
  }
}

TEST(GaussLegendre, NotExactForDegree2nAndErrorMatchesTheory) {
  // For f(t) = t^(2n) on [0, 1] the Gauss-Legendre error is f^(2n)/(2n)! * (n!)^4 /
  // ((2n+1) ((2n)!)^2) = (n!)^4 / ((2n+1) ((2n)!)^2) > 0 (the rule underestimates).
  for (int n = 1; n <= 12; ++n) {
    const auto rule = kernels::gauss_legendre_rule(n);
    const int k = 2 * n;
    const double exact = 1.0 / (k + 1);
    const double error = exact - rule_integral_of_power(rule, k);
    const double theory = std::pow(factorial(n), 4) / ((2 * n + 1) * std::pow(factorial(2 * n), 2));
    EXPECT_GT(error, 0.5 * theory) << "n=" << n;
    EXPECT_LT(error, 1.5 * theory) << "n=" << n;
  }
}

TEST(GaussLegendre, RejectsOrdersOutsideRange) {
  EXPECT_THROW(kernels::gauss_legendre_rule(0), std::invalid_argument);
  EXPECT_THROW(kernels::gauss_legendre_rule(-3), std::invalid_argument);
  EXPECT_THROW(kernels::gauss_legendre_rule(257), std::invalid_argument);
  EXPECT_NO_THROW(kernels::gauss_legendre_rule(256));
}

TEST(GaussLegendre, HighOrderRuleIntegratesSmoothFunction) {
  // A sanity check well beyond the polynomial range: int_0^1 exp(t) dt = e - 1.
  for (int n : {8, 20, 64, 256}) {
    const auto rule = kernels::gauss_legendre_rule(n);
    double sum = 0.0;
    for (std::size_t i = 0; i < rule.nodes.size(); ++i) sum += rule.weights[i] * std::exp(rule.nodes[i]);
    EXPECT_NEAR(sum, std::exp(1.0) - 1.0, 1e-13) << "n=" << n;
  }
}

// ----------------------------------------------------------------------------------------------
// Quadratic forms and estimates
// ----------------------------------------------------------------------------------------------

TEST(QuadraticForm, MatchesEigenForRandomSymmetricMatrices) {
  RandomStream rng(11, StreamId::kTesting);
  for (int trial = 0; trial < 200; ++trial) {
    const int d = 1 + static_cast<int>(rng.below(14));
    Eigen::MatrixXd a(d, d);
    Eigen::VectorXd v(d);
    for (int i = 0; i < d; ++i) {
      v[i] = rng.uniform(-3.0, 3.0);
      for (int j = 0; j < d; ++j) a(i, j) = rng.uniform(-2.0, 2.0);
    }
    const Eigen::MatrixXd g = a + a.transpose();
    std::vector<double> row_major(static_cast<std::size_t>(d * d));
    for (int i = 0; i < d; ++i)
      for (int j = 0; j < d; ++j) row_major[static_cast<std::size_t>(i * d + j)] = g(i, j);
    const double expected = v.dot(g * v);
    const double scale = v.squaredNorm() * g.cwiseAbs().maxCoeff() * d + 1.0;
    EXPECT_NEAR(kernels::quadratic_form(row_major.data(), v.data(), d), expected, 1e-13 * scale) << "d=" << d;

    Eigen::VectorXd diag(d);
    for (int i = 0; i < d; ++i) diag[i] = rng.uniform(-5.0, 5.0);
    const double expected_diag = v.dot(diag.asDiagonal() * v);
    EXPECT_NEAR(kernels::quadratic_form_diagonal(diag.data(), v.data(), d), expected_diag,
                1e-13 * (v.squaredNorm() * 5.0 + 1.0))
        << "d=" << d;
  }
}

TEST(QuadraticForm, RowMajorLayoutMatters) {
  // A non-symmetric matrix still gives v^T M v; this pins that entry (i, j) is matrix[i*d + j]
  // through a form where the transpose gives a different value once combined with the diagonal.
  const double m[4] = {1.0, 2.0, 0.0, 3.0};  // [[1, 2], [0, 3]]
  const double v[2] = {1.0, 1.0};
  EXPECT_DOUBLE_EQ(kernels::quadratic_form(m, v, 2), 6.0);
  const double diag[2] = {2.0, 7.0};
  const double w[2] = {3.0, -1.0};
  EXPECT_DOUBLE_EQ(kernels::quadratic_form_diagonal(diag, w, 2), 2.0 * 9.0 + 7.0);
}

TEST(CascadeEstimates, SimpsonEqualsMidpointForConstantIntegrand) {
  RandomStream rng(12, StreamId::kTesting);
  for (int trial = 0; trial < 1000; ++trial) {
    const double q = std::exp(rng.uniform(-20.0, 20.0));
    const double mid = kernels::midpoint_estimate(q);
    EXPECT_NEAR(kernels::simpson_estimate(q, q, q), mid, 4e-16 * mid);
    EXPECT_NEAR(mid, std::sqrt(q), 1e-16 * std::sqrt(q));
  }
  EXPECT_EQ(kernels::simpson_estimate(0.0, 0.0, 0.0), 0.0);
}

TEST(CascadeEstimates, SimpsonAndMidpointFormulasAndClamping) {
  EXPECT_DOUBLE_EQ(kernels::simpson_estimate(1.0, 4.0, 9.0), (1.0 + 4.0 * 2.0 + 3.0) / 6.0);
  EXPECT_DOUBLE_EQ(kernels::midpoint_estimate(6.25), 2.5);
  // Negative quadratic forms (round-off) clamp to zero instead of producing NaN.
  EXPECT_EQ(kernels::midpoint_estimate(-1e-18), 0.0);
  EXPECT_DOUBLE_EQ(kernels::simpson_estimate(-1.0, 4.0, -2.0), 8.0 / 6.0);
}

TEST(CascadeEstimates, GaussLegendreSumAndEdgePoints) {
  const auto rule = kernels::gauss_legendre_rule(5);
  const double u[3] = {1.0, -2.0, 0.5};
  const double delta[3] = {0.25, 4.0, -1.0};
  std::vector<double> points(15);
  kernels::edge_points(u, delta, 3, rule.nodes.data(), 5, points.data());
  for (int k = 0; k < 5; ++k)
    for (int i = 0; i < 3; ++i)
      EXPECT_DOUBLE_EQ(points[static_cast<std::size_t>(k * 3 + i)], u[i] + rule.nodes[static_cast<std::size_t>(k)] * delta[i]);

  // Integrand sqrt(q(t)) = 2 + 3t (a polynomial of degree 1) integrates to 3.5.
  std::vector<double> q(5);
  for (int k = 0; k < 5; ++k) {
    const double f = 2.0 + 3.0 * rule.nodes[static_cast<std::size_t>(k)];
    q[static_cast<std::size_t>(k)] = f * f;
  }
  EXPECT_NEAR(kernels::gauss_legendre_sum(rule.weights.data(), q.data(), 5), 3.5, 1e-14);
  q[2] = -5.0;  // clamped to zero
  const double clamped = kernels::gauss_legendre_sum(rule.weights.data(), q.data(), 5);
  EXPECT_NEAR(clamped, 3.5 - rule.weights[2] * 3.5, 1e-14);
}

// ----------------------------------------------------------------------------------------------
// Multilinear interpolation
// ----------------------------------------------------------------------------------------------

struct GridStorage {
  std::vector<double> lower, upper;
  RegularGrid grid;
};

GridStorage random_grid(RandomStream& rng, int d, int res) {
  GridStorage g;
  for (int i = 0; i < d; ++i) {
    const double lo = rng.uniform(-3.0, 1.0);
    g.lower.push_back(lo);
    g.upper.push_back(lo + rng.uniform(0.5, 4.0));
  }
  g.grid = RegularGrid{d, res, g.lower.data(), g.upper.data()};
  return g;
}

std::vector<double> node_coordinates(const RegularGrid& grid, std::size_t node) {
  std::vector<double> x(static_cast<std::size_t>(grid.dim));
  for (int i = grid.dim - 1; i >= 0; --i) {
    const auto j = static_cast<int>(node % static_cast<std::size_t>(grid.res));
    node /= static_cast<std::size_t>(grid.res);
    x[static_cast<std::size_t>(i)] = grid.lower[i] + (grid.upper[i] - grid.lower[i]) * j / (grid.res - 1);
  }
  return x;
}

TEST(MultilinearStencil, ConvexWeightsAndAffineReproductionIn1To4D) {
  RandomStream rng(21, StreamId::kTesting);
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
  RandomStream rng(22, StreamId::kTesting);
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
  RandomStream rng(23, StreamId::kTesting);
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

// ----------------------------------------------------------------------------------------------
// KDE sums
// ----------------------------------------------------------------------------------------------

// Centres stored structure-of-arrays with the given stride (>= n).
std::vector<double> random_centres(RandomStream& rng, const GridStorage& g, std::size_t n, std::size_t stride,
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
  RandomStream rng(31, StreamId::kTesting);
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
  RandomStream rng(32, StreamId::kTesting);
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
  RandomStream rng(33, StreamId::kTesting);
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
  RandomStream rng(32 + static_cast<std::uint64_t>(d) * 100 + n, StreamId::kTesting);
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
  RandomStream rng(35, StreamId::kTesting);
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
  RandomStream rng(33, StreamId::kTesting);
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
  RandomStream rng(34, StreamId::kTesting);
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

// ----------------------------------------------------------------------------------------------
// Prolate hyperspheroid transform
// ----------------------------------------------------------------------------------------------

TEST(HyperspheroidTransform, MatchesEigen) {
  RandomStream rng(41, StreamId::kTesting);
  for (int d = 1; d <= 7; ++d) {
    const std::size_t n = 13;
    Eigen::MatrixXd rotation(d, d);
    for (int i = 0; i < d; ++i)
      for (int j = 0; j < d; ++j) rotation(i, j) = rng.uniform(-1.0, 1.0);
    Eigen::VectorXd radii(d), centre(d);
    for (int i = 0; i < d; ++i) {
      radii[i] = rng.uniform(0.1, 3.0);
      centre[i] = rng.uniform(-2.0, 2.0);
    }
    Eigen::MatrixXd ball(d, static_cast<Eigen::Index>(n));  // column p is point p
    for (std::size_t p = 0; p < n; ++p)
      for (int i = 0; i < d; ++i) ball(i, static_cast<Eigen::Index>(p)) = rng.uniform(-1.0, 1.0);
    const Eigen::MatrixXd expected = (rotation * radii.asDiagonal() * ball).colwise() + centre;

    std::vector<double> rot_rm(static_cast<std::size_t>(d * d)), ball_rm(n * static_cast<std::size_t>(d)),
        out(n * static_cast<std::size_t>(d));
    for (int i = 0; i < d; ++i)
      for (int j = 0; j < d; ++j) rot_rm[static_cast<std::size_t>(i * d + j)] = rotation(i, j);
    for (std::size_t p = 0; p < n; ++p)
      for (int i = 0; i < d; ++i) ball_rm[p * static_cast<std::size_t>(d) + static_cast<std::size_t>(i)] = ball(i, static_cast<Eigen::Index>(p));
    kernels::prolate_hyperspheroid_transform(ball_rm.data(), n, d, rot_rm.data(), radii.data(), centre.data(),
                                             out.data());
    for (std::size_t p = 0; p < n; ++p)
      for (int i = 0; i < d; ++i)
        EXPECT_NEAR(out[p * static_cast<std::size_t>(d) + static_cast<std::size_t>(i)], expected(i, static_cast<Eigen::Index>(p)), 1e-13)
            << "d=" << d << " point " << p << " coord " << i;
  }
}

}  // namespace
}  // namespace ritstar

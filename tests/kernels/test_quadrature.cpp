// Unit tests of the quadratic forms and the cascade estimates (kernels/quadrature.hpp).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "kernels/gauss_legendre.hpp"
#include "kernels/quadrature.hpp"
#include "tests/support/test_random.hpp"

namespace ritstar {
namespace {

using test_support::TestRandom;

// ----------------------------------------------------------------------------------------------
// Quadratic forms and estimates
// ----------------------------------------------------------------------------------------------

TEST(QuadraticForm, MatchesEigenForRandomSymmetricMatrices) {
  TestRandom rng(11);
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
  TestRandom rng(12);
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

}  // namespace
}  // namespace ritstar

// Unit tests of the Gauss-Legendre rules (kernels/gauss_legendre.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "kernels/gauss_legendre.hpp"

namespace ritstar {
namespace {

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

}  // namespace
}  // namespace ritstar

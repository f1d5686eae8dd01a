// Unit tests of the closed-form metric fields (core/model/metric_fields.hpp): the constant metric's
// validation and bounds, and the radial conformal field of Sec. IV-A with its box bounds.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/model/error.hpp"
#include "core/model/metric_fields.hpp"
#include "core/model/rng.hpp"
#include "core/model/types.hpp"
#include "tests/support/test_metrics.hpp"

namespace ritstar {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

using namespace test_support;

// ----------------------------------------------------------------------------------------------
// ConstantMetric
// ----------------------------------------------------------------------------------------------

void expect_metric_input_error(const MatrixX& m, const std::string& what) {
  try {
    ConstantMetric metric(m);
    ADD_FAILURE() << what << ": accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.input(), "metric") << what;
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": wrong exception type: " << e.what();
  }
}

TEST(ConstantMetric, RejectsInvalidMatrices) {
  MatrixX m(2, 2);
  m << 1.0, 0.0, 0.0, -1.0;
  expect_metric_input_error(m, "indefinite");
  m << 1.0, 0.0, 0.0, 0.0;
  expect_metric_input_error(m, "singular");
  m << 1.0, 2.0, 2.0, 1.0;  // eigenvalues 3 and -1
  expect_metric_input_error(m, "symmetric but not positive definite");
  m << 2.0, 0.5, 0.0, 2.0;
  expect_metric_input_error(m, "non-symmetric");
  m << 2.0, kNaN, kNaN, 2.0;
  expect_metric_input_error(m, "NaN off-diagonal");
  m << kNaN, 0.0, 0.0, 1.0;
  expect_metric_input_error(m, "NaN diagonal");
  m << kInf, 0.0, 0.0, 1.0;
  expect_metric_input_error(m, "infinite");
  expect_metric_input_error(MatrixX(2, 3), "non-square");
  expect_metric_input_error(MatrixX(0, 0), "empty");
  MatrixX bad3 = MatrixX::Identity(3, 3);
  bad3(2, 2) = -1e-9;
  expect_metric_input_error(bad3, "3-D slightly indefinite");
}

TEST(ConstantMetric, EvaluatesAndBoundsAnSpdMatrix) {
  RandomStream rng(1, StreamId::kTesting);
  for (int trial = 0; trial < 50; ++trial) {
    const int d = 1 + static_cast<int>(rng.below(6));
    const MatrixX g = trial % 2 ? random_spd(rng, d) : random_diagonal(rng, d);
    const ConstantMetric metric(g);
    EXPECT_TRUE(metric.is_constant());
    EXPECT_EQ(metric.is_diagonal(), trial % 2 == 0 || d == 1);
    EXPECT_EQ(metric.dim(), d);
    const VectorX x = random_vector(rng, d, -5, 5), delta = random_vector(rng, d, -2, 2);
    std::vector<double> out(static_cast<std::size_t>(d * d));
    metric.evaluate(x.data(), out.data());
    for (int i = 0; i < d; ++i)
      for (int j = 0; j < d; ++j) EXPECT_EQ(out[static_cast<std::size_t>(i * d + j)], g(i, j));
    EXPECT_NEAR(metric.quadratic_form(x.data(), delta.data()), delta.dot(g * delta), 1e-12 * (1 + delta.squaredNorm() * g.norm()));
    Eigen::SelfAdjointEigenSolver<MatrixX> eig(g);
    const EigenBounds b = metric.eigen_bounds(x.data(), x.data());
    EXPECT_NEAR(b.lower, eig.eigenvalues().minCoeff(), 1e-12 * eig.eigenvalues().maxCoeff());
    EXPECT_NEAR(b.upper, eig.eigenvalues().maxCoeff(), 1e-12 * eig.eigenvalues().maxCoeff());
    EXPECT_TRUE(is_spd_at(metric, x.data()));
    EXPECT_FALSE(metric.describe().empty());
  }
  EXPECT_TRUE(ConstantMetric::identity(4).is_diagonal());
}

TEST(ConstantMetric, CheckSpdMatrixReturnsEigenvalueRange) {
  MatrixX m(2, 2);
  m << 2.0, 1.0, 1.0, 2.0;  // eigenvalues 1 and 3
  const EigenBounds b = check_spd_matrix(m);
  EXPECT_NEAR(b.lower, 1.0, 1e-14);
  EXPECT_NEAR(b.upper, 3.0, 1e-14);
}

// ----------------------------------------------------------------------------------------------
// RadialConformalMetric
// ----------------------------------------------------------------------------------------------

TEST(RadialConformalMetric, EvaluateMatchesFormula) {
  RandomStream rng(2, StreamId::kTesting);
  for (int trial = 0; trial < 100; ++trial) {
    const int d = 1 + static_cast<int>(rng.below(6));
    const MatrixX g0 = trial % 2 ? random_spd(rng, d) : random_diagonal(rng, d);
    const VectorX c = random_vector(rng, d, -1, 1);
    const double beta = rng.uniform(0.0, 5.0);
    const RadialConformalMetric metric(g0, c, beta);
    EXPECT_FALSE(metric.is_constant());
    for (int p = 0; p < 10; ++p) {
      const VectorX x = random_vector(rng, d, -3, 3), delta = random_vector(rng, d, -2, 2);
      const double phi = 1.0 + beta * (x - c).squaredNorm();
      EXPECT_NEAR(metric.factor(x.data()), phi, 1e-13 * phi);
      std::vector<double> out(static_cast<std::size_t>(d * d));
      metric.evaluate(x.data(), out.data());
      for (int i = 0; i < d; ++i)
        for (int j = 0; j < d; ++j) EXPECT_NEAR(out[static_cast<std::size_t>(i * d + j)], phi * g0(i, j), 1e-13 * phi * g0.cwiseAbs().maxCoeff());
      const double q = phi * delta.dot(g0 * delta);
      EXPECT_NEAR(metric.quadratic_form(x.data(), delta.data()), q, 1e-12 * (1 + std::abs(q)));
      EXPECT_NEAR(eigen_quadratic(metric, x, delta), q, 1e-12 * (1 + std::abs(q)));
    }
  }
  const RadialConformalMetric flat(MatrixX::Identity(2, 2), VectorX::Zero(2), 0.0);
  EXPECT_TRUE(flat.is_constant());
}

TEST(RadialConformalMetric, RejectsBadParameters) {
  const MatrixX g0 = MatrixX::Identity(2, 2);
  EXPECT_THROW(RadialConformalMetric(g0, VectorX::Zero(3), 1.0), InputError);
  VectorX c = VectorX::Zero(2);
  c[1] = kNaN;
  EXPECT_THROW(RadialConformalMetric(g0, c, 1.0), InputError);
  EXPECT_THROW(RadialConformalMetric(g0, VectorX::Zero(2), -0.1), InputError);
  EXPECT_THROW(RadialConformalMetric(g0, VectorX::Zero(2), kNaN), InputError);
  EXPECT_THROW(RadialConformalMetric(g0, VectorX::Zero(2), kInf), InputError);
  MatrixX bad(2, 2);
  bad << 1.0, 3.0, 3.0, 1.0;
  EXPECT_THROW(RadialConformalMetric(bad, VectorX::Zero(2), 1.0), InputError);
}

TEST(RadialConformalMetric, BoxBoundsReallyBoundTheField) {
  RandomStream rng(3, StreamId::kTesting);
  for (int trial = 0; trial < 200; ++trial) {
    const int d = 1 + static_cast<int>(rng.below(5));
    const MatrixX g0 = trial % 2 ? random_spd(rng, d) : random_diagonal(rng, d);
    const VectorX c = random_vector(rng, d, -2, 2);
    const RadialConformalMetric metric(g0, c, rng.uniform(0.0, 5.0));
    VectorX lo(d), hi(d);
    for (int i = 0; i < d; ++i) {
      lo[i] = rng.uniform(-3.0, 2.0);
      hi[i] = lo[i] + (trial % 10 == 0 ? 0.0 : rng.uniform(0.0, 2.0));  // include degenerate boxes
    }
    const EigenBounds f = metric.conformal_factor_bounds(lo.data(), hi.data());
    const EigenBounds e = metric.eigen_bounds(lo.data(), hi.data());
    EXPECT_GE(f.lower, 1.0);
    EXPECT_LE(f.lower, f.upper);
    EXPECT_LE(e.lower, e.upper);
    double factor_min = kInf, factor_max = 0.0;
    std::vector<double> g(static_cast<std::size_t>(d * d));
    for (int p = 0; p < 50; ++p) {
      VectorX x(d);
      for (int i = 0; i < d; ++i) {
        // The first points are corners (where the farthest value is attained).
        const double u = p < (1 << d) ? static_cast<double>((p >> i) & 1) : rng.uniform01();
        x[i] = lo[i] + u * (hi[i] - lo[i]);
      }
      const double phi = metric.factor(x.data());
      factor_min = std::min(factor_min, phi);
      factor_max = std::max(factor_max, phi);
      EXPECT_LE(f.lower, phi * (1 + 1e-13));
      EXPECT_GE(f.upper * (1 + 1e-13), phi);
      metric.evaluate(x.data(), g.data());
      const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> gm(g.data(), d, d);
      const MatrixX gx = gm;
      Eigen::SelfAdjointEigenSolver<MatrixX> eig(gx);
      EXPECT_LE(e.lower, eig.eigenvalues().minCoeff() * (1 + 1e-10));
      EXPECT_GE(e.upper * (1 + 1e-10), eig.eigenvalues().maxCoeff());
    }
    // Tightness: the upper bound is attained at a corner.
    EXPECT_NEAR(f.upper, factor_max, 1e-12 * f.upper);
  }
}

}  // namespace
}  // namespace ritstar

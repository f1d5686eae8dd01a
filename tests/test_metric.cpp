// Unit tests of the metric fields (core/model/metric_fields.hpp), the metric cache (core/evaluation/metric_cache.hpp)
// and the edge evaluator (core/evaluation/edge_evaluator.hpp), including the project's required randomized
// property: the deflated cascade never rejects an edge that full L3 evaluation would accept.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/evaluation/carm.hpp"
#include "core/evaluation/edge_evaluator.hpp"
#include "core/model/error.hpp"
#include "core/model/metric.hpp"
#include "core/evaluation/metric_cache.hpp"
#include "core/model/result.hpp"
#include "core/model/rng.hpp"
#include "core/model/types.hpp"
#include "core/model/validity.hpp"
#include "core/model/metric_fields.hpp"
#include "kernels/gauss_legendre.hpp"

namespace ritstar {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Every state and motion is valid: the evaluator's outcome is then decided by the cost alone.
class AlwaysValid final : public ValidityChecker {
 public:
  explicit AlwaysValid(int dim) : dim_(dim) {}
  int dim() const noexcept override { return dim_; }
  bool is_state_valid(const double*) const noexcept override { return true; }
  MotionCheck check_motion(const double*, const double*, const MotionCheckSettings&, double*) const noexcept override {
    MotionCheck check;
    check.checks = 1;
    return check;
  }

 private:
  int dim_;
};

// Every motion collides, with the first hit at the edge's midpoint.
class AlwaysCollides final : public ValidityChecker {
 public:
  explicit AlwaysCollides(int dim) : dim_(dim) {}
  int dim() const noexcept override { return dim_; }
  bool is_state_valid(const double*) const noexcept override { return false; }
  MotionCheck check_motion(const double* a, const double* b, const MotionCheckSettings&,
                           double* hit) const noexcept override {
    MotionCheck check;
    check.valid = false;
    check.checks = 3;
    if (hit != nullptr) {
      for (int i = 0; i < dim_; ++i) hit[i] = 0.5 * (a[i] + b[i]);
      check.has_hit = true;
    }
    return check;
  }

 private:
  int dim_;
};

// A spatially varying metric that is NOT conformal to a constant one, so that the cache takes the
// eigenvalue branch of the deflation: G(x) = G0 + diag(b_i (x_i - c_i)^2). Its eigenvalue bounds
// over a box follow from Weyl's inequality.
class AxisQuadraticMetric final : public MetricField {
 public:
  AxisQuadraticMetric(const MatrixX& g0, const VectorX& b, const VectorX& c)
      : MetricField(static_cast<int>(g0.rows())), g0_(g0), b_(b), c_(c) {
    Eigen::SelfAdjointEigenSolver<MatrixX> eig(g0);
    lo_ = eig.eigenvalues().minCoeff();
    hi_ = eig.eigenvalues().maxCoeff();
  }
  void evaluate(const double* x, double* out) const noexcept override {
    const int d = dim();
    for (int i = 0; i < d; ++i)
      for (int j = 0; j < d; ++j) out[i * d + j] = g0_(i, j) + (i == j ? b_[i] * (x[i] - c_[i]) * (x[i] - c_[i]) : 0.0);
  }
  EigenBounds eigen_bounds(const double* lo, const double* hi) const override {
    double add_lo = kInf, add_hi = 0.0;
    for (int i = 0; i < dim(); ++i) {
      const double near = c_[i] < lo[i] ? lo[i] - c_[i] : (c_[i] > hi[i] ? c_[i] - hi[i] : 0.0);
      const double far = std::max(std::abs(lo[i] - c_[i]), std::abs(hi[i] - c_[i]));
      add_lo = std::min(add_lo, b_[i] * near * near);
      add_hi = std::max(add_hi, b_[i] * far * far);
    }
    return {lo_ + add_lo, hi_ + add_hi};
  }
  std::string describe() const override { return "axis-quadratic test metric"; }

 private:
  MatrixX g0_;
  VectorX b_, c_;
  double lo_ = 0.0, hi_ = 0.0;
};

// G(x) = p(x)^2 G0 with p(x) = 1 + (a . x)^m: along an edge with a . x >= 0 the integrand of eq.
// (9) is p(u + t D) sqrt(D^T G0 D), a polynomial of degree m in t.
class PolynomialSquareMetric final : public MetricField {
 public:
  PolynomialSquareMetric(const MatrixX& g0, const VectorX& a, int m)
      : MetricField(static_cast<int>(g0.rows())), g0_(g0), a_(a), m_(m) {}
  double p(const double* x) const noexcept {
    double s = 0.0;
    for (int i = 0; i < dim(); ++i) s += a_[i] * x[i];
    return 1.0 + std::pow(s, m_);
  }
  void evaluate(const double* x, double* out) const noexcept override {
    const double f = p(x) * p(x);
    const int d = dim();
    for (int i = 0; i < d; ++i)
      for (int j = 0; j < d; ++j) out[i * d + j] = f * g0_(i, j);
  }
  EigenBounds eigen_bounds(const double*, const double*) const override { return {1e-300, 1e300}; }
  std::string describe() const override { return "polynomial test metric"; }

 private:
  MatrixX g0_;
  VectorX a_;
  int m_;
};

// A conformal Gaussian bump G(x) = (1 + A exp(-|x - c|^2 / w^2)) G0: peaked, so midpoint and
// interpolated estimates overshoot the exact cost near it. The factor decreases with the distance
// to c, so its bounds over a box are attained at the box's nearest and farthest points.
class BumpMetric final : public MetricField {
 public:
  BumpMetric(const MatrixX& g0, const VectorX& c, double height, double width)
      : MetricField(static_cast<int>(g0.rows())), c_(c), height_(height), width_(width) {
    const int d = dim();
    values_.resize(static_cast<std::size_t>(d * d));
    for (int i = 0; i < d; ++i)
      for (int j = 0; j < d; ++j) values_[static_cast<std::size_t>(i * d + j)] = g0(i, j);
    diagonal_ = g0.isDiagonal(0.0);
    Eigen::SelfAdjointEigenSolver<MatrixX> eig(g0);
    lo_ = eig.eigenvalues().minCoeff();
    hi_ = eig.eigenvalues().maxCoeff();
  }
  double factor_at_distance_sq(double r2) const noexcept { return 1.0 + height_ * std::exp(-r2 / (width_ * width_)); }
  void evaluate(const double* x, double* out) const noexcept override {
    double r2 = 0.0;
    for (int i = 0; i < dim(); ++i) r2 += (x[i] - c_[i]) * (x[i] - c_[i]);
    const double f = factor_at_distance_sq(r2);
    for (std::size_t i = 0; i < values_.size(); ++i) out[i] = f * values_[i];
  }
  bool is_diagonal() const noexcept override { return diagonal_; }
  const double* conformal_base() const noexcept override { return values_.data(); }
  EigenBounds conformal_factor_bounds(const double* lo, const double* hi) const override {
    double near = 0.0, far = 0.0;
    for (int i = 0; i < dim(); ++i) {
      const double dn = c_[i] < lo[i] ? lo[i] - c_[i] : (c_[i] > hi[i] ? c_[i] - hi[i] : 0.0);
      const double df = std::max(std::abs(c_[i] - lo[i]), std::abs(c_[i] - hi[i]));
      near += dn * dn;
      far += df * df;
    }
    return {factor_at_distance_sq(far), factor_at_distance_sq(near)};
  }
  EigenBounds eigen_bounds(const double* lo, const double* hi) const override {
    const EigenBounds f = conformal_factor_bounds(lo, hi);
    return {lo_ * f.lower, hi_ * f.upper};
  }
  std::string describe() const override { return "bump test metric"; }

 private:
  std::vector<double> values_;
  VectorX c_;
  double height_, width_;
  bool diagonal_ = false;
  double lo_ = 0.0, hi_ = 0.0;
};

// A diagonal, non-conformal field whose entry i depends only on coordinates 0..i (like a
// manipulator's diag(M(q))): G_ii(x) = g_i (1 + sum_{k <= i} b_k (x_k - c_k)^2). It declares that
// support, so the cache stores it factored; with full_support the same field reports every
// coordinate and is stored on the full grid.
class TriangularSupportMetric final : public MetricField {
 public:
  TriangularSupportMetric(const VectorX& g, const VectorX& b, const VectorX& c, bool full_support)
      : MetricField(static_cast<int>(g.size())), g_(g), b_(b), c_(c), full_support_(full_support) {}
  double entry(int i, const double* x) const noexcept {
    double sum = 1.0;
    for (int k = 0; k <= i; ++k) sum += b_[k] * (x[k] - c_[k]) * (x[k] - c_[k]);
    return g_[i] * sum;
  }
  void evaluate(const double* x, double* out) const noexcept override {
    const int d = dim();
    for (int i = 0; i < d * d; ++i) out[i] = 0.0;
    for (int i = 0; i < d; ++i) out[i * d + i] = entry(i, x);
  }
  bool is_diagonal() const noexcept override { return true; }
  int diagonal_support(int i, int* coordinates) const noexcept override {
    if (full_support_) return MetricField::diagonal_support(i, coordinates);
    for (int k = 0; k <= i; ++k) coordinates[k] = k;
    return i + 1;
  }
  // Entry i over a box: its sum is smallest at the points nearest c and largest at the farthest.
  bool diagonal_entry_bounds(const double* lo, const double* hi, double* lower, double* upper) const override {
    double near_sum = 1.0, far_sum = 1.0;
    for (int i = 0; i < dim(); ++i) {
      const double near = c_[i] < lo[i] ? lo[i] - c_[i] : (c_[i] > hi[i] ? c_[i] - hi[i] : 0.0);
      const double far = std::max(std::abs(lo[i] - c_[i]), std::abs(hi[i] - c_[i]));
      near_sum += b_[i] * near * near;
      far_sum += b_[i] * far * far;
      lower[i] = g_[i] * near_sum;
      upper[i] = g_[i] * far_sum;
    }
    return true;
  }
  EigenBounds eigen_bounds(const double* lo, const double* hi) const override {
    std::vector<double> lower(static_cast<std::size_t>(dim())), upper(lower.size());
    diagonal_entry_bounds(lo, hi, lower.data(), upper.data());
    return {*std::min_element(lower.begin(), lower.end()), *std::max_element(upper.begin(), upper.end())};
  }
  std::string describe() const override { return "triangular-support test metric"; }

 private:
  VectorX g_, b_, c_;
  bool full_support_;
};

VectorX random_vector(RandomStream& rng, int d, double lo, double hi) {
  VectorX v(d);
  for (int i = 0; i < d; ++i) v[i] = rng.uniform(lo, hi);
  return v;
}

MatrixX random_spd(RandomStream& rng, int d) {
  MatrixX a(d, d);
  for (int i = 0; i < d; ++i)
    for (int j = 0; j < d; ++j) a(i, j) = rng.uniform(-1.0, 1.0);
  MatrixX g = a * a.transpose() + 0.05 * MatrixX::Identity(d, d);
  g = 0.5 * (g + g.transpose());
  return g * std::exp(rng.uniform(std::log(0.2), std::log(5.0)));
}

MatrixX random_diagonal(RandomStream& rng, int d) {
  MatrixX g = MatrixX::Zero(d, d);
  for (int i = 0; i < d; ++i) g(i, i) = std::exp(rng.uniform(std::log(0.1), std::log(10.0)));
  return g;
}

Bounds random_bounds(RandomStream& rng, int d) {
  Bounds b{VectorX(d), VectorX(d)};
  for (int i = 0; i < d; ++i) {
    b.lower[i] = rng.uniform(-2.0, 0.5);
    b.upper[i] = b.lower[i] + rng.uniform(0.5, 3.0);
  }
  return b;
}

double eigen_quadratic(const MetricField& m, const VectorX& x, const VectorX& delta) {
  const int d = m.dim();
  std::vector<double> g(static_cast<std::size_t>(d * d));
  m.evaluate(x.data(), g.data());
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> gm(g.data(), d, d);
  return delta.dot(gm * delta);
}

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

// ----------------------------------------------------------------------------------------------
// Random scenarios: a metric, optionally CARM, and a cache built on them
// ----------------------------------------------------------------------------------------------

enum class CarmMode { kNone, kInterpolated, kExact };

struct Scenario {
  int d = 0;
  int res = 0;
  int gl_nodes = 0;
  Bounds bounds;
  std::unique_ptr<MetricField> base;
  std::unique_ptr<CollisionAdaptiveMetric> carm;
  std::unique_ptr<MetricCache> cache;
  std::vector<VectorX> features;  // where the field varies most: centres, bumps, clusters
  std::string description;
};

// The base metric of a scenario: the radial conformal field of the scene format (the required
// case), the non-conformal axis-quadratic field (eigenvalue branch of the deflation), or a
// conformal Gaussian bump (a peaked, non-convex factor on which undeflated estimates overshoot).
enum class MetricKind { kRadial, kAxisQuadratic, kBump, kFactored };

std::unique_ptr<Scenario> random_scenario(RandomStream& rng, CarmMode mode, MetricKind kind,
                                          CascadeDeflation deflation = CascadeDeflation::kDirectional) {
  auto s = std::make_unique<Scenario>();
  s->d = 2 + static_cast<int>(rng.below(3));
  s->res = s->d == 2 ? 3 + static_cast<int>(rng.below(14)) : s->d == 3 ? 3 + static_cast<int>(rng.below(6))
                                                                        : 3 + static_cast<int>(rng.below(3));
  s->gl_nodes = 2 + static_cast<int>(rng.below(11));
  s->bounds = random_bounds(rng, s->d);
  const int d = s->d;
  const bool diagonal = rng.below(2) == 0;
  const MatrixX g0 = diagonal ? random_diagonal(rng, d) : random_spd(rng, d);
  VectorX centre(d);
  double mean_span = 0.0;
  for (int i = 0; i < d; ++i) {
    const double span = s->bounds.upper[i] - s->bounds.lower[i];
    mean_span += span / d;
    centre[i] = rng.uniform(s->bounds.lower[i] - 0.5 * span, s->bounds.upper[i] + 0.5 * span);
  }
  s->features.push_back(centre);
  std::string what;
  if (kind == MetricKind::kAxisQuadratic) {
    VectorX b(d);
    for (int i = 0; i < d; ++i) b[i] = rng.uniform(0.0, 5.0);
    s->base = std::make_unique<AxisQuadraticMetric>(g0, b, centre);
    what = " axis-quadratic";
  } else if (kind == MetricKind::kFactored) {
    VectorX g(d), b(d);
    for (int i = 0; i < d; ++i) {
      g[i] = std::exp(rng.uniform(std::log(0.1), std::log(10.0)));
      b[i] = rng.uniform(0.0, 5.0);
    }
    s->base = std::make_unique<TriangularSupportMetric>(g, b, centre, false);
    what = " factored";
  } else if (kind == MetricKind::kBump) {
    const double height = std::exp(rng.uniform(0.0, std::log(50.0))), width = rng.uniform(0.05, 0.5) * mean_span;
    s->base = std::make_unique<BumpMetric>(g0, centre, height, width);
    what = " bump height=" + std::to_string(height) + " width=" + std::to_string(width);
  } else {
    const double beta = rng.uniform(0.0, 5.0);
    s->base = std::make_unique<RadialConformalMetric>(g0, centre, beta);
    what = " radial beta=" + std::to_string(beta);
  }
  s->cache = std::make_unique<MetricCache>();
  s->cache->build(*s->base, nullptr, s->bounds, s->res, deflation);
  s->description = "d=" + std::to_string(d) + " res=" + std::to_string(s->res) + " gl=" + std::to_string(s->gl_nodes) +
                   what + (kind == MetricKind::kFactored ? "" : diagonal ? " diagonal" : " full") + " deflation " +
                   cascade_deflation_name(deflation) + (s->cache->directional() ? " (directional)" : "");
  if (mode != CarmMode::kNone) {
    CarmSettings settings;
    settings.sigma = rng.uniform(0.03, 0.4) * mean_span;
    settings.alpha = rng.uniform(0.0, 30.0);
    settings.freeze_tolerance = 0.0;
    settings.scale = mode == CarmMode::kExact ? CarmScaleMode::kExact : CarmScaleMode::kInterpolated;
    s->carm = std::make_unique<CollisionAdaptiveMetric>(d, settings);
    const int updates = 1 + static_cast<int>(rng.below(3));
    // Collision points: some clustered around a few obstacles, some scattered, a few outside.
    std::vector<VectorX> clusters;
    for (int k = 0; k < 3; ++k) {
      VectorX c = random_vector(rng, d, 0.0, 1.0);
      for (int i = 0; i < d; ++i) c[i] = s->bounds.lower[i] + (s->bounds.upper[i] - s->bounds.lower[i]) * c[i];
      clusters.push_back(c);
      s->features.push_back(c);
    }
    for (int u = 0; u < updates; ++u) {
      const int points = 1 + static_cast<int>(rng.below(40));
      for (int p = 0; p < points; ++p) {
        VectorX x(d);
        const VectorX& cl = clusters[rng.below(clusters.size())];
        const bool scattered = rng.below(3) == 0;
        for (int i = 0; i < d; ++i) {
          const double span = s->bounds.upper[i] - s->bounds.lower[i];
          x[i] = scattered ? rng.uniform(s->bounds.lower[i] - 0.1 * span, s->bounds.upper[i] + 0.1 * span)
                           : cl[i] + settings.sigma * rng.normal();
        }
        s->carm->record_collision(x.data());
      }
      s->carm->update(s->cache->grid());
      s->cache->build(*s->base, s->carm.get(), s->bounds, s->res, deflation);
    }
    s->description += std::string(" carm ") + carm_scale_mode_name(settings.scale) +
                      " sigma=" + std::to_string(settings.sigma) + " alpha=" + std::to_string(settings.alpha) +
                      " points=" + std::to_string(s->carm->recorded());
  }
  return s;
}

MetricKind kind_for(int trial) {
  switch (trial % 5) {
    case 2: return MetricKind::kBump;
    case 3: return MetricKind::kAxisQuadratic;
    case 4: return MetricKind::kFactored;
    default: return MetricKind::kRadial;
  }
}

// A random edge with both ends in the bounds; the kinds stress cell walks and the estimates:
// generic, short, axis-aligned, ends on grid nodes or on opposite faces of the bounds, and edges
// centred on or starting at a feature of the field (a peak at the midpoint makes L1 overshoot; a
// step from a high to a low region is what a walk that misses cells gets wrong).
void random_edge(RandomStream& rng, const Scenario& s, VectorX& u, VectorX& v) {
  const int d = s.d;
  u.resize(d);
  v.resize(d);
  const auto kind = rng.below(7);
  const VectorX& feature = s.features[rng.below(s.features.size())];
  const VectorX direction = random_vector(rng, d, -1.0, 1.0);
  const double reach = std::exp(rng.uniform(std::log(0.02), std::log(1.0)));
  for (int i = 0; i < d; ++i) {
    const double lo = s.bounds.lower[i], hi = s.bounds.upper[i], h = (hi - lo) / (s.res - 1);
    u[i] = rng.uniform(lo, hi);
    v[i] = rng.uniform(lo, hi);
    if (kind == 1) v[i] = std::clamp(u[i] + rng.uniform(-0.6, 0.6) * h, lo, hi);  // short
    if (kind == 2 && i > 0) v[i] = u[i];                                          // axis-aligned
    if (kind == 3) {                                                              // on grid nodes
      u[i] = lo + h * static_cast<double>(rng.below(static_cast<std::uint64_t>(s.res)));
      v[i] = lo + h * static_cast<double>(rng.below(static_cast<std::uint64_t>(s.res)));
    }
    if (kind == 4 && i == 0) {  // from one face of the bounds to the opposite one
      u[i] = lo;
      v[i] = hi;
    }
    if (kind == 5) {  // midpoint at the feature
      u[i] = std::clamp(feature[i] - reach * (hi - lo) * direction[i], lo, hi);
      v[i] = std::clamp(feature[i] + reach * (hi - lo) * direction[i], lo, hi);
    }
    if (kind == 6) {  // from the feature outwards
      u[i] = std::clamp(feature[i], lo, hi);
      v[i] = std::clamp(feature[i] + 2.0 * reach * (hi - lo) * direction[i], lo, hi);
    }
  }
}

// ----------------------------------------------------------------------------------------------
// MetricCache
// ----------------------------------------------------------------------------------------------

TEST(MetricCache, ExactAtGridNodes) {
  RandomStream rng(4, StreamId::kTesting);
  for (int trial = 0; trial < 30; ++trial) {
    const CarmMode mode = trial % 3 == 0 ? CarmMode::kNone : trial % 3 == 1 ? CarmMode::kInterpolated : CarmMode::kExact;
    const auto s = random_scenario(rng, mode, kind_for(trial));
    const std::size_t nodes = kernels::grid_node_count(s->cache->grid());
    EXPECT_EQ(s->cache->resolution(), s->res);
    for (std::size_t node = 0; node < nodes; ++node) {
      VectorX x(s->d);
      std::size_t rest = node;
      for (int i = s->d - 1; i >= 0; --i) {
        const auto j = static_cast<double>(rest % static_cast<std::size_t>(s->res));
        rest /= static_cast<std::size_t>(s->res);
        x[i] = s->bounds.lower[i] + (s->bounds.upper[i] - s->bounds.lower[i]) / (s->res - 1) * j;
      }
      const VectorX delta = random_vector(rng, s->d, -1, 1);
      double exact = eigen_quadratic(*s->base, x, delta);
      if (s->carm) exact *= s->carm->scale(x.data());
      EXPECT_NEAR(s->cache->quadratic_form(x.data(), delta.data()), exact, 1e-11 * (1 + std::abs(exact)))
          << s->description << " node " << node;
    }
  }
}

TEST(MetricCache, ExactEverywhereForConstantMetrics) {
  RandomStream rng(5, StreamId::kTesting);
  for (int trial = 0; trial < 40; ++trial) {
    const int d = 1 + static_cast<int>(rng.below(4));
    const Bounds b = random_bounds(rng, d);
    const MatrixX g = trial % 2 ? random_spd(rng, d) : random_diagonal(rng, d);
    const ConstantMetric metric(g);
    const RadialConformalMetric flat(g, VectorX::Zero(d), 0.0);
    MetricCache cache, flat_cache;
    const int res = 2 + static_cast<int>(rng.below(5));
    cache.build(metric, nullptr, b, res);
    flat_cache.build(flat, nullptr, b, res);
    for (int p = 0; p < 200; ++p) {
      // Points inside and (clamped) outside the bounds.
      const VectorX x = random_vector(rng, d, -4, 4), delta = random_vector(rng, d, -2, 2);
      const double exact = delta.dot(g * delta);
      EXPECT_NEAR(cache.quadratic_form(x.data(), delta.data()), exact, 1e-12 * (1 + exact));
      EXPECT_NEAR(flat_cache.quadratic_form(x.data(), delta.data()), exact, 1e-12 * (1 + exact));
    }
  }
}

TEST(MetricCache, DeflationIsOneForConstantMetricsWithoutCarm) {
  RandomStream rng(6, StreamId::kTesting);
  for (int trial = 0; trial < 40; ++trial) {
    const int d = 1 + static_cast<int>(rng.below(4));
    const Bounds b = random_bounds(rng, d);
    const ConstantMetric metric(trial % 2 ? random_spd(rng, d) : random_diagonal(rng, d));
    MetricCache cache;
    cache.build(metric, nullptr, b, 2 + static_cast<int>(rng.below(6)));
    EXPECT_TRUE(cache.conformal());
    for (int p = 0; p < 100; ++p) {
      VectorX u(d), v(d);
      for (int i = 0; i < d; ++i) {
        u[i] = rng.uniform(b.lower[i], b.upper[i]);
        v[i] = rng.uniform(b.lower[i], b.upper[i]);
      }
      EXPECT_EQ(cache.deflation(u.data(), v.data()), 1.0);
      EXPECT_EQ(cache.deflation(u.data(), u.data()), 1.0);
    }
  }
}

TEST(MetricCache, DeflationAtLeastOneAndGreaterForVaryingMetrics) {
  RandomStream rng(7, StreamId::kTesting);
  int above_one = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const CarmMode mode = static_cast<CarmMode>(trial % 3);
    const auto s = random_scenario(rng, mode, kind_for(trial / 3));
    for (int p = 0; p < 100; ++p) {
      VectorX u, v;
      random_edge(rng, *s, u, v);
      const double eta = s->cache->deflation(u.data(), v.data());
      EXPECT_GE(eta, 1.0) << s->description;
      EXPECT_TRUE(std::isfinite(eta)) << s->description;
      above_one += eta > 1.0;
    }
  }
  EXPECT_GT(above_one, 1000);
}

// The pointwise statement behind the cascade's safety (Sec. IV-C): for every pair of points x_t,
// x_r on the edge, eta^{-1} sqrt(D^T G~(x_t) D) <= sqrt(D^T G_L3(x_r) D), where G~ is the cached
// (interpolated) metric and G_L3 the metric L3 integrates (base times l3_scale). Every L1/L2
// estimate is a convex combination of the left side and every GL-n cost one of the right side.
TEST(MetricCache, DeflatedCachedIntegrandNeverExceedsExactIntegrandAlongTheEdge) {
  RandomStream rng(8, StreamId::kTesting);
  for (int trial = 0; trial < 90; ++trial) {
    const CarmMode mode = static_cast<CarmMode>(trial % 3);
    const auto s = random_scenario(rng, mode, kind_for(trial / 3));
    for (int p = 0; p < 40; ++p) {
      VectorX u, v;
      random_edge(rng, *s, u, v);
      const VectorX delta = v - u;
      const double eta = s->cache->deflation(u.data(), v.data());
      double cached_max = 0.0, exact_min = kInf;
      for (int k = 0; k <= 32; ++k) {
        const double t = k / 32.0;
        const VectorX x = u + t * delta;
        cached_max = std::max(cached_max, std::sqrt(std::max(s->cache->quadratic_form(x.data(), delta.data()), 0.0)));
        double q = s->base->quadratic_form(x.data(), delta.data());
        if (s->carm) q *= s->carm->l3_scale(x.data());
        exact_min = std::min(exact_min, std::sqrt(q));
      }
      EXPECT_LE(cached_max / eta, exact_min * (1 + 1e-12) + 1e-300) << s->description;
    }
  }
}

TEST(MetricCache, FactoredStorageIsTheFullGridInterpolant) {
  // A diagonal field with entry i depending on coordinates 0..i is stored factored, in fewer
  // values, and interpolates exactly like the full res^d grid (without CARM).
  RandomStream rng(12, StreamId::kTesting);
  for (int trial = 0; trial < 20; ++trial) {
    const int d = 2 + static_cast<int>(rng.below(3));
    const Bounds b = random_bounds(rng, d);
    VectorX g(d), beta(d);
    for (int i = 0; i < d; ++i) {
      g[i] = rng.uniform(0.2, 5.0);
      beta[i] = rng.uniform(0.0, 5.0);
    }
    const VectorX c = random_vector(rng, d, -2.0, 2.0);
    const TriangularSupportMetric factored_field(g, beta, c, false), full_field(g, beta, c, true);
    const int res = 3 + static_cast<int>(rng.below(5));
    MetricCache factored, full;
    factored.build(factored_field, nullptr, b, res);
    full.build(full_field, nullptr, b, res);
    EXPECT_TRUE(factored.factored());
    EXPECT_FALSE(full.factored());
    EXPECT_LT(factored.stored_values(), full.stored_values());
    for (int p = 0; p < 300; ++p) {
      const VectorX x = random_vector(rng, d, -2.5, 2.5), delta = random_vector(rng, d, -1.0, 1.0);
      const double q = full.quadratic_form(x.data(), delta.data());
      EXPECT_NEAR(factored.quadratic_form(x.data(), delta.data()), q, 1e-12 * (1 + q));
      VectorX u(d), v(d);
      for (int i = 0; i < d; ++i) {
        u[i] = rng.uniform(b.lower[i], b.upper[i]);
        v[i] = rng.uniform(b.lower[i], b.upper[i]);
      }
      EXPECT_EQ(factored.deflation(u.data(), v.data()), full.deflation(u.data(), v.data()));
    }
  }
}

// BUG (latent, core/evaluation/metric_cache.hpp): MetricCache is implicitly copyable, but its grid_ holds raw
// pointers into its own lower_/upper_ vectors, so a copy keeps reading the original's storage
// (and dangles once the original is destroyed). The same holds for CollisionAdaptiveMetric's
// grid_. Nothing copies either today; the copy constructor should be deleted or fixed.
TEST(MetricCache, CopyDoesNotAliasTheOriginalsBounds) {
  const ConstantMetric metric = ConstantMetric::identity(2);
  const Bounds a{VectorX::Zero(2), VectorX::Ones(2)};
  MetricCache original;
  original.build(metric, nullptr, a, 3);
  const MetricCache copy = original;
  const Bounds b{VectorX::Constant(2, 5.0), VectorX::Constant(2, 7.0)};
  original.build(metric, nullptr, b, 3);  // same sizes: the vectors keep their buffers
  EXPECT_EQ(copy.grid().lower[0], 0.0) << "the copy's grid reads the original's bounds";
  EXPECT_EQ(copy.grid().upper[1], 1.0);
}

// ----------------------------------------------------------------------------------------------
// EdgeEvaluator
// ----------------------------------------------------------------------------------------------

TEST(EdgeEvaluator, ExactCostOfConstantMetricIsTheNorm) {
  RandomStream rng(9, StreamId::kTesting);
  for (int trial = 0; trial < 100; ++trial) {
    const int d = 1 + static_cast<int>(rng.below(6));
    const MatrixX g = trial % 2 ? random_spd(rng, d) : random_diagonal(rng, d);
    const ConstantMetric metric(g);
    const AlwaysValid valid(d);
    const int n = 1 + static_cast<int>(rng.below(12));
    EdgeEvaluator evaluator(metric, valid, MotionCheckSettings{}, n);
    // A CARM with alpha = 0 is active but scales by exactly 1: this forces the GL-n path.
    CarmSettings settings;
    settings.alpha = 0.0;
    CollisionAdaptiveMetric carm(d, settings);
    const Bounds b = random_bounds(rng, d);
    MetricCache cache;
    cache.build(metric, nullptr, b, 3);
    const VectorX point = random_vector(rng, d, 0, 1);
    carm.record_collision(point.data());
    carm.update(cache.grid());
    Counters counters;
    for (int p = 0; p < 20; ++p) {
      const VectorX u = random_vector(rng, d, -2, 2), v = random_vector(rng, d, -2, 2);
      const VectorX delta = v - u;
      const double expected = std::sqrt(delta.dot(g * delta));
      evaluator.set_carm(nullptr);
      EXPECT_NEAR(evaluator.exact_cost(u.data(), v.data(), counters), expected, 1e-14 * expected);
      evaluator.set_carm(&carm);
      EXPECT_NEAR(evaluator.exact_cost(u.data(), v.data(), counters), expected, 1e-14 * expected) << "GL-" << n;
    }
  }
}

TEST(EdgeEvaluator, ExactCostIsGaussLegendreExactForPolynomialIntegrands) {
  // Integrand (1 + (alpha + beta t)^m) sqrt(q0): exact for m <= 2n - 1 (Lemma 1), not for m = 2n.
  RandomStream rng(10, StreamId::kTesting);
  const AlwaysValid valid(3);
  for (int n = 1; n <= 12; ++n) {
    for (int m = 1; m <= 2 * n; ++m) {
      const MatrixX g0 = random_spd(rng, 3);
      VectorX a(3);
      for (int i = 0; i < 3; ++i) a[i] = rng.uniform(0.5, 1.0);
      const PolynomialSquareMetric metric(g0, a, m);
      EdgeEvaluator evaluator(metric, valid, MotionCheckSettings{}, n);
      // a . x >= 0 along the edge, and a . D large against a . u, so that the degree-2n error
      // (relative size ~ (n!)^4 / ((2n)!)^2) is far above round-off.
      const VectorX u = random_vector(rng, 3, 0.0, 0.05), v = random_vector(rng, 3, 0.8, 1.0);
      const VectorX delta = v - u;
      const double alpha = a.dot(u), beta = a.dot(delta);
      const double poly = 1.0 + (std::pow(alpha + beta, m + 1) - std::pow(alpha, m + 1)) / ((m + 1) * beta);
      const double expected = poly * std::sqrt(delta.dot(g0 * delta));
      Counters counters;
      const double cost = evaluator.exact_cost(u.data(), v.data(), counters);
      if (m <= 2 * n - 1) {
        EXPECT_NEAR(cost, expected, 1e-12 * expected) << "n=" << n << " m=" << m;
      } else if (n <= 6) {
        EXPECT_GT(std::abs(cost - expected), 1e-11 * expected) << "n=" << n << " m=" << m;
      }
    }
  }
}

TEST(EdgeEvaluator, ExactCostConvergesForRadialMetric) {
  // Against a fine composite Simpson rule of the exact integrand.
  RandomStream rng(11, StreamId::kTesting);
  for (int trial = 0; trial < 30; ++trial) {
    const int d = 2 + static_cast<int>(rng.below(3));
    const RadialConformalMetric metric(random_spd(rng, d), random_vector(rng, d, -1, 1), rng.uniform(0.0, 5.0));
    const AlwaysValid valid(d);
    EdgeEvaluator evaluator(metric, valid, MotionCheckSettings{}, 10);
    const VectorX u = random_vector(rng, d, -1, 1), v = random_vector(rng, d, -1, 1);
    const VectorX delta = v - u;
    const int steps = 2000;
    double simpson = 0.0;
    for (int k = 0; k <= steps; ++k) {
      const VectorX x = u + (static_cast<double>(k) / steps) * delta;
      const double w = (k == 0 || k == steps) ? 1.0 : (k % 2 ? 4.0 : 2.0);
      simpson += w * std::sqrt(metric.quadratic_form(x.data(), delta.data()));
    }
    simpson /= 3.0 * steps;
    Counters counters;
    // GL-10 (the paper's L3) is accurate to ~1e-6 on these analytic integrands; GL-64 to
    // round-off. A wrong node, weight or scaling would be off by far more.
    EXPECT_NEAR(evaluator.exact_cost(u.data(), v.data(), counters), simpson, 1e-5 * simpson);
    EdgeEvaluator fine(metric, valid, MotionCheckSettings{}, 64);
    EXPECT_NEAR(fine.exact_cost(u.data(), v.data(), counters), simpson, 1e-11 * simpson);
  }
}

TEST(EdgeEvaluator, OutcomesAndCounters) {
  const int d = 2;
  const RadialConformalMetric metric(MatrixX::Identity(d, d), VectorX::Zero(d), 1.0);
  const Bounds b{VectorX::Constant(d, -1.0), VectorX::Constant(d, 1.0)};
  MetricCache cache;
  cache.build(metric, nullptr, b, 9);
  const AlwaysValid valid(d);
  const AlwaysCollides blocked(d);
  EdgeEvaluator ok(metric, valid, MotionCheckSettings{}, 10);
  EdgeEvaluator hit(metric, blocked, MotionCheckSettings{}, 10);
  ok.set_cache(&cache);
  hit.set_cache(&cache);
  const double u[2] = {-0.5, -0.2}, v[2] = {0.4, 0.3};
  Counters counters;
  const double cost = ok.exact_cost(u, v, counters);
  double point[2] = {kNaN, kNaN};

  // Generous threshold: accepted, with the L3 cost reported.
  EdgeEvaluation e = ok.evaluate(u, v, 10.0 * cost, true, point, counters);
  EXPECT_EQ(e.outcome, EdgeOutcome::kAccepted);
  EXPECT_DOUBLE_EQ(e.cost, cost);
  EXPECT_FALSE(e.has_hit);
  // A threshold far below the cost is rejected by the cascade before L3.
  e = ok.evaluate(u, v, 0.1 * cost, true, point, counters);
  EXPECT_TRUE(e.outcome == EdgeOutcome::kRejectedL1 || e.outcome == EdgeOutcome::kRejectedL2);
  // Without the cascade the same edge goes to L3.
  e = ok.evaluate(u, v, 0.1 * cost, false, point, counters);
  EXPECT_EQ(e.outcome, EdgeOutcome::kRejectedL3);
  EXPECT_DOUBLE_EQ(e.cost, cost);
  // The threshold equal to the cost rejects (>=).
  e = ok.evaluate(u, v, cost, false, point, counters);
  EXPECT_EQ(e.outcome, EdgeOutcome::kRejectedL3);
  // Collision: reported with the checker's first hit.
  e = hit.evaluate(u, v, 10.0 * cost, true, point, counters);
  EXPECT_EQ(e.outcome, EdgeOutcome::kInCollision);
  EXPECT_TRUE(e.has_hit);
  EXPECT_DOUBLE_EQ(point[0], -0.05);
  EXPECT_DOUBLE_EQ(point[1], 0.05);
  EXPECT_EQ(counters.edges_considered, 5u);
  EXPECT_EQ(counters.rejected_l1 + counters.rejected_l2, 1u);
  EXPECT_EQ(counters.rejected_l3, 2u);
  EXPECT_EQ(counters.rejected_collision, 1u);
  EXPECT_EQ(counters.collision_checks, 1u + 3u);

  // Without a cache the cascade is skipped even when requested: the edge reaches L3.
  EdgeEvaluator no_cache(metric, valid, MotionCheckSettings{}, 10);
  e = no_cache.evaluate(u, v, 0.1 * cost, true, point, counters);
  EXPECT_EQ(e.outcome, EdgeOutcome::kRejectedL3);
  EXPECT_DOUBLE_EQ(e.cost, cost);
  // A zero-length edge costs nothing and is accepted.
  e = ok.evaluate(u, u, 1e-9, true, point, counters);
  EXPECT_EQ(e.outcome, EdgeOutcome::kAccepted);
  EXPECT_EQ(e.cost, 0.0);
  // An invalid quadrature order is refused at construction.
  EXPECT_THROW(EdgeEvaluator(metric, valid, MotionCheckSettings{}, 0), std::invalid_argument);
}

TEST(MetricField, IsSpdAtDetectsADegeneratePoint) {
  // G = (1 + (a . x)^3)^2 I vanishes where a . x = -1.
  const PolynomialSquareMetric metric(MatrixX::Identity(2, 2), VectorX::Ones(2), 3);
  const double good[2] = {0.2, 0.3}, bad[2] = {-0.5, -0.5};
  EXPECT_TRUE(is_spd_at(metric, good));
  EXPECT_FALSE(is_spd_at(metric, bad));
}

// The project's required property: over many random spatially varying metrics (radial conformal
// with random beta, centre and diagonal or full G0; a non-conformal field for the eigenvalue
// branch), with and without CARM (interpolated and exact scale), random edges and random
// thresholds, an edge rejected at L1 or L2 by the deflated cascade has an exact (L3) cost >=
// the threshold. Thresholds are drawn around the exact cost and around the deflated L1 / L2
// estimates themselves, where a wrong deflation would show first. The only slack is a relative
// 1e-12 for round-off between the cached and the exact evaluation of a constant metric.
struct PropertyTally {
  long evaluated = 0;
  long rejected_cascade = 0;
  long undeflated_overestimates = 0;  // an estimate above the exact cost: deflation was needed
  long batched_with_simd_forms = 0;   // edges prepare_costs sent through the SIMD kernels
  int directional_caches = 0;         // scenarios whose deflation bounds along Delta
};

// Everything prepare_cost() decides from, field by field (the timings aside).
void expect_same_prepared(const PreparedEdge& a, const PreparedEdge& b, const std::string& what) {
  EXPECT_EQ(a.threshold, b.threshold) << what;
  EXPECT_EQ(a.cascade, b.cascade) << what;
  EXPECT_EQ(a.l1_bound, b.l1_bound) << what;
  EXPECT_EQ(a.l2_bound, b.l2_bound) << what;
  EXPECT_EQ(a.l3_known, b.l3_known) << what;
  EXPECT_EQ(a.cost, b.cost) << what;
  EXPECT_EQ(a.cost_is_lower_bound, b.cost_is_lower_bound) << what;
  EXPECT_EQ(a.scaled, b.scaled) << what;
  EXPECT_EQ(a.base_cost, b.base_cost) << what;
  EXPECT_EQ(a.needs_collision, b.needs_collision) << what;
}

void run_cascade_property(CarmMode mode, MetricKind kind, std::uint64_t seed, int scenarios, PropertyTally& tally,
                          CascadeDeflation deflation = CascadeDeflation::kDirectional) {
  RandomStream rng(seed, StreamId::kTesting);
  for (int sc = 0; sc < scenarios; ++sc) {
    const auto s = random_scenario(rng, mode, kind, deflation);
    tally.directional_caches += s->cache->directional();
    const AlwaysValid valid(s->d);
    EdgeEvaluator evaluator(*s->base, valid, MotionCheckSettings{}, s->gl_nodes);
    evaluator.set_cache(s->cache.get());
    evaluator.set_carm(s->carm.get());
    Counters counters;
    std::vector<double> hit(static_cast<std::size_t>(s->d));
    // Every (edge, threshold) pair, for the batched preparation at the end.
    std::vector<VectorX> batch_u, batch_v;
    std::vector<double> batch_thresholds;
    for (int e = 0; e < 50; ++e) {
      VectorX u, v;
      random_edge(rng, *s, u, v);
      const double exact = evaluator.exact_cost(u.data(), v.data(), counters);
      const EdgeEvaluation full = evaluator.evaluate(u.data(), v.data(), kInf, false, hit.data(), counters);
      ASSERT_EQ(full.outcome, EdgeOutcome::kAccepted) << s->description;
      ASSERT_EQ(full.cost, exact) << s->description;
      // Our own copies of the deflated estimates.
      const VectorX delta = v - u, mid = 0.5 * (u + v);
      const double eta = s->cache->deflation(u.data(), v.data());
      const double l1 = std::sqrt(std::max(s->cache->quadratic_form(mid.data(), delta.data()), 0.0));
      const double l2 = (std::sqrt(std::max(s->cache->quadratic_form(u.data(), delta.data()), 0.0)) + 4.0 * l1 +
                         std::sqrt(std::max(s->cache->quadratic_form(v.data(), delta.data()), 0.0))) /
                        6.0;
      tally.undeflated_overestimates += std::max(l1, l2) > exact * (1 + 1e-9);
      std::vector<double> thresholds = {l1 / eta, l2 / eta, std::nextafter(l1 / eta, kInf), std::nextafter(l2 / eta, kInf),
                                        exact, std::nextafter(exact, kInf), l1, l2};
      for (int k = 0; k < 4; ++k) thresholds.push_back(exact * rng.uniform(0.2, 1.5));
      double max_threshold = 0.0;
      for (const double t : thresholds) max_threshold = std::max(max_threshold, t);
      for (std::size_t k = 0; k < thresholds.size(); ++k) {
        const double threshold = thresholds[k];
        if (!(threshold > 0.0)) continue;
        const EdgeEvaluation r = evaluator.evaluate(u.data(), v.data(), threshold, true, hit.data(), counters);
        ++tally.evaluated;
        batch_u.push_back(u);
        batch_v.push_back(v);
        batch_thresholds.push_back(threshold);
        if (r.outcome == EdgeOutcome::kRejectedL1 || r.outcome == EdgeOutcome::kRejectedL2) {
          ++tally.rejected_cascade;
          EXPECT_GE(exact, threshold * (1 - 1e-12))
              << s->description << "\n edge rejected at " << (r.outcome == EdgeOutcome::kRejectedL1 ? "L1" : "L2")
              << " with exact cost " << exact << " < threshold " << threshold << " (l1 " << l1 << ", l2 " << l2
              << ", eta " << eta << ")";
        } else if (r.outcome == EdgeOutcome::kRejectedL3) {
          EXPECT_GE(r.cost, threshold);
          if (r.cost_is_lower_bound) {
            // Rejected by the base-metric cost alone: a lower bound of the cost under s G.
            EXPECT_LE(r.cost, exact * (1 + 1e-12));
            EXPECT_TRUE(s->carm != nullptr);
          } else {
            EXPECT_EQ(r.cost, exact);
          }
        } else {
          EXPECT_EQ(r.outcome, EdgeOutcome::kAccepted);
          EXPECT_LT(r.cost, threshold);
          EXPECT_EQ(r.cost, exact);
        }
        // Prepared at the largest threshold and decided at this one, the edge gets exactly what
        // evaluate() gave it, counters included (how BIT* evaluates queued edges in parallel).
        {
          PreparedEdge prepared;
          evaluator.prepare(u.data(), v.data(), max_threshold, true, prepared);
          Counters direct, replayed;
          std::vector<double> hit_direct(hit.size()), hit_replayed(hit.size());
          const EdgeEvaluation a = evaluator.evaluate(u.data(), v.data(), threshold, true, hit_direct.data(), direct);
          const EdgeEvaluation b = evaluator.decide(prepared, threshold, hit_replayed.data(), replayed);
          EXPECT_EQ(a.outcome, b.outcome);
          EXPECT_EQ(a.cost, b.cost);
          EXPECT_EQ(a.cost_is_lower_bound, b.cost_is_lower_bound);
          EXPECT_EQ(a.has_hit, b.has_hit);
          if (a.has_hit) {
            EXPECT_EQ(hit_direct, hit_replayed);
          }
          EXPECT_EQ(direct.edges_considered, replayed.edges_considered);
          EXPECT_EQ(direct.rejected_l1, replayed.rejected_l1);
          EXPECT_EQ(direct.rejected_l2, replayed.rejected_l2);
          EXPECT_EQ(direct.rejected_l3, replayed.rejected_l3);
          EXPECT_EQ(direct.rejected_collision, replayed.rejected_collision);
          EXPECT_EQ(direct.collision_checks, replayed.collision_checks);
        }
        // The ablation without cascade agrees with the exact cost (checked on a subset: it only
        // repeats L3).
        if (k % 4 == 0) {
          const EdgeEvaluation plain = evaluator.evaluate(u.data(), v.data(), threshold, false, hit.data(), counters);
          EXPECT_EQ(plain.outcome, exact >= threshold ? EdgeOutcome::kRejectedL3 : EdgeOutcome::kAccepted);
        }
      }
    }
    // A batch (hundreds of edges: whole blocks and a remainder) prepares every edge exactly as
    // prepare_cost() does one at a time: how RIT*/BIT* run the cascade (edge_batch).
    std::vector<const double*> from, to;
    for (std::size_t i = 0; i < batch_u.size(); ++i) {
      from.push_back(batch_u[i].data());
      to.push_back(batch_v[i].data());
    }
    std::vector<PreparedEdge> batched(from.size());
    evaluator.prepare_costs(from.data(), to.data(), batch_thresholds.data(), static_cast<int>(from.size()), true,
                            batched.data());
    if (s->cache->has_simd_forms()) tally.batched_with_simd_forms += static_cast<long>(from.size());
    for (std::size_t i = 0; i < from.size(); ++i) {
      PreparedEdge single;
      evaluator.prepare_cost(from[i], to[i], batch_thresholds[i], true, single);
      expect_same_prepared(batched[i], single, s->description + ", batched edge " + std::to_string(i));
      if (::testing::Test::HasFailure()) return;
    }
  }
}

TEST(CascadeProperty, NeverRejectsAnEdgeFullEvaluationWouldAcceptWithoutCarm) {
  PropertyTally tally;
  run_cascade_property(CarmMode::kNone, MetricKind::kRadial, 1001, 120, tally);
  EXPECT_GT(tally.rejected_cascade, tally.evaluated / 10);
  // The undeflated estimates overshoot the exact cost on a sizeable share of edges, so the test
  // would catch a missing or too-small deflation.
  EXPECT_GT(tally.undeflated_overestimates, 200);
  // Radial fields on a diagonal G0 have a full diagonal grid: the SIMD batch path ran.
  EXPECT_GT(tally.batched_with_simd_forms, 1000);
}

TEST(CascadeProperty, NeverRejectsAnEdgeFullEvaluationWouldAcceptWithInterpolatedCarm) {
  PropertyTally tally;
  run_cascade_property(CarmMode::kInterpolated, MetricKind::kRadial, 1002, 120, tally);
  EXPECT_GT(tally.rejected_cascade, tally.evaluated / 10);
  EXPECT_GT(tally.undeflated_overestimates, 200);
  // Radial fields on a diagonal G0 have a full diagonal grid: the SIMD batch path ran.
  EXPECT_GT(tally.batched_with_simd_forms, 1000);
}

TEST(CascadeProperty, NeverRejectsAnEdgeFullEvaluationWouldAcceptWithExactCarm) {
  PropertyTally tally;
  run_cascade_property(CarmMode::kExact, MetricKind::kRadial, 1003, 100, tally);
  EXPECT_GT(tally.rejected_cascade, tally.evaluated / 10);
  EXPECT_GT(tally.undeflated_overestimates, 200);
}

TEST(CascadeProperty, NeverRejectsAnEdgeFullEvaluationWouldAcceptForNonConformalMetric) {
  for (CarmMode mode : {CarmMode::kNone, CarmMode::kInterpolated, CarmMode::kExact}) {
    PropertyTally tally;
    run_cascade_property(mode, MetricKind::kAxisQuadratic, 1004 + static_cast<std::uint64_t>(mode), 40, tally);
    EXPECT_GT(tally.rejected_cascade, tally.evaluated / 10);
  }
}

TEST(CascadeProperty, NeverRejectsAnEdgeFullEvaluationWouldAcceptForFactoredCache) {
  // A diagonal, non-conformal field with entry bounds: the directional deflation (the default)
  // and the paper's eigenvalue ratio are both checked.
  for (const CascadeDeflation deflation : {CascadeDeflation::kDirectional, CascadeDeflation::kEigenvalues}) {
    for (CarmMode mode : {CarmMode::kNone, CarmMode::kInterpolated, CarmMode::kExact}) {
      SCOPED_TRACE(cascade_deflation_name(deflation));
      PropertyTally tally;
      run_cascade_property(mode, MetricKind::kFactored, 1020 + static_cast<std::uint64_t>(mode), 40, tally, deflation);
      EXPECT_GT(tally.rejected_cascade, tally.evaluated / 10);
      EXPECT_EQ(tally.directional_caches, deflation == CascadeDeflation::kDirectional ? 40 : 0);
    }
  }
}

// An edge so short that the squares of its components underflow gets the bound of any short edge
// from the same point, not the zero-length edge's 1 (which would switch the deflation off).
TEST(CascadeDeflation, DirectionalBoundDoesNotUnderflowOnTinyEdges) {
  const int d = 3;
  const TriangularSupportMetric metric(Eigen::Vector3d(1.0, 4.0, 0.5), Eigen::Vector3d(2.0, 1.0, 3.0),
                                       Eigen::Vector3d(0.3, -0.2, 0.5), false);
  MetricCache cache;
  cache.build(metric, nullptr, Bounds{VectorX::Constant(d, -1.0), VectorX::Constant(d, 1.0)}, 3);
  ASSERT_TRUE(cache.directional());
  const VectorX u = VectorX::Zero(d), direction = Eigen::Vector3d(1.0, -0.5, 0.25);
  const VectorX tiny = 1e-170 * direction, short_edge = 1e-9 * direction;
  const double at_tiny = cache.deflation(u.data(), tiny.data());
  const double at_short = cache.deflation(u.data(), short_edge.data());
  EXPECT_GT(at_short, 1.0);
  EXPECT_NEAR(at_tiny, at_short, 1e-6 * at_short);
  EXPECT_EQ(cache.deflation(u.data(), u.data()), 1.0);  // zero length: every estimate is 0
}

// The directional deflation is never looser than the eigenvalue ratio on the same cells (its
// bounds along Delta lie within [lambda_min, lambda_max]), and tighter where the entries differ
// in scale, which is what lets L1/L2 reject edges of an anisotropic field.
TEST(CascadeDeflation, DirectionalIsAtMostTheEigenvalueRatioAndTighterForAnisotropicEntries) {
  RandomStream rng(1030, StreamId::kTesting);
  int tighter = 0, edges = 0;
  for (int sc = 0; sc < 30; ++sc) {
    RandomStream twin = rng;  // the same scenario twice, one per deflation
    const auto directional = random_scenario(rng, CarmMode::kNone, MetricKind::kFactored);
    const auto eigenvalues = random_scenario(twin, CarmMode::kNone, MetricKind::kFactored, CascadeDeflation::kEigenvalues);
    ASSERT_TRUE(directional->cache->directional());
    ASSERT_FALSE(eigenvalues->cache->directional());
    for (int e = 0; e < 40; ++e) {
      VectorX u, v;
      random_edge(rng, *directional, u, v);
      const double a = directional->cache->deflation(u.data(), v.data());
      const double b = eigenvalues->cache->deflation(u.data(), v.data());
      EXPECT_GE(a, 1.0);
      EXPECT_LE(a, b * (1 + 1e-12)) << directional->description;
      tighter += a < 0.9 * b;
      ++edges;
    }
  }
  EXPECT_GT(tighter, edges / 2);
}

TEST(CascadeProperty, NeverRejectsAnEdgeFullEvaluationWouldAcceptForPeakedMetric) {
  for (CarmMode mode : {CarmMode::kNone, CarmMode::kInterpolated, CarmMode::kExact}) {
    PropertyTally tally;
    run_cascade_property(mode, MetricKind::kBump, 1010 + static_cast<std::uint64_t>(mode), 60, tally);
    EXPECT_GT(tally.rejected_cascade, tally.evaluated / 10);
    EXPECT_GT(tally.undeflated_overestimates, 200);
  }
}

}  // namespace
}  // namespace ritstar

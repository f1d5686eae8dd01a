#pragma once
// Test metric fields with known closed forms, for the tests of the metric fields, the metric cache
// and the edge evaluator, and random SPD matrices, bounds and vectors to build them from.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/model/metric.hpp"
#include "core/model/rng.hpp"
#include "core/model/types.hpp"

namespace ritstar::test_support {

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
    double add_lo = std::numeric_limits<double>::infinity(), add_hi = 0.0;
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

inline VectorX random_vector(RandomStream& rng, int d, double lo, double hi) {
  VectorX v(d);
  for (int i = 0; i < d; ++i) v[i] = rng.uniform(lo, hi);
  return v;
}

inline MatrixX random_spd(RandomStream& rng, int d) {
  MatrixX a(d, d);
  for (int i = 0; i < d; ++i)
    for (int j = 0; j < d; ++j) a(i, j) = rng.uniform(-1.0, 1.0);
  MatrixX g = a * a.transpose() + 0.05 * MatrixX::Identity(d, d);
  g = 0.5 * (g + g.transpose());
  return g * std::exp(rng.uniform(std::log(0.2), std::log(5.0)));
}

inline MatrixX random_diagonal(RandomStream& rng, int d) {
  MatrixX g = MatrixX::Zero(d, d);
  for (int i = 0; i < d; ++i) g(i, i) = std::exp(rng.uniform(std::log(0.1), std::log(10.0)));
  return g;
}

inline Bounds random_bounds(RandomStream& rng, int d) {
  Bounds b{VectorX(d), VectorX(d)};
  for (int i = 0; i < d; ++i) {
    b.lower[i] = rng.uniform(-2.0, 0.5);
    b.upper[i] = b.lower[i] + rng.uniform(0.5, 3.0);
  }
  return b;
}

inline double eigen_quadratic(const MetricField& m, const VectorX& x, const VectorX& delta) {
  const int d = m.dim();
  std::vector<double> g(static_cast<std::size_t>(d * d));
  m.evaluate(x.data(), g.data());
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> gm(g.data(), d, d);
  return delta.dot(gm * delta);
}

}  // namespace ritstar::test_support

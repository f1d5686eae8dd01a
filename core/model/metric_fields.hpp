#pragma once
// Metric fields of the scene format: constant (identity, diagonal, full SPD matrix) and the
// spatially varying field of Sec. IV-A, G(x) = G0 (1 + beta ||x - x_c||^2).
#include "core/model/metric.hpp"
#include "core/model/types.hpp"

namespace ritstar {

class ConstantMetric final : public MetricField {
 public:
  // Throws InputError("metric", ...) unless the matrix is square, finite, symmetric and SPD.
  explicit ConstantMetric(const MatrixX& matrix);
  static ConstantMetric identity(int dim) { return ConstantMetric(MatrixX::Identity(dim, dim)); }

  void evaluate(const double* x, double* out) const noexcept override;
  double quadratic_form(const double* x, const double* delta) const noexcept override;
  bool is_constant() const noexcept override { return true; }
  bool is_diagonal() const noexcept override { return diagonal_; }
  EigenBounds eigen_bounds(const double* lo, const double* hi) const override;
  const double* conformal_base() const noexcept override { return values_.data(); }
  std::string describe() const override;

 private:
  std::vector<double> values_;  // row-major
  bool diagonal_;
  EigenBounds eigen_;
};

class RadialConformalMetric final : public MetricField {
 public:
  // G(x) = base (1 + beta ||x - centre||^2); beta >= 0.
  RadialConformalMetric(const MatrixX& base, const VectorX& centre, double beta);

  void evaluate(const double* x, double* out) const noexcept override;
  double quadratic_form(const double* x, const double* delta) const noexcept override;
  bool is_constant() const noexcept override { return beta_ == 0.0; }
  bool is_diagonal() const noexcept override { return diagonal_; }
  EigenBounds eigen_bounds(const double* lo, const double* hi) const override;
  const double* conformal_base() const noexcept override { return values_.data(); }
  EigenBounds conformal_factor_bounds(const double* lo, const double* hi) const override;
  std::string describe() const override;

  double factor(const double* x) const noexcept;

 private:
  std::vector<double> values_;
  VectorX centre_;
  double beta_;
  bool diagonal_;
  EigenBounds eigen_;
};

// Throws InputError("metric", ...) unless m is square, finite, symmetric and positive definite;
// returns its eigenvalue range.
EigenBounds check_spd_matrix(const MatrixX& m);

}  // namespace ritstar

#include "core/model/metric_fields.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/model/error.hpp"
#include "kernels/quadrature.hpp"

namespace ritstar {
namespace {

bool matrix_is_diagonal(const MatrixX& m) {
  for (int i = 0; i < m.rows(); ++i)
    for (int j = 0; j < m.cols(); ++j)
      if (i != j && m(i, j) != 0.0) return false;
  return true;
}

std::vector<double> row_major(const MatrixX& m) {
  std::vector<double> v(static_cast<std::size_t>(m.size()));
  for (int i = 0; i < m.rows(); ++i)
    for (int j = 0; j < m.cols(); ++j) v[static_cast<std::size_t>(i * m.cols() + j)] = m(i, j);
  return v;
}

std::string matrix_text(const std::vector<double>& values, int d, bool diagonal) {
  std::ostringstream out;
  out.precision(6);
  if (diagonal) {
    out << "diag(";
    for (int i = 0; i < d; ++i) out << (i ? ", " : "") << values[static_cast<std::size_t>(i * d + i)];
    out << ")";
  } else {
    out << "[";
    for (int i = 0; i < d; ++i) {
      out << (i ? "; " : "");
      for (int j = 0; j < d; ++j) out << (j ? " " : "") << values[static_cast<std::size_t>(i * d + j)];
    }
    out << "]";
  }
  return out.str();
}

}  // namespace

EigenBounds check_spd_matrix(const MatrixX& m) {
  if (m.rows() != m.cols() || m.rows() == 0) throw InputError("metric", "the matrix must be square and non-empty");
  if (!m.allFinite()) throw InputError("metric", "the matrix has a non-finite entry");
  if ((m - m.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1.0 + m.cwiseAbs().maxCoeff()))
    throw InputError("metric", "the matrix is not symmetric");
  Eigen::SelfAdjointEigenSolver<MatrixX> eig(m);
  const double lo = eig.eigenvalues().minCoeff();
  const double hi = eig.eigenvalues().maxCoeff();
  if (!(lo > 0.0)) throw InputError("metric", "the matrix is not positive definite (smallest eigenvalue " + std::to_string(lo) + ")");
  return {lo, hi};
}

ConstantMetric::ConstantMetric(const MatrixX& matrix)
    : MetricField(static_cast<int>(matrix.rows())),
      values_(row_major(matrix)),
      diagonal_(matrix_is_diagonal(matrix)),
      eigen_(check_spd_matrix(matrix)) {}

void ConstantMetric::evaluate(const double*, double* out) const noexcept {
  std::copy(values_.begin(), values_.end(), out);
}

double ConstantMetric::quadratic_form(const double*, const double* delta) const noexcept {
  if (diagonal_) {
    double sum = 0.0;
    for (int i = 0; i < dim(); ++i) sum += values_[static_cast<std::size_t>(i * dim() + i)] * delta[i] * delta[i];
    return sum;
  }
  return kernels::quadratic_form(values_.data(), delta, dim());
}

EigenBounds ConstantMetric::eigen_bounds(const double*, const double*) const { return eigen_; }

std::string ConstantMetric::describe() const { return "constant " + matrix_text(values_, dim(), diagonal_); }

RadialConformalMetric::RadialConformalMetric(const MatrixX& base, const VectorX& centre, double beta)
    : MetricField(static_cast<int>(base.rows())),
      values_(row_major(base)),
      centre_(centre),
      beta_(beta),
      diagonal_(matrix_is_diagonal(base)),
      eigen_(check_spd_matrix(base)) {
  if (centre.size() != base.rows()) throw InputError("metric.center", "must have one coordinate per dimension");
  if (!centre.allFinite()) throw InputError("metric.center", "must be finite");
  if (!(beta >= 0.0) || !std::isfinite(beta)) throw InputError("metric.beta", "must be a finite number >= 0");
}

double RadialConformalMetric::factor(const double* x) const noexcept {
  double r2 = 0.0;
  for (int i = 0; i < dim(); ++i) r2 += (x[i] - centre_[i]) * (x[i] - centre_[i]);
  return 1.0 + beta_ * r2;
}

void RadialConformalMetric::evaluate(const double* x, double* out) const noexcept {
  const double f = factor(x);
  for (std::size_t i = 0; i < values_.size(); ++i) out[i] = f * values_[i];
}

double RadialConformalMetric::quadratic_form(const double* x, const double* delta) const noexcept {
  double q;
  if (diagonal_) {
    q = 0.0;
    for (int i = 0; i < dim(); ++i) q += values_[static_cast<std::size_t>(i * dim() + i)] * delta[i] * delta[i];
  } else {
    q = kernels::quadratic_form(values_.data(), delta, dim());
  }
  return factor(x) * q;
}

EigenBounds RadialConformalMetric::conformal_factor_bounds(const double* lo, const double* hi) const {
  // The nearest and farthest points of a box to the centre are found axis by axis.
  double near = 0.0, far = 0.0;
  for (int i = 0; i < dim(); ++i) {
    const double c = centre_[i];
    const double dn = c < lo[i] ? lo[i] - c : (c > hi[i] ? c - hi[i] : 0.0);
    const double df = std::max(std::abs(c - lo[i]), std::abs(c - hi[i]));
    near += dn * dn;
    far += df * df;
  }
  return {1.0 + beta_ * near, 1.0 + beta_ * far};
}

EigenBounds RadialConformalMetric::eigen_bounds(const double* lo, const double* hi) const {
  const EigenBounds f = conformal_factor_bounds(lo, hi);
  return {eigen_.lower * f.lower, eigen_.upper * f.upper};
}

std::string RadialConformalMetric::describe() const {
  std::ostringstream out;
  out << matrix_text(values_, dim(), diagonal_) << " * (1 + " << beta_ << " ||x - c||^2), c = (";
  for (int i = 0; i < dim(); ++i) out << (i ? ", " : "") << centre_[i];
  out << ")";
  return out.str();
}

}  // namespace ritstar

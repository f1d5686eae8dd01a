#include "core/search/admissible_set.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ritstar {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// lambda_min(W^-T A W^-1) for a symmetric A, through the symmetric eigenproblem.
double generalised_lambda_min(const MatrixX& a, const MatrixX& whitening_inverse) {
  const MatrixX m = whitening_inverse.transpose() * a * whitening_inverse;
  const MatrixX sym = 0.5 * (m + m.transpose());
  return Eigen::SelfAdjointEigenSolver<MatrixX>(sym, Eigen::EigenvaluesOnly).eigenvalues()(0);
}

// A matrix lower bound G_L <= G(x) over the box [lo, hi] (the header's three cases).
MatrixX metric_lower_bound(const MetricField& metric, const double* lo, const double* hi) {
  const int d = metric.dim();
  if (metric.is_diagonal()) {
    std::vector<double> lower(static_cast<std::size_t>(d)), upper(static_cast<std::size_t>(d));
    if (metric.diagonal_entry_bounds(lo, hi, lower.data(), upper.data()))
      return Eigen::Map<const VectorX>(lower.data(), d).asDiagonal();
  }
  if (const double* g0 = metric.conformal_base()) {
    const MatrixX base = Eigen::Map<const Eigen::Matrix<double, -1, -1, Eigen::RowMajor>>(g0, d, d);
    return metric.conformal_factor_bounds(lo, hi).lower * base;
  }
  return metric.eigen_bounds(lo, hi).lower * MatrixX::Identity(d, d);
}

}  // namespace

AdmissibleInformedBound::AdmissibleInformedBound(const MetricField& metric, const Bounds& bounds, const VectorX& start,
                                                 const VectorX& goal, const MatrixX& whitening, int max_cells) {
  const int d = metric.dim();
  const MatrixX inverse = whitening.inverse();
  if (metric.is_constant()) {
    // G_L = G: mu is one number, exactly 1 when W whitens G itself (RIT*'s W = L^T, or BIT*'s
    // sqrt(lambda_min) I on an isotropic G); then E(c) is I_R(c) and the paper's set is kept.
    std::vector<double> g(static_cast<std::size_t>(d * d));
    metric.evaluate(start.data(), g.data());
    const MatrixX gm = Eigen::Map<const Eigen::Matrix<double, -1, -1, Eigen::RowMajor>>(g.data(), d, d);
    const double mu = generalised_lambda_min(gm, inverse);
    exact_ = std::abs(mu - 1.0) <= 1e-9;
    box_factor_ = mu > 0.0 ? 1.0 / std::sqrt(mu) : kInf;
    cell_mu_.assign(1, mu);
    cell_f_.assign(1, 0.0);
    return;
  }
  // The grid: res cells per axis with res^d <= max_cells.
  int res = 1;
  while (std::pow(static_cast<double>(res + 1), d) <= static_cast<double>(max_cells)) ++res;
  std::size_t count = 1;
  for (int k = 0; k < d; ++k) count *= static_cast<std::size_t>(res);
  cell_mu_.resize(count);
  cell_f_.resize(count);
  const double w_norm = Eigen::JacobiSVD<MatrixX>(whitening).singularValues()(0);
  VectorX lo(d), hi(d), centre(d);
  std::vector<int> index(static_cast<std::size_t>(d), 0);
  double box_mu = kInf;
  for (std::size_t cell = 0; cell < count; ++cell) {
    double half_diagonal_sq = 0.0;
    for (int k = 0; k < d; ++k) {
      const double width = (bounds.upper[k] - bounds.lower[k]) / res;
      lo[k] = bounds.lower[k] + width * index[static_cast<std::size_t>(k)];
      hi[k] = index[static_cast<std::size_t>(k)] + 1 == res ? bounds.upper[k] : lo[k] + width;
      centre[k] = 0.5 * (lo[k] + hi[k]);
      half_diagonal_sq += 0.25 * (hi[k] - lo[k]) * (hi[k] - lo[k]);
    }
    const double mu = generalised_lambda_min(metric_lower_bound(metric, lo.data(), hi.data()), inverse);
    cell_mu_[cell] = std::max(mu, 0.0);
    box_mu = std::min(box_mu, cell_mu_[cell]);
    const double f_centre = (whitening * (centre - start)).norm() + (whitening * (centre - goal)).norm();
    cell_f_[cell] = f_centre - 2.0 * w_norm * std::sqrt(half_diagonal_sq);
    for (int k = 0; k < d; ++k) {  // next cell, first axis fastest
      if (++index[static_cast<std::size_t>(k)] < res) break;
      index[static_cast<std::size_t>(k)] = 0;
    }
  }
  box_factor_ = box_mu > 0.0 ? 1.0 / std::sqrt(box_mu) : kInf;
}

double AdmissibleInformedBound::sampled_cost(double c) const {
  if (exact_ || !std::isfinite(c)) return c;
  const double target = c * (1.0 + kQuadratureSlack);
  double factor = box_factor_;
  // The iteration of the header: at most a few steps, each valid on its own.
  for (int step = 0; step < 8 && std::isfinite(factor); ++step) {
    const double reach = target * factor;
    double mu = kInf;
    for (std::size_t i = 0; i < cell_mu_.size(); ++i)
      if (cell_lower_f(i) < reach) mu = std::min(mu, cell_mu_[i]);
    if (!(mu < kInf)) break;  // no cell reachable: the set is empty at this cost (c below c_min)
    const double next = mu > 0.0 ? 1.0 / std::sqrt(mu) : kInf;
    if (!(next < factor * (1.0 - 1e-9))) break;
    factor = next;
  }
  return target * factor;
}

}  // namespace ritstar

#include "core/evaluation/path_cost.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/model/problem.hpp"

namespace ritstar {

PathCost::PathCost(const MetricField& metric, const PathCostSettings& settings)
    : metric_(metric), pieces_(std::max(1, settings.subdivisions)), rule_(kernels::gauss_legendre_rule(settings.quadrature_nodes)) {}

void PathCost::add_segment(const double* a, const double* b, double& total) const noexcept {
  const int d = metric_.dim();
  std::array<double, kMaxDimension> delta, piece, point;
  for (int i = 0; i < d; ++i) delta[i] = b[i] - a[i];
  if (metric_.is_constant()) {
    total += std::sqrt(std::max(metric_.quadratic_form(a, delta.data()), 0.0));
    return;
  }
  for (int i = 0; i < d; ++i) piece[i] = delta[i] / pieces_;
  for (int p = 0; p < pieces_; ++p) {
    double sum = 0.0;
    for (std::size_t k = 0; k < rule_.nodes.size(); ++k) {
      const double t = (p + rule_.nodes[k]) / pieces_;
      for (int i = 0; i < d; ++i) point[i] = a[i] + t * delta[i];
      sum += rule_.weights[k] * std::sqrt(std::max(metric_.quadratic_form(point.data(), piece.data()), 0.0));
    }
    total += sum;
  }
}

double PathCost::path(const Path& path) const noexcept {
  double total = 0.0;
  for (std::size_t s = 0; s + 1 < path.size(); ++s) add_segment(path.at(s), path.at(s + 1), total);
  return total;
}

double path_cost(const MetricField& metric, const Path& path, const PathCostSettings& settings) {
  return PathCost(metric, settings).path(path);
}

}  // namespace ritstar

#include "core/evaluation/path_cost.hpp"

#include <cmath>
#include <vector>

#include "kernels/gauss_legendre.hpp"

namespace ritstar {

double path_cost(const MetricField& metric, const Path& path, const PathCostSettings& settings) {
  const int d = path.dim;
  const auto rule = kernels::gauss_legendre_rule(settings.quadrature_nodes);
  std::vector<double> delta(static_cast<std::size_t>(d)), piece(static_cast<std::size_t>(d)),
      point(static_cast<std::size_t>(d));
  double total = 0.0;
  for (std::size_t s = 0; s + 1 < path.size(); ++s) {
    const double* a = path.at(s);
    const double* b = path.at(s + 1);
    for (int i = 0; i < d; ++i) delta[i] = b[i] - a[i];
    if (metric.is_constant()) {
      total += std::sqrt(std::max(metric.quadratic_form(a, delta.data()), 0.0));
      continue;
    }
    const int pieces = std::max(1, settings.subdivisions);
    for (int i = 0; i < d; ++i) piece[i] = delta[i] / pieces;
    for (int p = 0; p < pieces; ++p) {
      double sum = 0.0;
      for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
        const double t = (p + rule.nodes[k]) / pieces;
        for (int i = 0; i < d; ++i) point[i] = a[i] + t * delta[i];
        sum += rule.weights[k] * std::sqrt(std::max(metric.quadratic_form(point.data(), piece.data()), 0.0));
      }
      total += sum;
    }
  }
  return total;
}

}  // namespace ritstar

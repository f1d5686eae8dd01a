#pragma once
// A-posteriori path cost under a metric (the reported costs of Sec. V-A are always recomputed
// under the base metric G, never under G_CARM).
#include "core/model/metric.hpp"
#include "core/model/types.hpp"
#include "kernels/gauss_legendre.hpp"

namespace ritstar {

struct PathCostSettings {
  int quadrature_nodes = 20;  // GL order per piece
  int subdivisions = 8;       // pieces per path segment (composite rule)
};

// Eq. (1) along a piecewise-linear path by composite GL quadrature on every segment; exact (one
// evaluation per segment) for a constant metric. The rule is computed once, so a caller that
// costs many segments (path refinement) pays for it once. Borrows the metric.
class PathCost {
 public:
  explicit PathCost(const MetricField& metric, const PathCostSettings& settings = {});
  // Adds the cost of the segment a-b to total, piece by piece (the order path() adds them in).
  void add_segment(const double* a, const double* b, double& total) const noexcept;
  // The cost of the segment a-b alone: path() of the two-waypoint path a, b, bit for bit.
  double segment(const double* a, const double* b) const noexcept {
    double total = 0.0;
    add_segment(a, b, total);
    return total;
  }
  double path(const Path& path) const noexcept;

 private:
  const MetricField& metric_;
  int pieces_;
  kernels::QuadratureRule rule_;
};

double path_cost(const MetricField& metric, const Path& path, const PathCostSettings& settings = {});

}  // namespace ritstar

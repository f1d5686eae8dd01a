#pragma once
// A-posteriori path cost under a metric (the reported costs of Sec. V-A are always recomputed
// under the base metric G, never under G_CARM).
#include "core/model/metric.hpp"
#include "core/model/types.hpp"

namespace ritstar {

struct PathCostSettings {
  int quadrature_nodes = 20;  // GL order per piece
  int subdivisions = 8;       // pieces per path segment (composite rule)
};

// Eq. (1) along the piecewise-linear path by composite GL quadrature on every segment; exact
// (one evaluation per segment) for a constant metric.
double path_cost(const MetricField& metric, const Path& path, const PathCostSettings& settings = {});

}  // namespace ritstar

#pragma once
// The immutable description of one planning query (the "Model" of a Model/Data split): the space,
// the base metric and the validity checker are borrowed, never owned, so many planner runs on
// many threads can share one Problem.
#include <string>

#include "core/model/metric.hpp"
#include "core/model/types.hpp"
#include "core/model/validity.hpp"

namespace ritstar {

// Largest configuration-space dimension the engine's fixed-size scratch buffers accept.
inline constexpr int kMaxDimension = 32;

struct Problem {
  std::string name;
  Bounds bounds;
  VectorX start;
  VectorX goal;
  const MetricField* metric = nullptr;        // the base metric G (reported costs use it)
  const ValidityChecker* validity = nullptr;  // the exact checker
  // Reported costs are recomputed a posteriori under this metric when it is set, under `metric`
  // otherwise. The paper costs every run under the environment's own metric (the oracle M(q) in
  // 6-D/14-D), also a run planned with G = I (the CARM analysis without a prior). Borrowed.
  const MetricField* report_metric = nullptr;
  int dim() const noexcept { return bounds.dim(); }
};

// Throws InputError naming `input` when the problem is unusable: empty or non-finite bounds,
// start or goal outside the bounds or in collision, dimensions that disagree, or a metric that is
// not symmetric positive definite at the start, the goal or the centre of the space.
void validate_problem(const Problem& problem, const std::string& input);

}  // namespace ritstar

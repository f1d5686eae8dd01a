#include "core/model/problem.hpp"

#include <cmath>

#include "core/model/error.hpp"

namespace ritstar {

void validate_problem(const Problem& problem, const std::string& input) {
  const int d = problem.dim();
  if (d < 1 || d > kMaxDimension) {
    throw InputError(input, "dimension must be between 1 and " + std::to_string(kMaxDimension) + ", got " +
                                std::to_string(d));
  }
  if (problem.bounds.upper.size() != d || problem.start.size() != d || problem.goal.size() != d) {
    throw InputError(input, "bounds, start and goal must all have " + std::to_string(d) + " coordinates");
  }
  if (!problem.bounds.lower.allFinite() || !problem.bounds.upper.allFinite()) {
    throw InputError(input, "bounds must be finite numbers");
  }
  for (int i = 0; i < d; ++i) {
    if (!(problem.bounds.upper[i] > problem.bounds.lower[i])) {
      throw InputError(input, "bounds are empty along axis " + std::to_string(i) + " (upper must exceed lower)");
    }
  }
  if (problem.metric == nullptr || problem.metric->dim() != d) {
    throw InputError(input, "the metric's dimension does not match the space");
  }
  if (problem.validity == nullptr || problem.validity->dim() != d) {
    throw InputError(input, "the validity checker's dimension does not match the space");
  }
  const auto check_state = [&](const VectorX& x, const char* what) {
    if (!x.allFinite()) throw InputError(input, std::string(what) + " must be finite numbers");
    if (!problem.bounds.contains(x.data())) throw InputError(input, std::string(what) + " is outside the bounds");
    if (!problem.validity->is_state_valid(x.data())) throw InputError(input, std::string(what) + " is in collision");
    if (!is_spd_at(*problem.metric, x.data())) {
      throw InputError(input, std::string("the metric is not symmetric positive definite at the ") + what);
    }
  };
  check_state(problem.start, "start");
  check_state(problem.goal, "goal");
  const VectorX centre = 0.5 * (problem.bounds.lower + problem.bounds.upper);
  if (!is_spd_at(*problem.metric, centre.data())) {
    throw InputError(input, "the metric is not symmetric positive definite at the centre of the bounds");
  }
  const EigenBounds global = problem.metric->eigen_bounds(problem.bounds.lower.data(), problem.bounds.upper.data());
  if (!(global.lower > 0.0) || !std::isfinite(global.upper)) {
    throw InputError(input, "the metric's eigenvalues are not bounded away from zero over the bounds");
  }
}

}  // namespace ritstar

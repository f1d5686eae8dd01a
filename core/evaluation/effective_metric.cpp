#include "core/evaluation/effective_metric.hpp"

namespace ritstar {

EffectiveMetric::EffectiveMetric(const Problem& problem, int cache_resolution, CascadeDeflation deflation,
                                 const CarmSettings* carm, bool scales_costs)
    : base_(*problem.metric),
      bounds_(problem.bounds),
      cache_resolution_(cache_resolution),
      deflation_(deflation),
      scales_costs_(scales_costs) {
  if (carm != nullptr) carm_.emplace(problem.dim(), *carm);
}

bool EffectiveMetric::build_cache(const StopCondition* stop) {
  // Before its first update the scale is inactive (s = 1), so this is the cache of G alone.
  return cache_.build(base_, cost_scale(), bounds_, cache_resolution_, deflation_, stop);
}

bool EffectiveMetric::update_carm(ParallelWorkers* workers, const StopCondition* stop) {
  carm_->update(cache_.grid(), workers);
  // The cache of G alone stays valid when s only orders the search.
  if (scales_costs_) return cache_.build(base_, cost_scale(), bounds_, cache_resolution_, deflation_, stop);
  return true;
}

}  // namespace ritstar

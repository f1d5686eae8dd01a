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

void EffectiveMetric::build_cache() {
  // Before its first update the scale is inactive (s = 1), so this is the cache of G alone.
  cache_.build(base_, cost_scale(), bounds_, cache_resolution_, deflation_);
}

void EffectiveMetric::update_carm(ParallelWorkers* workers) {
  carm_->update(cache_.grid(), workers);
  // The cache of G alone stays valid when s only orders the search.
  if (scales_costs_) cache_.build(base_, cost_scale(), bounds_, cache_resolution_, deflation_);
}

}  // namespace ritstar

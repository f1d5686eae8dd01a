#include "core/evaluation/effective_metric.hpp"

namespace ritstar {

EffectiveMetric::EffectiveMetric(const Problem& problem, int cache_resolution, CascadeDeflation deflation,
                                 const CarmSettings* carm)
    : base_(*problem.metric), bounds_(problem.bounds), cache_resolution_(cache_resolution), deflation_(deflation) {
  if (carm != nullptr) carm_.emplace(problem.dim(), *carm);
}

void EffectiveMetric::build_cache() {
  // Before its first update the scale is inactive (s = 1), so this is the cache of G alone.
  cache_.build(base_, carm(), bounds_, cache_resolution_, deflation_);
}

void EffectiveMetric::update_carm(ParallelWorkers* workers) {
  carm_->update(cache_.grid(), workers);
  cache_.build(base_, carm(), bounds_, cache_resolution_, deflation_);
}

}  // namespace ritstar

#pragma once
// One edge evaluator for every planner: the cascade of Sec. IV-C (L1 midpoint, L2 Simpson, L3
// GL-n) followed by the collision check, under the current metric G_eff = s G.
#include <vector>

#include "core/carm.hpp"
#include "core/metric.hpp"
#include "core/metric_cache.hpp"
#include "core/result.hpp"
#include "core/validity.hpp"
#include "kernels/gauss_legendre.hpp"

namespace ritstar {

enum class EdgeOutcome { kRejectedL1, kRejectedL2, kRejectedL3, kInCollision, kAccepted };

struct EdgeEvaluation {
  EdgeOutcome outcome = EdgeOutcome::kAccepted;
  double cost = 0.0;     // the L3 cost when it was computed
  // Rejected at L3 by the cost under the base metric G alone, a lower bound of the cost under
  // G_CARM = s G (s >= 1): cost is then that lower bound, not the L3 cost.
  bool cost_is_lower_bound = false;
  bool has_hit = false;  // a first collision point was written
};

class EdgeEvaluator {
 public:
  EdgeEvaluator(const MetricField& base, const ValidityChecker& validity, const MotionCheckSettings& motion,
                int quadrature_nodes);

  // The current refinement (null: none) and cache; both are borrowed.
  void set_carm(const CollisionAdaptiveMetric* carm) noexcept { carm_ = carm; }
  void set_cache(const MetricCache* cache) noexcept { cache_ = cache; }

  // Eq. (9) under G_eff with exact metric evaluations (the L3 cost).
  double exact_cost(const double* u, const double* v, Counters& counters) const noexcept;

  // Runs the cascade for an edge that is only useful if its cost is below `threshold` (for a
  // batch-informed search: min(c_best - g(u) - h(v), g(v) - g(u))). Levels L1 and L2 reject when
  // eta_e^{-1} c_hat >= threshold; L3 when the exact cost is >= threshold; then the motion is
  // collision-checked and the first hit, if any, written to hit. With use_cascade false the edge
  // goes straight to L3 (the "w/o cascading" ablation).
  EdgeEvaluation evaluate(const double* u, const double* v, double threshold, bool use_cascade, double* hit,
                          Counters& counters) const noexcept;

  const MotionCheckSettings& motion_settings() const noexcept { return motion_; }

 private:
  struct L3Cost {
    double cost = 0.0;
    bool lower_bound = false;
  };
  // Eq. (9) under G_eff; with CARM active, stops at the base-metric cost when that alone reaches
  // threshold.
  L3Cost l3_cost(const double* u, const double* v, double threshold, Counters& counters) const noexcept;

  const MetricField& base_;
  const ValidityChecker& validity_;
  MotionCheckSettings motion_;
  kernels::QuadratureRule rule_;
  const CollisionAdaptiveMetric* carm_ = nullptr;
  const MetricCache* cache_ = nullptr;
  int dim_;
};

}  // namespace ritstar

#pragma once
// One edge evaluator for every planner: the cascade of Sec. IV-C (L1 midpoint, L2 Simpson, L3
// GL-n) followed by the collision check, under the current metric G_eff = s G.
#include <array>
#include <limits>
#include <vector>

#include "core/evaluation/carm.hpp"
#include "core/evaluation/effective_metric.hpp"
#include "core/evaluation/metric_cache.hpp"
#include "core/model/metric.hpp"
#include "core/model/result.hpp"
#include "core/model/validity.hpp"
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

// What evaluate() learns about an edge, gathered ahead of the decision for a threshold that can
// only fall before the edge is decided (BIT*'s queue: c_best and g(v) only fall, and a live
// entry's g(u) is checked against the one it was prepared with). decide() at any threshold t <=
// `threshold` then returns exactly what evaluate(t) would, counters included, so edges can be
// prepared in parallel without changing a single result.
struct PreparedEdge {
  double threshold = 0.0;  // the threshold prepare() ran with
  bool cascade = false;    // L1/L2 ran
  // l1 / eta and l2 / eta (eq. 9', 10): a stage rejects at t when its bound is >= t. A stage that
  // was not reached keeps -inf (it is never consulted at t <= threshold).
  double l1_bound = -std::numeric_limits<double>::infinity();
  double l2_bound = -std::numeric_limits<double>::infinity();
  // The certified lower bound of the L3 cost tested with L1 (the larger of the whole edge's and
  // the pieces', EdgeEvaluator::set_bound_segments): -inf when not computed.
  double l1_certified = -std::numeric_limits<double>::infinity();
  bool l3_known = false;
  double cost = -std::numeric_limits<double>::infinity();
  bool cost_is_lower_bound = false;
  bool scaled = false;  // CARM active: base_cost (under G alone) is tested first, as in L3
  double base_cost = -std::numeric_limits<double>::infinity();
  bool needs_collision = false;  // prepare_cost() passed every stage: the motion is to be checked
  MotionCheck check;
  std::array<double, 32> hit{};
  double metric_seconds = 0.0;
  double collision_seconds = 0.0;
};

class EdgeEvaluator {
 public:
  EdgeEvaluator(const MetricField& base, const ValidityChecker& validity, const MotionCheckSettings& motion,
                int quadrature_nodes);
  // The evaluator of a planner's run: G, the CARM scale and the cache all come from `metric`
  // (borrowed), which keeps them consistent as CARM refines the metric.
  EdgeEvaluator(const EffectiveMetric& metric, const ValidityChecker& validity, const MotionCheckSettings& motion,
                int quadrature_nodes);

  // For an evaluator on its own (tests, the OMPL bridge): the refinement (null: none) and the
  // cache, both borrowed.
  void set_carm(const CollisionAdaptiveMetric* carm) noexcept { carm_ = carm; }
  void set_cache(const MetricCache* cache) noexcept { cache_ = cache; }

  // Eq. (9) under G_eff with exact metric evaluations (the L3 cost).
  double exact_cost(const double* u, const double* v, Counters& counters) const noexcept;

  // Runs the cascade for an edge that is only useful if its cost is below `threshold` (for a
  // batch-informed search: min(c_best - g(u) - h(v), g(v) - g(u))). Levels L1 and L2 reject when
  // eta_e^{-1} c_hat >= threshold; L3 when the exact cost is >= threshold; then the motion is
  // collision-checked and the first hit, if any, written to hit. With use_cascade false the edge
  // goes straight to L3 (the "w/o cascading" ablation). hit may be null.
  EdgeEvaluation evaluate(const double* u, const double* v, double threshold, bool use_cascade, double* hit,
                          Counters& counters) const noexcept;

  // evaluate() in two halves: prepare() does the work (no counters touched: safe to run for
  // several edges at once), decide() applies the tests and counts. evaluate(t) is prepare(t)
  // followed by decide(t). decide() requires threshold <= prepared.threshold.
  void prepare(const double* u, const double* v, double threshold, bool use_cascade,
               PreparedEdge& out) const noexcept;
  EdgeEvaluation decide(const PreparedEdge& prepared, double threshold, double* hit,
                        Counters& counters) const noexcept;
  // prepare() as two steps, so that several edges' collision checks run as one batch
  // (ValidityChecker::check_motions: Embree ray packets for a point robot). prepare_cost() stops
  // before the check and sets needs_collision; prepare_collisions() checks the motions u[i]-v[i]
  // of edges[i] (each with needs_collision set). The checks' answers equal check_motion's.
  void prepare_cost(const double* u, const double* v, double threshold, bool use_cascade,
                    PreparedEdge& out) const noexcept;
  void prepare_collisions(const double* const* u, const double* const* v, PreparedEdge* const* edges,
                          int count) const noexcept;
  // prepare_cost() for count edges u[i]-v[i] at thresholds[i], a batch at a time: where the
  // cache has SIMD forms (MetricCache::has_simd_forms) the three forms of every edge come from
  // one kernel call per point set and L1/L2 from the cascade kernel (kernels::simd::cascade_l1_l2);
  // L3 follows edge by edge for the survivors. Every out[i] equals what prepare_cost() writes,
  // bit for bit (the kernels repeat the scalar arithmetic), so batching changes no result.
  void prepare_costs(const double* const* u, const double* const* v, const double* thresholds, int count,
                     bool use_cascade, PreparedEdge* out) const noexcept;

  // Certified bounds in the cascade (issue 13; not in the paper, whose L1/L2 use only the deflated
  // estimates of eq. (9') and (10)). With a directional cache (MetricCache::deflation: diagonal
  // fields with entry bounds, the manipulators), every L3 integrand value of an edge is at least
  // the bound b = sqrt(sum_i L_i Delta_i^2) that eta_e divides by, so the GL-n cost, a weighted
  // mean of integrand values with weights summing to one, is at least b: an edge is rejected
  // with L1 when b >= threshold. That test rejects every edge the paper's L1 and L2 reject (they
  // never exceed b) and none that L3 would keep, and it costs nothing (b comes with eta_e). With
  // k >= 2 the edge is cut into k pieces, each bounded over its own box (one diag(M(q)) each,
  // MetricCache::segment_integrand_lower), and the cost is bounded by sum_j W_j b_j with W_j the
  // GL weights of the nodes in piece j, tested next when the whole edge's bound does not reject
  // (before L1's estimates: under an exact CARM scale those need the KDE sums of eq. (13) at
  // three points, which cost more than k diag(M(q))). Both keep a relative margin of 1e-12 for
  // rounding. Rejections by either count as L1 rejections (and in Counters::rejected_by_bound).
  // 0: the paper's cascade. Paths and costs are the same at every value; the level an edge is
  // rejected at, the counters and the time are not.
  void set_bound_segments(int segments) noexcept;
  int bound_segments() const noexcept { return bound_segments_; }
  // With k >= 2 pieces and a directional cache, prepare_cost() tests the cells' bound and the
  // pieces' before it evaluates diag(M(q)) at the edge's box centre, which only the edges that
  // pass then need (for eta_e). The same decisions and counters either way; false keeps the
  // order of deflation() then certified_bound(), for the test that compares the two
  // (ManipulatorEnvironment.PiecesBeforeTheBoxDecideAsTheBoxFirst). Not a planner setting.
  void set_pieces_before_box(bool on) noexcept { pieces_before_box_ = on; }

  const MotionCheckSettings& motion_settings() const noexcept { return motion_; }

 private:
  struct L3Cost {
    double cost = 0.0;
    bool lower_bound = false;
    double base_cost = 0.0;  // the cost under G alone, when CARM scales the metric
    bool scaled = false;
  };
  // Eq. (9) under G_eff; with CARM active, stops at the base-metric cost when that alone reaches
  // threshold.
  L3Cost l3_cost(const double* u, const double* v, double threshold, Counters& counters) const noexcept;
  // The L3 stage of prepare_cost(): the cost and whether the motion is still to be checked.
  void finish_cost(const double* u, const double* v, double threshold, Counters& timing,
                   PreparedEdge& out) const noexcept;

  const MetricField& base_;
  const ValidityChecker& validity_;
  MotionCheckSettings motion_;
  kernels::QuadratureRule rule_;
  const CollisionAdaptiveMetric* carm_ = nullptr;
  const MetricCache* cache_ = nullptr;
  int dim_;
  int bound_segments_ = 0;
  bool pieces_before_box_ = true;
  // The sum of the GL weights (in node order), and W_j of set_bound_segments.
  double bound_weight_ = 0.0;
  std::array<double, MetricCache::kMaxBoundSegments> segment_weight_{};
  // The larger of the whole edge's certified bound and (k >= 2, when the first stays below
  // threshold) the pieces', each scaled by 1 - 1e-12; `bounds` from the edge's deflation().
  double certified_bound(const double* u, const double* v, const MetricCache::EdgeBounds& bounds,
                         double threshold) const noexcept;
};

}  // namespace ritstar

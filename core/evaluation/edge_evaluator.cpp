#include "core/evaluation/edge_evaluator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "kernels/quadrature.hpp"
#include "kernels/simd_quadrature.hpp"

namespace ritstar {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) noexcept {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

EdgeEvaluator::EdgeEvaluator(const MetricField& base, const ValidityChecker& validity,
                             const MotionCheckSettings& motion, int quadrature_nodes)
    : base_(base), validity_(validity), motion_(motion), rule_(kernels::gauss_legendre_rule(quadrature_nodes)),
      dim_(base.dim()) {}

EdgeEvaluator::EdgeEvaluator(const EffectiveMetric& metric, const ValidityChecker& validity,
                             const MotionCheckSettings& motion, int quadrature_nodes)
    : EdgeEvaluator(metric.base(), validity, motion, quadrature_nodes) {
  carm_ = metric.cost_scale();
  cache_ = &metric.cache();
}

void EdgeEvaluator::set_bound_segments(int segments) noexcept {
  bound_segments_ = std::clamp(segments, 0, MetricCache::kMaxBoundSegments);
  bound_weight_ = 0.0;
  segment_weight_.fill(0.0);
  const int pieces = std::max(bound_segments_, 1);
  for (std::size_t k = 0; k < rule_.nodes.size(); ++k) {
    bound_weight_ += rule_.weights[k];
    // The piece a node lies in; a node on a boundary may go to either (both boxes hold it).
    const int piece = std::min(pieces - 1, static_cast<int>(rule_.nodes[k] * pieces));
    segment_weight_[static_cast<std::size_t>(piece)] += rule_.weights[k];
  }
}

double EdgeEvaluator::certified_bound(const double* u, const double* v, const MetricCache::EdgeBounds& bounds,
                                      double threshold) const noexcept {
  const double whole = bound_weight_ * bounds.integrand_lower * (1.0 - 1e-12);
  if (whole >= threshold || bound_segments_ < 2) return whole;
  // The pieces' bound, staged: an early partial value is returned only when it already reaches
  // threshold, where the full one would too (MetricCache::segment_bound).
  double pieces = 0.0;
  if (!cache_->segment_bound(u, v, bounds, bound_segments_, segment_weight_.data(), threshold, pieces)) return whole;
  return std::max(whole, pieces);
}

double EdgeEvaluator::exact_cost(const double* u, const double* v, Counters& counters) const noexcept {
  return l3_cost(u, v, std::numeric_limits<double>::infinity(), counters).cost;
}

EdgeEvaluator::L3Cost EdgeEvaluator::l3_cost(const double* u, const double* v, double threshold,
                                             Counters& counters) const noexcept {
  const auto start = std::chrono::steady_clock::now();
  constexpr int kMaxDim = 32;
  constexpr int kMaxNodes = 256;  // the largest GL order the settings accept
  constexpr int kBlock = 32;      // quadrature nodes whose forms (and CARM scales) are computed together
  double delta[kMaxDim];
  double q[kMaxNodes];
  double points[kBlock * kMaxDim];
  for (int i = 0; i < dim_; ++i) delta[i] = v[i] - u[i];
  const bool scaled = carm_ != nullptr && carm_->active();
  L3Cost result;
  if (base_.is_constant() && !scaled) {
    result.cost = kernels::midpoint_estimate(base_.quadratic_form(u, delta));  // eq. (9) is exact here
    counters.time_metric_s += seconds_since(start);
    return result;
  }
  const int n = static_cast<int>(rule_.nodes.size());
  const auto d = static_cast<std::size_t>(dim_);
  double base_cost = 0.0;
  // The integrand of eq. (9) at a block of nodes per call: a manipulator's diag(M(q)) is then one
  // SIMD pass over the nodes' configurations (MetricField::quadratic_forms).
  for (int begin = 0; begin < n; begin += kBlock) {
    const int count = std::min(kBlock, n - begin);
    for (int k = 0; k < count; ++k)
      for (std::size_t i = 0; i < d; ++i)
        points[static_cast<std::size_t>(k) * d + i] =
            u[i] + rule_.nodes[static_cast<std::size_t>(begin + k)] * delta[i];
    base_.quadratic_forms(points, count, delta, q + begin);
  }
  for (int k = 0; k < n; ++k)
    base_cost += rule_.weights[static_cast<std::size_t>(k)] * std::sqrt(q[k] > 0.0 ? q[k] : 0.0);
  if (!scaled) {
    result.cost = base_cost;
    counters.time_metric_s += seconds_since(start);
    return result;
  }
  // s >= 1 (eq. 14), so the cost under G alone is a lower bound of the cost under G_CARM: an
  // edge it already rejects is rejected without the O(N) sums of eq. (13).
  result.scaled = true;
  result.base_cost = base_cost;
  if (base_cost >= threshold) {
    result.cost = base_cost;
    result.lower_bound = true;
    counters.time_metric_s += seconds_since(start);
    return result;
  }
  // Every node lies within |delta| / 2 of the midpoint: one pass over the collision points finds
  // those that matter to any of them (CollisionAdaptiveMetric::l3_scales).
  double mid[kMaxDim];
  double half_length = 0.0;
  for (std::size_t i = 0; i < d; ++i) {
    mid[i] = u[i] + 0.5 * delta[i];
    half_length += delta[i] * delta[i];
  }
  half_length = 0.5 * std::sqrt(half_length);
  double scales[kBlock];
  double cost = 0.0;
  for (int begin = 0; begin < n; begin += kBlock) {
    const int count = std::min(kBlock, n - begin);
    for (int k = 0; k < count; ++k)
      for (std::size_t i = 0; i < d; ++i)
        points[static_cast<std::size_t>(k) * d + i] = u[i] + rule_.nodes[static_cast<std::size_t>(begin + k)] * delta[i];
    carm_->l3_scales(points, count, mid, half_length, scales);
    for (int k = 0; k < count; ++k) {
      const double qs = q[begin + k] * scales[k];
      cost += rule_.weights[static_cast<std::size_t>(begin + k)] * std::sqrt(qs > 0.0 ? qs : 0.0);
    }
  }
  result.cost = cost;
  counters.time_metric_s += seconds_since(start);
  return result;
}

EdgeEvaluation EdgeEvaluator::evaluate(const double* u, const double* v, double threshold, bool use_cascade,
                                       double* hit, Counters& counters) const noexcept {
  PreparedEdge prepared;
  prepare(u, v, threshold, use_cascade, prepared);
  return decide(prepared, threshold, hit, counters);
}

void EdgeEvaluator::prepare(const double* u, const double* v, double threshold, bool use_cascade,
                            PreparedEdge& out) const noexcept {
  prepare_cost(u, v, threshold, use_cascade, out);
  if (!out.needs_collision) return;
  const auto start = std::chrono::steady_clock::now();
  out.check = validity_.check_motion(u, v, motion_, out.hit.data());
  out.collision_seconds = seconds_since(start);
  out.needs_collision = false;
}

void EdgeEvaluator::prepare_collisions(const double* const* u, const double* const* v, PreparedEdge* const* edges,
                                       int count) const noexcept {
  constexpr int kMaxBatch = 64;
  constexpr int kMaxDim = 32;
  MotionCheck checks[kMaxBatch];
  double hits[kMaxBatch * kMaxDim];
  for (int begin = 0; begin < count; begin += kMaxBatch) {
    const int n = std::min(kMaxBatch, count - begin);
    const auto start = std::chrono::steady_clock::now();
    validity_.check_motions(u + begin, v + begin, n, motion_, checks, hits);
    const double share = seconds_since(start) / n;
    for (int i = 0; i < n; ++i) {
      PreparedEdge& e = *edges[begin + i];
      e.check = checks[i];
      if (checks[i].has_hit)
        for (int k = 0; k < dim_; ++k) e.hit[static_cast<std::size_t>(k)] = hits[i * dim_ + k];
      e.collision_seconds = share;
      e.needs_collision = false;
    }
  }
}

void EdgeEvaluator::prepare_costs(const double* const* u, const double* const* v, const double* thresholds,
                                  int count, bool use_cascade, PreparedEdge* out) const noexcept {
  if (!use_cascade || cache_ == nullptr || !cache_->has_simd_forms()) {
    for (int i = 0; i < count; ++i) prepare_cost(u[i], v[i], thresholds[i], use_cascade, out[i]);
    return;
  }
  // Blocks of kBlock edges, structure-of-arrays: row k of a point set holds coordinate k.
  constexpr int kBlock = 16;
  constexpr int kMaxDim = kernels::kMaxDiagonalGridDim;  // has_simd_forms() bounds the dimension
  constexpr std::size_t kStride = kBlock;
  double start[kMaxDim * kBlock], mid[kMaxDim * kBlock], end[kMaxDim * kBlock], delta[kMaxDim * kBlock];
  double q_start[kBlock], q_mid[kBlock], q_end[kBlock], eta[kBlock], l1[kBlock], l2[kBlock];
  MetricCache::EdgeBounds bounds[kBlock];
  kernels::CascadeOutcome outcome[kBlock];
  for (int begin = 0; begin < count; begin += kBlock) {
    const int n = std::min(kBlock, count - begin);
    const auto clock = std::chrono::steady_clock::now();
    for (int i = 0; i < n; ++i) {
      const double* a = u[begin + i];
      const double* b = v[begin + i];
      for (int k = 0; k < dim_; ++k) {
        const std::size_t at = static_cast<std::size_t>(k) * kStride + static_cast<std::size_t>(i);
        start[at] = a[k];
        end[at] = b[k];
        delta[at] = b[k] - a[k];        // prepare_cost's arithmetic, operand for operand
        mid[at] = 0.5 * (a[k] + b[k]);
      }
      eta[i] = cache_->deflation(a, b, bound_segments_ > 0 ? &bounds[i] : nullptr);
    }
    const auto m = static_cast<std::size_t>(n);
    cache_->quadratic_forms(mid, delta, kStride, m, q_mid);
    cache_->quadratic_forms(start, delta, kStride, m, q_start);
    cache_->quadratic_forms(end, delta, kStride, m, q_end);
    kernels::simd::cascade_l1_l2(q_start, q_mid, q_end, eta, thresholds + begin, m, l1, l2, outcome);
    // The cascade's share of the block's time, split evenly: counters are sums, and an edge's
    // own share is not measurable at this grain.
    const double share = seconds_since(clock) / n;
    for (int i = 0; i < n; ++i) {
      PreparedEdge& e = out[begin + i];
      e = PreparedEdge{};
      e.threshold = thresholds[begin + i];
      e.cascade = true;
      e.metric_seconds = share;
      // prepare_cost's sequence: the certified bound first (its L1/L2 values are then unused).
      if (bound_segments_ > 0 && bounds[i].integrand_lower > 0.0) {
        e.l1_certified = certified_bound(u[begin + i], v[begin + i], bounds[i], e.threshold);
        if (e.l1_certified >= e.threshold) continue;
      }
      e.l1_bound = l1[i] / eta[i];  // eq. (9')
      if (outcome[i] == kernels::CascadeOutcome::kRejectedL1) continue;
      e.l2_bound = l2[i] / eta[i];  // eq. (10)
      if (outcome[i] == kernels::CascadeOutcome::kRejectedL2) continue;
      Counters timing;  // only its time fields are read
      finish_cost(u[begin + i], v[begin + i], e.threshold, timing, e);
    }
  }
}

void EdgeEvaluator::finish_cost(const double* u, const double* v, double threshold, Counters& timing,
                                PreparedEdge& out) const noexcept {
  const L3Cost l3 = l3_cost(u, v, threshold, timing);
  out.metric_seconds += timing.time_metric_s;
  out.l3_known = true;
  out.cost = l3.cost;
  out.cost_is_lower_bound = l3.lower_bound;
  out.scaled = l3.scaled;
  out.base_cost = l3.base_cost;
  out.needs_collision = l3.cost < threshold;
}

void EdgeEvaluator::prepare_cost(const double* u, const double* v, double threshold, bool use_cascade,
                                 PreparedEdge& out) const noexcept {
  // Each stage is computed only when the previous one passes at `threshold`; decide() at any
  // threshold t <= `threshold` reaches a stage only if it passed at t, hence also here.
  out = PreparedEdge{};
  out.threshold = threshold;
  Counters timing;  // only its time fields are read
  if (use_cascade && cache_ != nullptr) {
    out.cascade = true;
    const auto start = std::chrono::steady_clock::now();
    constexpr int kMaxDim = 32;
    double delta[kMaxDim];
    double mid[kMaxDim];
    for (int i = 0; i < dim_; ++i) {
      delta[i] = v[i] - u[i];
      mid[i] = 0.5 * (u[i] + v[i]);
    }
    MetricCache::EdgeBounds bounds;
    double eta = 0.0;
    bool rejected = false;
    if (pieces_before_box_ && bound_segments_ >= 2 && cache_->cell_bounds(u, v, bounds) &&
        bounds.integrand_lower > 0.0) {
      // The pieces' bound before the box centre's diag(M(q)) (issue 13): on Tiago it rejects
      // most edges the whole box's bound would (and more), so the box centre is evaluated only
      // for the edges that pass, where eta_e needs it. The same decisions as certified_bound()
      // after deflation(), at every threshold up to `threshold`: the cells' whole-edge bound is
      // at most the box's (each entry is), and without the centre as an anchor the staged
      // pieces' value is only a lower value of the full sum, which does not depend on anchors
      // and is at least the box's bound; an edge that passes gets certified_bound()'s value.
      const double cells_whole = bound_weight_ * bounds.integrand_lower * (1.0 - 1e-12);
      double pieces = -std::numeric_limits<double>::infinity();
      const bool have_pieces =
          cells_whole < threshold &&
          cache_->segment_bound(u, v, bounds, bound_segments_, segment_weight_.data(), threshold, pieces);
      if (cells_whole >= threshold) {
        out.l1_certified = cells_whole;
        rejected = true;
      } else if (have_pieces && pieces >= threshold) {
        out.l1_certified = pieces;
        rejected = true;
      } else {
        // pieces, if any, is the full sum (a partial value is returned only at threshold).
        eta = cache_->finish_deflation(u, v, bounds);
        const double whole = bound_weight_ * bounds.integrand_lower * (1.0 - 1e-12);
        out.l1_certified = whole >= threshold || !have_pieces ? whole : std::max(whole, pieces);
        rejected = out.l1_certified >= threshold;
      }
    } else {
      eta = cache_->deflation(u, v, bound_segments_ > 0 ? &bounds : nullptr);
      if (bound_segments_ > 0 && bounds.integrand_lower > 0.0) {
        out.l1_certified = certified_bound(u, v, bounds, threshold);
        rejected = out.l1_certified >= threshold;
      }
    }
    double q_start = 0.0, q_mid = 0.0, q_end = 0.0;
    if (rejected) {
      // The certified bound decided: L1/L2's estimates are not needed.
    } else if (cache_->scale_is_exact()) {
      // s >= 1: the unscaled midpoint value already bounds L1 from below, so an edge it rejects
      // is rejected at L1 without summing eq. (13). Otherwise the three scales come from one pass.
      const double q_mid_unscaled = cache_->unscaled_quadratic_form(mid, delta);
      out.l1_bound = kernels::midpoint_estimate(q_mid_unscaled) / eta;
      rejected = out.l1_bound >= threshold;
      if (!rejected) {
        double points[3 * kMaxDim];
        double scales[3];
        double half_length = 0.0;
        for (int i = 0; i < dim_; ++i) {
          points[i] = u[i];
          points[dim_ + i] = mid[i];
          points[2 * dim_ + i] = v[i];
          half_length += delta[i] * delta[i];
        }
        cache_->carm()->l3_scales(points, 3, mid, 0.5 * std::sqrt(half_length), scales);
        q_mid = scales[1] * q_mid_unscaled;
        q_start = scales[0] * cache_->unscaled_quadratic_form(u, delta);
        q_end = scales[2] * cache_->unscaled_quadratic_form(v, delta);
      }
    } else {
      q_mid = cache_->quadratic_form(mid, delta);
    }
    if (!rejected) {
      out.l1_bound = kernels::midpoint_estimate(q_mid) / eta;  // eq. (9')
      rejected = out.l1_bound >= threshold;
    }
    if (!rejected) {
      if (!cache_->scale_is_exact()) {
        q_start = cache_->quadratic_form(u, delta);
        q_end = cache_->quadratic_form(v, delta);
      }
      out.l2_bound = kernels::simpson_estimate(q_start, q_mid, q_end) / eta;  // eq. (10)
      rejected = out.l2_bound >= threshold;
    }
    out.metric_seconds = seconds_since(start);
    if (rejected) return;
  }
  finish_cost(u, v, threshold, timing, out);
}

EdgeEvaluation EdgeEvaluator::decide(const PreparedEdge& prepared, double threshold, double* hit,
                                     Counters& counters) const noexcept {
  // The same sequence of tests as the stages of prepare(), now at `threshold`.
  ++counters.edges_considered;
  counters.time_metric_s += prepared.metric_seconds;
  counters.time_collision_s += prepared.collision_seconds;
  EdgeEvaluation result;
  if (prepared.cascade) {
    if (prepared.l1_certified >= threshold || prepared.l1_bound >= threshold) {
      ++counters.rejected_l1;
      if (!(prepared.l1_bound >= threshold)) ++counters.rejected_by_bound;
      result.outcome = EdgeOutcome::kRejectedL1;
      return result;
    }
    if (prepared.l2_bound >= threshold) {
      ++counters.rejected_l2;
      result.outcome = EdgeOutcome::kRejectedL2;
      return result;
    }
  }
  result.cost = prepared.cost;
  result.cost_is_lower_bound = prepared.cost_is_lower_bound;
  if (prepared.scaled && prepared.base_cost >= threshold) {
    result.cost = prepared.base_cost;  // what L3's early stop at this threshold reports
    result.cost_is_lower_bound = true;
  }
  if (result.cost >= threshold) {
    ++counters.rejected_l3;
    result.outcome = EdgeOutcome::kRejectedL3;
    return result;
  }
  counters.collision_checks += prepared.check.checks;
  if (!prepared.check.valid) {
    ++counters.rejected_collision;
    result.outcome = EdgeOutcome::kInCollision;
    result.has_hit = prepared.check.has_hit;
    if (result.has_hit && hit != nullptr)  // callers that do not learn from collisions pass null
      for (int i = 0; i < dim_; ++i) hit[i] = prepared.hit[static_cast<std::size_t>(i)];
    return result;
  }
  result.outcome = EdgeOutcome::kAccepted;
  return result;
}

}  // namespace ritstar

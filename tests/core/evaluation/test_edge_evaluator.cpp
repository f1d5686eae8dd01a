// Unit tests of the edge evaluator (core/evaluation/edge_evaluator.hpp): exact costs by Gauss-Legendre
// quadrature, outcomes and counters, and the project's required randomized property: the deflated
// cascade never rejects an edge that full L3 evaluation would accept.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/evaluation/carm.hpp"
#include "core/evaluation/edge_evaluator.hpp"
#include "core/evaluation/metric_cache.hpp"
#include "core/model/error.hpp"
#include "core/model/metric_fields.hpp"
#include "core/model/result.hpp"
#include "core/model/rng.hpp"
#include "core/model/types.hpp"
#include "core/model/validity.hpp"
#include "kernels/gauss_legendre.hpp"
#include "tests/support/metric_scenarios.hpp"
#include "tests/support/test_metrics.hpp"

namespace ritstar {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

using namespace test_support;

// Every state and motion is valid: the evaluator's outcome is then decided by the cost alone.
class AlwaysValid final : public ValidityChecker {
 public:
  explicit AlwaysValid(int dim) : dim_(dim) {}
  int dim() const noexcept override { return dim_; }
  bool is_state_valid(const double*) const noexcept override { return true; }
  MotionCheck check_motion(const double*, const double*, const MotionCheckSettings&, double*) const noexcept override {
    MotionCheck check;
    check.checks = 1;
    return check;
  }

 private:
  int dim_;
};

// Every motion collides, with the first hit at the edge's midpoint.
class AlwaysCollides final : public ValidityChecker {
 public:
  explicit AlwaysCollides(int dim) : dim_(dim) {}
  int dim() const noexcept override { return dim_; }
  bool is_state_valid(const double*) const noexcept override { return false; }
  MotionCheck check_motion(const double* a, const double* b, const MotionCheckSettings&,
                           double* hit) const noexcept override {
    MotionCheck check;
    check.valid = false;
    check.checks = 3;
    if (hit != nullptr) {
      for (int i = 0; i < dim_; ++i) hit[i] = 0.5 * (a[i] + b[i]);
      check.has_hit = true;
    }
    return check;
  }

 private:
  int dim_;
};

// ----------------------------------------------------------------------------------------------
// EdgeEvaluator
// ----------------------------------------------------------------------------------------------

TEST(EdgeEvaluator, ExactCostOfConstantMetricIsTheNorm) {
  RandomStream rng(9, StreamId::kTesting);
  for (int trial = 0; trial < 100; ++trial) {
    const int d = 1 + static_cast<int>(rng.below(6));
    const MatrixX g = trial % 2 ? random_spd(rng, d) : random_diagonal(rng, d);
    const ConstantMetric metric(g);
    const AlwaysValid valid(d);
    const int n = 1 + static_cast<int>(rng.below(12));
    EdgeEvaluator evaluator(metric, valid, MotionCheckSettings{}, n);
    // A CARM with alpha = 0 is active but scales by exactly 1: this forces the GL-n path.
    CarmSettings settings;
    settings.alpha = 0.0;
    CollisionAdaptiveMetric carm(d, settings);
    const Bounds b = random_bounds(rng, d);
    MetricCache cache;
    cache.build(metric, nullptr, b, 3);
    const VectorX point = random_vector(rng, d, 0, 1);
    carm.record_collision(point.data());
    carm.update(cache.grid());
    Counters counters;
    for (int p = 0; p < 20; ++p) {
      const VectorX u = random_vector(rng, d, -2, 2), v = random_vector(rng, d, -2, 2);
      const VectorX delta = v - u;
      const double expected = std::sqrt(delta.dot(g * delta));
      evaluator.set_carm(nullptr);
      EXPECT_NEAR(evaluator.exact_cost(u.data(), v.data(), counters), expected, 1e-14 * expected);
      evaluator.set_carm(&carm);
      EXPECT_NEAR(evaluator.exact_cost(u.data(), v.data(), counters), expected, 1e-14 * expected) << "GL-" << n;
    }
  }
}

TEST(EdgeEvaluator, ExactCostIsGaussLegendreExactForPolynomialIntegrands) {
  // Integrand (1 + (alpha + beta t)^m) sqrt(q0): exact for m <= 2n - 1 (Lemma 1), not for m = 2n.
  RandomStream rng(10, StreamId::kTesting);
  const AlwaysValid valid(3);
  for (int n = 1; n <= 12; ++n) {
    for (int m = 1; m <= 2 * n; ++m) {
      const MatrixX g0 = random_spd(rng, 3);
      VectorX a(3);
      for (int i = 0; i < 3; ++i) a[i] = rng.uniform(0.5, 1.0);
      const PolynomialSquareMetric metric(g0, a, m);
      EdgeEvaluator evaluator(metric, valid, MotionCheckSettings{}, n);
      // a . x >= 0 along the edge, and a . D large against a . u, so that the degree-2n error
      // (relative size ~ (n!)^4 / ((2n)!)^2) is far above round-off.
      const VectorX u = random_vector(rng, 3, 0.0, 0.05), v = random_vector(rng, 3, 0.8, 1.0);
      const VectorX delta = v - u;
      const double alpha = a.dot(u), beta = a.dot(delta);
      const double poly = 1.0 + (std::pow(alpha + beta, m + 1) - std::pow(alpha, m + 1)) / ((m + 1) * beta);
      const double expected = poly * std::sqrt(delta.dot(g0 * delta));
      Counters counters;
      const double cost = evaluator.exact_cost(u.data(), v.data(), counters);
      if (m <= 2 * n - 1) {
        EXPECT_NEAR(cost, expected, 1e-12 * expected) << "n=" << n << " m=" << m;
      } else if (n <= 6) {
        EXPECT_GT(std::abs(cost - expected), 1e-11 * expected) << "n=" << n << " m=" << m;
      }
    }
  }
}

TEST(EdgeEvaluator, ExactCostConvergesForRadialMetric) {
  // Against a fine composite Simpson rule of the exact integrand.
  RandomStream rng(11, StreamId::kTesting);
  for (int trial = 0; trial < 30; ++trial) {
    const int d = 2 + static_cast<int>(rng.below(3));
    const RadialConformalMetric metric(random_spd(rng, d), random_vector(rng, d, -1, 1), rng.uniform(0.0, 5.0));
    const AlwaysValid valid(d);
    EdgeEvaluator evaluator(metric, valid, MotionCheckSettings{}, 10);
    const VectorX u = random_vector(rng, d, -1, 1), v = random_vector(rng, d, -1, 1);
    const VectorX delta = v - u;
    const int steps = 2000;
    double simpson = 0.0;
    for (int k = 0; k <= steps; ++k) {
      const VectorX x = u + (static_cast<double>(k) / steps) * delta;
      const double w = (k == 0 || k == steps) ? 1.0 : (k % 2 ? 4.0 : 2.0);
      simpson += w * std::sqrt(metric.quadratic_form(x.data(), delta.data()));
    }
    simpson /= 3.0 * steps;
    Counters counters;
    // GL-10 (the paper's L3) is accurate to ~1e-6 on these analytic integrands; GL-64 to
    // round-off. A wrong node, weight or scaling would be off by far more.
    EXPECT_NEAR(evaluator.exact_cost(u.data(), v.data(), counters), simpson, 1e-5 * simpson);
    EdgeEvaluator fine(metric, valid, MotionCheckSettings{}, 64);
    EXPECT_NEAR(fine.exact_cost(u.data(), v.data(), counters), simpson, 1e-11 * simpson);
  }
}

TEST(EdgeEvaluator, OutcomesAndCounters) {
  const int d = 2;
  const RadialConformalMetric metric(MatrixX::Identity(d, d), VectorX::Zero(d), 1.0);
  const Bounds b{VectorX::Constant(d, -1.0), VectorX::Constant(d, 1.0)};
  MetricCache cache;
  cache.build(metric, nullptr, b, 9);
  const AlwaysValid valid(d);
  const AlwaysCollides blocked(d);
  EdgeEvaluator ok(metric, valid, MotionCheckSettings{}, 10);
  EdgeEvaluator hit(metric, blocked, MotionCheckSettings{}, 10);
  ok.set_cache(&cache);
  hit.set_cache(&cache);
  const double u[2] = {-0.5, -0.2}, v[2] = {0.4, 0.3};
  Counters counters;
  const double cost = ok.exact_cost(u, v, counters);
  double point[2] = {kNaN, kNaN};

  // Generous threshold: accepted, with the L3 cost reported.
  EdgeEvaluation e = ok.evaluate(u, v, 10.0 * cost, true, point, counters);
  EXPECT_EQ(e.outcome, EdgeOutcome::kAccepted);
  EXPECT_DOUBLE_EQ(e.cost, cost);
  EXPECT_FALSE(e.has_hit);
  // A threshold far below the cost is rejected by the cascade before L3.
  e = ok.evaluate(u, v, 0.1 * cost, true, point, counters);
  EXPECT_TRUE(e.outcome == EdgeOutcome::kRejectedL1 || e.outcome == EdgeOutcome::kRejectedL2);
  // Without the cascade the same edge goes to L3.
  e = ok.evaluate(u, v, 0.1 * cost, false, point, counters);
  EXPECT_EQ(e.outcome, EdgeOutcome::kRejectedL3);
  EXPECT_DOUBLE_EQ(e.cost, cost);
  // The threshold equal to the cost rejects (>=).
  e = ok.evaluate(u, v, cost, false, point, counters);
  EXPECT_EQ(e.outcome, EdgeOutcome::kRejectedL3);
  // Collision: reported with the checker's first hit.
  e = hit.evaluate(u, v, 10.0 * cost, true, point, counters);
  EXPECT_EQ(e.outcome, EdgeOutcome::kInCollision);
  EXPECT_TRUE(e.has_hit);
  EXPECT_DOUBLE_EQ(point[0], -0.05);
  EXPECT_DOUBLE_EQ(point[1], 0.05);
  EXPECT_EQ(counters.edges_considered, 5u);
  EXPECT_EQ(counters.rejected_l1 + counters.rejected_l2, 1u);
  EXPECT_EQ(counters.rejected_l3, 2u);
  EXPECT_EQ(counters.rejected_collision, 1u);
  EXPECT_EQ(counters.collision_checks, 1u + 3u);

  // Without a cache the cascade is skipped even when requested: the edge reaches L3.
  EdgeEvaluator no_cache(metric, valid, MotionCheckSettings{}, 10);
  e = no_cache.evaluate(u, v, 0.1 * cost, true, point, counters);
  EXPECT_EQ(e.outcome, EdgeOutcome::kRejectedL3);
  EXPECT_DOUBLE_EQ(e.cost, cost);
  // A zero-length edge costs nothing and is accepted.
  e = ok.evaluate(u, u, 1e-9, true, point, counters);
  EXPECT_EQ(e.outcome, EdgeOutcome::kAccepted);
  EXPECT_EQ(e.cost, 0.0);
  // An invalid quadrature order is refused at construction.
  EXPECT_THROW(EdgeEvaluator(metric, valid, MotionCheckSettings{}, 0), std::invalid_argument);
}

// The project's required property: over many random spatially varying metrics (radial conformal
// with random beta, centre and diagonal or full G0; a non-conformal field for the eigenvalue
// branch), with and without CARM (interpolated and exact scale), random edges and random
// thresholds, an edge rejected at L1 or L2 by the deflated cascade has an exact (L3) cost >=
// the threshold. Thresholds are drawn around the exact cost and around the deflated L1 / L2
// estimates themselves, where a wrong deflation would show first. The only slack is a relative
// 1e-12 for round-off between the cached and the exact evaluation of a constant metric.
struct PropertyTally {
  long evaluated = 0;
  long rejected_cascade = 0;
  long undeflated_overestimates = 0;  // an estimate above the exact cost: deflation was needed
  long batched_with_simd_forms = 0;   // edges prepare_costs sent through the SIMD kernels
  int directional_caches = 0;         // scenarios whose deflation bounds along Delta
};

// Everything prepare_cost() decides from, field by field (the timings aside).
void expect_same_prepared(const PreparedEdge& a, const PreparedEdge& b, const std::string& what) {
  EXPECT_EQ(a.threshold, b.threshold) << what;
  EXPECT_EQ(a.cascade, b.cascade) << what;
  EXPECT_EQ(a.l1_bound, b.l1_bound) << what;
  EXPECT_EQ(a.l2_bound, b.l2_bound) << what;
  EXPECT_EQ(a.l3_known, b.l3_known) << what;
  EXPECT_EQ(a.cost, b.cost) << what;
  EXPECT_EQ(a.cost_is_lower_bound, b.cost_is_lower_bound) << what;
  EXPECT_EQ(a.scaled, b.scaled) << what;
  EXPECT_EQ(a.base_cost, b.base_cost) << what;
  EXPECT_EQ(a.needs_collision, b.needs_collision) << what;
}

void run_cascade_property(CarmMode mode, MetricKind kind, std::uint64_t seed, int scenarios, PropertyTally& tally,
                          CascadeDeflation deflation = CascadeDeflation::kDirectional) {
  RandomStream rng(seed, StreamId::kTesting);
  for (int sc = 0; sc < scenarios; ++sc) {
    const auto s = random_scenario(rng, mode, kind, deflation);
    tally.directional_caches += s->cache->directional();
    const AlwaysValid valid(s->d);
    EdgeEvaluator evaluator(*s->base, valid, MotionCheckSettings{}, s->gl_nodes);
    evaluator.set_cache(s->cache.get());
    evaluator.set_carm(s->carm.get());
    Counters counters;
    std::vector<double> hit(static_cast<std::size_t>(s->d));
    // Every (edge, threshold) pair, for the batched preparation at the end.
    std::vector<VectorX> batch_u, batch_v;
    std::vector<double> batch_thresholds;
    for (int e = 0; e < 50; ++e) {
      VectorX u, v;
      random_edge(rng, *s, u, v);
      const double exact = evaluator.exact_cost(u.data(), v.data(), counters);
      const EdgeEvaluation full = evaluator.evaluate(u.data(), v.data(), kInf, false, hit.data(), counters);
      ASSERT_EQ(full.outcome, EdgeOutcome::kAccepted) << s->description;
      ASSERT_EQ(full.cost, exact) << s->description;
      // Our own copies of the deflated estimates.
      const VectorX delta = v - u, mid = 0.5 * (u + v);
      const double eta = s->cache->deflation(u.data(), v.data());
      const double l1 = std::sqrt(std::max(s->cache->quadratic_form(mid.data(), delta.data()), 0.0));
      const double l2 = (std::sqrt(std::max(s->cache->quadratic_form(u.data(), delta.data()), 0.0)) + 4.0 * l1 +
                         std::sqrt(std::max(s->cache->quadratic_form(v.data(), delta.data()), 0.0))) /
                        6.0;
      tally.undeflated_overestimates += std::max(l1, l2) > exact * (1 + 1e-9);
      std::vector<double> thresholds = {l1 / eta, l2 / eta, std::nextafter(l1 / eta, kInf), std::nextafter(l2 / eta, kInf),
                                        exact, std::nextafter(exact, kInf), l1, l2};
      for (int k = 0; k < 4; ++k) thresholds.push_back(exact * rng.uniform(0.2, 1.5));
      double max_threshold = 0.0;
      for (const double t : thresholds) max_threshold = std::max(max_threshold, t);
      for (std::size_t k = 0; k < thresholds.size(); ++k) {
        const double threshold = thresholds[k];
        if (!(threshold > 0.0)) continue;
        const EdgeEvaluation r = evaluator.evaluate(u.data(), v.data(), threshold, true, hit.data(), counters);
        ++tally.evaluated;
        batch_u.push_back(u);
        batch_v.push_back(v);
        batch_thresholds.push_back(threshold);
        if (r.outcome == EdgeOutcome::kRejectedL1 || r.outcome == EdgeOutcome::kRejectedL2) {
          ++tally.rejected_cascade;
          EXPECT_GE(exact, threshold * (1 - 1e-12))
              << s->description << "\n edge rejected at " << (r.outcome == EdgeOutcome::kRejectedL1 ? "L1" : "L2")
              << " with exact cost " << exact << " < threshold " << threshold << " (l1 " << l1 << ", l2 " << l2
              << ", eta " << eta << ")";
        } else if (r.outcome == EdgeOutcome::kRejectedL3) {
          EXPECT_GE(r.cost, threshold);
          if (r.cost_is_lower_bound) {
            // Rejected by the base-metric cost alone: a lower bound of the cost under s G.
            EXPECT_LE(r.cost, exact * (1 + 1e-12));
            EXPECT_TRUE(s->carm != nullptr);
          } else {
            EXPECT_EQ(r.cost, exact);
          }
        } else {
          EXPECT_EQ(r.outcome, EdgeOutcome::kAccepted);
          EXPECT_LT(r.cost, threshold);
          EXPECT_EQ(r.cost, exact);
        }
        // Prepared at the largest threshold and decided at this one, the edge gets exactly what
        // evaluate() gave it, counters included (how BIT* evaluates queued edges in parallel).
        {
          PreparedEdge prepared;
          evaluator.prepare(u.data(), v.data(), max_threshold, true, prepared);
          Counters direct, replayed;
          std::vector<double> hit_direct(hit.size()), hit_replayed(hit.size());
          const EdgeEvaluation a = evaluator.evaluate(u.data(), v.data(), threshold, true, hit_direct.data(), direct);
          const EdgeEvaluation b = evaluator.decide(prepared, threshold, hit_replayed.data(), replayed);
          EXPECT_EQ(a.outcome, b.outcome);
          EXPECT_EQ(a.cost, b.cost);
          EXPECT_EQ(a.cost_is_lower_bound, b.cost_is_lower_bound);
          EXPECT_EQ(a.has_hit, b.has_hit);
          if (a.has_hit) {
            EXPECT_EQ(hit_direct, hit_replayed);
          }
          EXPECT_EQ(direct.edges_considered, replayed.edges_considered);
          EXPECT_EQ(direct.rejected_l1, replayed.rejected_l1);
          EXPECT_EQ(direct.rejected_l2, replayed.rejected_l2);
          EXPECT_EQ(direct.rejected_l3, replayed.rejected_l3);
          EXPECT_EQ(direct.rejected_collision, replayed.rejected_collision);
          EXPECT_EQ(direct.collision_checks, replayed.collision_checks);
        }
        // The ablation without cascade agrees with the exact cost (checked on a subset: it only
        // repeats L3).
        if (k % 4 == 0) {
          const EdgeEvaluation plain = evaluator.evaluate(u.data(), v.data(), threshold, false, hit.data(), counters);
          EXPECT_EQ(plain.outcome, exact >= threshold ? EdgeOutcome::kRejectedL3 : EdgeOutcome::kAccepted);
        }
      }
    }
    // A batch (hundreds of edges: whole blocks and a remainder) prepares every edge exactly as
    // prepare_cost() does one at a time: how RIT*/BIT* run the cascade (edge_batch).
    std::vector<const double*> from, to;
    for (std::size_t i = 0; i < batch_u.size(); ++i) {
      from.push_back(batch_u[i].data());
      to.push_back(batch_v[i].data());
    }
    std::vector<PreparedEdge> batched(from.size());
    evaluator.prepare_costs(from.data(), to.data(), batch_thresholds.data(), static_cast<int>(from.size()), true,
                            batched.data());
    if (s->cache->has_simd_forms()) tally.batched_with_simd_forms += static_cast<long>(from.size());
    for (std::size_t i = 0; i < from.size(); ++i) {
      PreparedEdge single;
      evaluator.prepare_cost(from[i], to[i], batch_thresholds[i], true, single);
      expect_same_prepared(batched[i], single, s->description + ", batched edge " + std::to_string(i));
      if (::testing::Test::HasFailure()) return;
    }
  }
}

TEST(CascadeProperty, NeverRejectsAnEdgeFullEvaluationWouldAcceptWithoutCarm) {
  PropertyTally tally;
  run_cascade_property(CarmMode::kNone, MetricKind::kRadial, 1001, 120, tally);
  EXPECT_GT(tally.rejected_cascade, tally.evaluated / 10);
  // The undeflated estimates overshoot the exact cost on a sizeable share of edges, so the test
  // would catch a missing or too-small deflation.
  EXPECT_GT(tally.undeflated_overestimates, 200);
  // Radial fields on a diagonal G0 have a full diagonal grid: the SIMD batch path ran.
  EXPECT_GT(tally.batched_with_simd_forms, 1000);
}

TEST(CascadeProperty, NeverRejectsAnEdgeFullEvaluationWouldAcceptWithInterpolatedCarm) {
  PropertyTally tally;
  run_cascade_property(CarmMode::kInterpolated, MetricKind::kRadial, 1002, 120, tally);
  EXPECT_GT(tally.rejected_cascade, tally.evaluated / 10);
  EXPECT_GT(tally.undeflated_overestimates, 200);
  // Radial fields on a diagonal G0 have a full diagonal grid: the SIMD batch path ran.
  EXPECT_GT(tally.batched_with_simd_forms, 1000);
}

TEST(CascadeProperty, NeverRejectsAnEdgeFullEvaluationWouldAcceptWithExactCarm) {
  PropertyTally tally;
  run_cascade_property(CarmMode::kExact, MetricKind::kRadial, 1003, 100, tally);
  EXPECT_GT(tally.rejected_cascade, tally.evaluated / 10);
  EXPECT_GT(tally.undeflated_overestimates, 200);
}

TEST(CascadeProperty, NeverRejectsAnEdgeFullEvaluationWouldAcceptForNonConformalMetric) {
  for (CarmMode mode : {CarmMode::kNone, CarmMode::kInterpolated, CarmMode::kExact}) {
    PropertyTally tally;
    run_cascade_property(mode, MetricKind::kAxisQuadratic, 1004 + static_cast<std::uint64_t>(mode), 40, tally);
    EXPECT_GT(tally.rejected_cascade, tally.evaluated / 10);
  }
}

TEST(CascadeProperty, NeverRejectsAnEdgeFullEvaluationWouldAcceptForFactoredCache) {
  // A diagonal, non-conformal field with entry bounds: the directional deflation (the default)
  // and the paper's eigenvalue ratio are both checked.
  for (const CascadeDeflation deflation : {CascadeDeflation::kDirectional, CascadeDeflation::kEigenvalues}) {
    for (CarmMode mode : {CarmMode::kNone, CarmMode::kInterpolated, CarmMode::kExact}) {
      SCOPED_TRACE(cascade_deflation_name(deflation));
      PropertyTally tally;
      run_cascade_property(mode, MetricKind::kFactored, 1020 + static_cast<std::uint64_t>(mode), 40, tally, deflation);
      EXPECT_GT(tally.rejected_cascade, tally.evaluated / 10);
      EXPECT_EQ(tally.directional_caches, deflation == CascadeDeflation::kDirectional ? 40 : 0);
    }
  }
}

TEST(CascadeProperty, NeverRejectsAnEdgeFullEvaluationWouldAcceptForPeakedMetric) {
  for (CarmMode mode : {CarmMode::kNone, CarmMode::kInterpolated, CarmMode::kExact}) {
    PropertyTally tally;
    run_cascade_property(mode, MetricKind::kBump, 1010 + static_cast<std::uint64_t>(mode), 60, tally);
    EXPECT_GT(tally.rejected_cascade, tally.evaluated / 10);
    EXPECT_GT(tally.undeflated_overestimates, 200);
  }
}

}  // namespace
}  // namespace ritstar

// The two manipulator environments of Sec. V-A (experiments/scenes/robot_environment.hpp): start,
// goal, checker and kappa, the continuous check against fine sampling, and the metric cache and
// cascade on their inertia metric.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "core/evaluation/edge_evaluator.hpp"
#include "core/evaluation/metric_cache.hpp"
#include "core/model/error.hpp"
#include "core/model/rng.hpp"
#include "experiments/scenes/environment.hpp"
#include "experiments/scenes/text_file.hpp"
#include "geometry/inertia_metric.hpp"
#include "geometry/manipulator_checker.hpp"
#include "geometry/robot_kinematics.hpp"
#include "kernels/gauss_legendre.hpp"
#include "kernels/quadrature.hpp"
#include "tests/support/robot_scenes.hpp"

namespace ritstar {
namespace {

using namespace test_support;

// The scene's res = 3 cache with the directional deflation, as a run builds it without CARM.
MetricCache directional_cache(const Problem& p) {
  MetricCache cache;
  cache.build(*p.metric, nullptr, p.bounds, 3, CascadeDeflation::kDirectional);
  return cache;
}

// A random edge of the scene: u uniform in the bounds, v within `reach` of u on every axis.
void random_edge(const Problem& p, RandomStream& rng, double reach, VectorX& u, VectorX& v) {
  for (int i = 0; i < p.dim(); ++i) {
    u[i] = rng.uniform(p.bounds.lower[i], p.bounds.upper[i]);
    v[i] = std::clamp(u[i] + rng.uniform(-reach, reach), p.bounds.lower[i], p.bounds.upper[i]);
  }
}

// A view of a metric that hides its sparse support, so the cache stores the full res^d grid.
class FullSupport final : public MetricField {
 public:
  explicit FullSupport(const MetricField& m) : MetricField(m.dim()), m_(m) {}
  void evaluate(const double* x, double* out) const noexcept override { m_.evaluate(x, out); }
  bool is_diagonal() const noexcept override { return m_.is_diagonal(); }
  EigenBounds eigen_bounds(const double* lo, const double* hi) const override { return m_.eigen_bounds(lo, hi); }
  std::string describe() const override { return m_.describe(); }

 private:
  const MetricField& m_;
};

// An armature of the wrong length is refused naming the key the user wrote: the scene's
// robot.armature (with its line) or the override --set metric.armature.
TEST(RobotScene, WrongArmatureLengthNamesTheKeyWritten) {
  const auto message_of = [](const std::function<void()>& load) {
    try {
      load();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const std::string override_message = message_of([] {
    load_builtin_environment("ur10_drill_6d", {{"metric.armature", "1,2"}});
  });
  EXPECT_NE(
      override_message.find("--set metric.armature: needs 6 values (one per movable joint) or one for all, got 2"),
      std::string::npos)
      << override_message;
  EXPECT_EQ(override_message.find("robot.armature"), std::string::npos) << override_message;
  EXPECT_NE(message_of([] {
              load_builtin_environment("ur10_drill_6d", {{"metric.armature", "1,1,1,1,1,-1"}});
            }).find("--set metric.armature: values must be >= 0"),
            std::string::npos);

  const std::string path = environment_directory() + "/ur10_drill_6d.yaml";
  std::string text = read_text_file(path);
  const std::string line = "armature: 1.2";
  ASSERT_NE(text.find(line), std::string::npos);
  text.replace(text.find(line), line.size(), "armature: [1, 2, 3]");
  const std::string scene_message = message_of([&] { load_scene_text(text, path, {}); });
  EXPECT_NE(
      scene_message.find("robot.armature (line 15): needs 6 values (one per movable joint) or one for all, got 3"),
      std::string::npos)
      << scene_message;
  // One value is every joint's; six are one each.
  EXPECT_NO_THROW(load_builtin_environment("ur10_drill_6d", {{"metric.armature", "1,2,3,4,5,6"}}));
}

TEST(InertiaMetricTest, FactoredCacheEqualsTheFullGridAndTheCascadeStaysSound) {
  auto env = load_builtin_environment("ur10_drill_6d");
  const Problem& p = env->problem;
  MetricCache factored, full;
  factored.build(*p.metric, nullptr, p.bounds, 3);
  const FullSupport hidden(*p.metric);
  full.build(hidden, nullptr, p.bounds, 3);
  EXPECT_TRUE(factored.factored());
  EXPECT_FALSE(full.factored());
  EXPECT_LT(factored.stored_values(), full.stored_values() / 10);
  RandomStream rng(11, StreamId::kTesting);
  Counters counters;
  EdgeEvaluator evaluator(*p.metric, *p.validity, MotionCheckSettings{}, 10);
  evaluator.set_cache(&factored);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<double> u(6), v(6), delta(6);
    for (int i = 0; i < 6; ++i) {
      u[static_cast<std::size_t>(i)] = rng.uniform(p.bounds.lower[i], p.bounds.upper[i]);
      v[static_cast<std::size_t>(i)] = std::clamp(u[static_cast<std::size_t>(i)] + rng.uniform(-1.0, 1.0), p.bounds.lower[i], p.bounds.upper[i]);
      delta[static_cast<std::size_t>(i)] = v[static_cast<std::size_t>(i)] - u[static_cast<std::size_t>(i)];
    }
    const double a = factored.quadratic_form(u.data(), delta.data()), b = full.quadratic_form(u.data(), delta.data());
    EXPECT_NEAR(a, b, 1e-9 * (1.0 + b));
    // Sec. IV-C's guarantee: an edge whose exact cost is below the threshold is never rejected by
    // L1 or L2.
    const double cost = evaluator.exact_cost(u.data(), v.data(), counters);
    const EdgeEvaluation e = evaluator.evaluate(u.data(), v.data(), cost * (1 + 1e-9), true, nullptr, counters);
    EXPECT_NE(e.outcome, EdgeOutcome::kRejectedL1);
    EXPECT_NE(e.outcome, EdgeOutcome::kRejectedL2);
  }
}
// ---------------------------------------------------------------- the environments

class ManipulatorEnvironment : public ::testing::TestWithParam<EnvCase> {};

TEST_P(ManipulatorEnvironment, StartGoalFreeStraightMotionBlockedKappaNearPaper) {
  const EnvCase c = GetParam();
  auto env = load_builtin_environment(c.name);
  const Problem& p = env->problem;
  ASSERT_EQ(p.dim(), c.dim);
  ASSERT_TRUE(env->robot);
  for (int i = 0; i < c.dim; ++i) {
    EXPECT_EQ(p.bounds.lower[i], env->robot->lower(i));
    EXPECT_EQ(p.bounds.upper[i], env->robot->upper(i));
  }
  EXPECT_TRUE(p.validity->is_state_valid(p.start.data()));
  EXPECT_TRUE(p.validity->is_state_valid(p.goal.data()));
  // The straight start-goal motion collides, both at a fine discrete resolution and exactly.
  MotionCheckSettings fine;
  fine.mode = CollisionMode::kDiscrete;
  fine.max_step = 0.005;
  EXPECT_FALSE(p.validity->check_motion(p.start.data(), p.goal.data(), fine, nullptr).valid);
  MotionCheckSettings exact;
  EXPECT_FALSE(p.validity->check_motion(p.start.data(), p.goal.data(), exact, nullptr).valid);
  // Table III's collision settings and res = 3 come with the scene.
  const KeyValues& s = env->planner_settings;
  EXPECT_NE(std::find(s.begin(), s.end(), std::make_pair(std::string("collision.mode"), std::string("discrete"))), s.end());
  EXPECT_NE(std::find(s.begin(), s.end(), std::make_pair(std::string("collision.max_step"), std::string("0.1"))), s.end());
  EXPECT_NE(std::find(s.begin(), s.end(), std::make_pair(std::string("cache_resolution"), std::string("3"))), s.end());
  // The documented armature brings kappa near the paper's (Table III).
  const double kappa = measured_condition_number(*p.metric, p.bounds, 10000);
  EXPECT_NEAR(kappa, c.paper_kappa, 0.25 * c.paper_kappa);
  // The diagonal cache is factored: far below the res^d x d doubles of a full grid.
  MetricCache cache;
  cache.build(*p.metric, nullptr, p.bounds, 3);
  EXPECT_TRUE(cache.factored());
  EXPECT_LT(cache.stored_values(), 100000u);
}

TEST_P(ManipulatorEnvironment, ContinuousCheckIsSoundAgainstFineSampling) {
  auto env = load_builtin_environment(GetParam().name);
  const Problem& p = env->problem;
  const int d = p.dim();
  RandomStream rng(13, StreamId::kTesting);
  MotionCheckSettings exact, fine;
  fine.mode = CollisionMode::kDiscrete;
  fine.max_step = 0.002;
  int valid_edges = 0;
  for (int trial = 0; trial < 400 && valid_edges < 25; ++trial) {
    std::vector<double> a(static_cast<std::size_t>(d)), b(static_cast<std::size_t>(d));
    for (int i = 0; i < d; ++i) {
      a[static_cast<std::size_t>(i)] = p.start[i] + rng.uniform(-0.6, 0.6);
      b[static_cast<std::size_t>(i)] = a[static_cast<std::size_t>(i)] + rng.uniform(-0.4, 0.4);
    }
    if (!p.validity->is_state_valid(a.data()) || !p.validity->is_state_valid(b.data())) continue;
    if (!p.validity->check_motion(a.data(), b.data(), exact, nullptr).valid) continue;
    ++valid_edges;
    EXPECT_TRUE(p.validity->check_motion(a.data(), b.data(), fine, nullptr).valid);
  }
  EXPECT_GT(valid_edges, 5);
}

// collision.mode=certified (ManipulatorChecker::check_advancing) against a dense discrete check of
// 10^4 evenly spaced states on random edges with free ends: it never accepts an edge the dense
// check rejects, and it is not vacuous -- it accepts most of the edges the dense check finds free
// (it refuses only motions that come within kCertifiedClearance of contact, or that it cannot
// certify in its step budget). The edges mix short and long motions across the joint limits.
TEST_P(ManipulatorEnvironment, CertifiedCheckNeverAcceptsWhatDenseSamplingRejects) {
  auto env = load_builtin_environment(GetParam().name);
  const Problem& p = env->problem;
  const int d = p.dim();
  RandomStream rng(19, StreamId::kTesting);
  MotionCheckSettings certified, dense;
  certified.mode = CollisionMode::kCertified;
  dense.mode = CollisionMode::kDiscrete;
  dense.checks_per_edge = 10000;
  dense.max_step = 1e9;  // exactly checks_per_edge states
  int edges = 0, dense_free = 0, certified_free = 0;
  for (int trial = 0; trial < 4000 && edges < 80; ++trial) {
    // a anywhere in the limits, b a fraction of the way to another random state.
    const double fraction = std::array<double, 3>{0.2, 0.6, 1.0}[static_cast<std::size_t>(trial % 3)];
    std::vector<double> a(static_cast<std::size_t>(d)), b(static_cast<std::size_t>(d));
    for (int i = 0; i < d; ++i) {
      a[static_cast<std::size_t>(i)] = rng.uniform(p.bounds.lower[i], p.bounds.upper[i]);
      b[static_cast<std::size_t>(i)] =
          a[static_cast<std::size_t>(i)] +
          fraction * (rng.uniform(p.bounds.lower[i], p.bounds.upper[i]) - a[static_cast<std::size_t>(i)]);
    }
    if (!p.validity->is_state_valid(a.data()) || !p.validity->is_state_valid(b.data())) continue;
    ++edges;
    const bool accepted = p.validity->check_motion(a.data(), b.data(), certified, nullptr).valid;
    const bool sampled_free = p.validity->check_motion(a.data(), b.data(), dense, nullptr).valid;
    dense_free += sampled_free;
    certified_free += accepted;
    EXPECT_TRUE(sampled_free || !accepted) << "edge " << edges << " accepted by the certified check";
  }
  std::cout << GetParam().name << ": " << edges << " edges, " << dense_free << " free at 10^4 states, "
            << certified_free << " certified\n";
  ASSERT_EQ(edges, 80);
  EXPECT_GE(edges - dense_free, 10);  // the edges include collisions
  EXPECT_GE(dense_free, 10);
  EXPECT_GE(certified_free, dense_free * 3 / 4);
}

// The cascade on diag(M(q)) at the scene's res = 3: with either deflation the L1 and L2 bounds
// stay below the exact L3 cost of random edges (no edge an exact evaluation accepts is rejected,
// Sec. IV-C), and the directional one is never looser than the paper's eigenvalue ratio.
TEST_P(ManipulatorEnvironment, CascadeDeflationsStayBelowTheExactCost) {
  auto env = load_builtin_environment(GetParam().name);
  const Problem& p = env->problem;
  const int d = p.dim();
  MetricCache directional, eigenvalues;
  directional.build(*p.metric, nullptr, p.bounds, 3, CascadeDeflation::kDirectional);
  eigenvalues.build(*p.metric, nullptr, p.bounds, 3, CascadeDeflation::kEigenvalues);
  ASSERT_TRUE(directional.directional());
  ASSERT_FALSE(eigenvalues.directional());
  EdgeEvaluator evaluator(*p.metric, *p.validity, MotionCheckSettings{}, 10);  // exact_cost checks nothing
  RandomStream rng(14, StreamId::kTesting);
  Counters counters;
  double sum_directional = 0.0, sum_eigenvalues = 0.0;
  const int edges = 60;
  for (int e = 0; e < edges; ++e) {
    VectorX u(d), v(d);
    const double reach = e % 2 == 0 ? 0.3 : 1.5;  // short and long edges
    for (int i = 0; i < d; ++i) {
      u[i] = rng.uniform(p.bounds.lower[i], p.bounds.upper[i]);
      v[i] = std::clamp(u[i] + rng.uniform(-reach, reach), p.bounds.lower[i], p.bounds.upper[i]);
    }
    const double exact = evaluator.exact_cost(u.data(), v.data(), counters);
    const VectorX delta = v - u, mid = 0.5 * (u + v);
    for (const MetricCache* cache : {&directional, &eigenvalues}) {
      const double eta = cache->deflation(u.data(), v.data());
      const double l1 = kernels::midpoint_estimate(cache->quadratic_form(mid.data(), delta.data()));
      const double l2 = kernels::simpson_estimate(cache->quadratic_form(u.data(), delta.data()),
                                                  cache->quadratic_form(mid.data(), delta.data()),
                                                  cache->quadratic_form(v.data(), delta.data()));
      EXPECT_LE(l1 / eta, exact * (1 + 1e-12)) << "edge " << e;
      EXPECT_LE(l2 / eta, exact * (1 + 1e-12)) << "edge " << e;
    }
    const double a = directional.deflation(u.data(), v.data());
    const double b = eigenvalues.deflation(u.data(), v.data());
    EXPECT_LE(a, b * (1 + 1e-12)) << "edge " << e;
    sum_directional += a;
    sum_eigenvalues += b;
  }
  EXPECT_LT(sum_directional, sum_eigenvalues);
  std::cout << GetParam().name << ": mean eta directional " << sum_directional / edges << ", eigenvalues "
            << sum_eigenvalues / edges << "\n";
}

// The cascade's certified bounds (EdgeEvaluator::set_bound_segments) on diag(M(q)) at the
// scene's res = 3: the whole edge's integrand bound is at least L1's and L2's deflated estimates
// (so it rejects every edge they reject), each piece's bound is at most every integrand value of
// the L3 quadrature nodes in that piece, and the weighted sum of the pieces' bounds stays below
// the exact L3 cost, for short and long random edges.
TEST_P(ManipulatorEnvironment, CertifiedCascadeBoundsStayBelowTheIntegrand) {
  auto env = load_builtin_environment(GetParam().name);
  const Problem& p = env->problem;
  const int d = p.dim();
  const MetricCache cache = directional_cache(p);
  ASSERT_TRUE(cache.directional());
  EdgeEvaluator evaluator(*p.metric, *p.validity, MotionCheckSettings{}, 10);
  const kernels::QuadratureRule rule = kernels::gauss_legendre_rule(10);
  RandomStream rng(15, StreamId::kTesting);
  Counters counters;
  double tightest_gain = 0.0;
  for (int e = 0; e < 60; ++e) {
    VectorX u(d), v(d);
    random_edge(p, rng, e % 2 == 0 ? 0.3 : 1.5, u, v);
    const VectorX delta = v - u, mid = 0.5 * (u + v);
    const double exact = evaluator.exact_cost(u.data(), v.data(), counters);
    MetricCache::EdgeBounds bounds;
    const double eta = cache.deflation(u.data(), v.data(), &bounds);
    const double whole = bounds.integrand_lower;
    ASSERT_GT(whole, 0.0);
    const double l1 = kernels::midpoint_estimate(cache.quadratic_form(mid.data(), delta.data()));
    const double l2 = kernels::simpson_estimate(cache.quadratic_form(u.data(), delta.data()),
                                                cache.quadratic_form(mid.data(), delta.data()),
                                                cache.quadratic_form(v.data(), delta.data()));
    EXPECT_LE(l1 / eta, whole * (1 + 1e-12)) << "edge " << e;
    EXPECT_LE(l2 / eta, whole * (1 + 1e-12)) << "edge " << e;
    EXPECT_LE(whole, exact) << "edge " << e;
    for (int pieces : {1, 2, 4, 8}) {
      double lower[MetricCache::kMaxBoundSegments];
      ASSERT_TRUE(cache.segment_integrand_lower(u.data(), v.data(), bounds, pieces, lower));
      double bound = 0.0;
      for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
        const double t = rule.nodes[k];
        const int piece = std::min(pieces - 1, static_cast<int>(t * pieces));
        const VectorX x = u + t * delta;
        const double integrand = std::sqrt(p.metric->quadratic_form(x.data(), delta.data()));
        EXPECT_LE(lower[piece], integrand) << "edge " << e << " pieces " << pieces << " node " << k;
        bound += rule.weights[k] * lower[piece];
      }
      EXPECT_LE(bound, exact) << "edge " << e << " pieces " << pieces;
      if (pieces == 8) tightest_gain += bound / whole;
    }
  }
  // The pieces' bound is the sharper one on average (why the setting exists).
  EXPECT_GT(tightest_gain / 60, 1.0);
  std::cout << GetParam().name << ": mean ratio of the 8-piece bound to the whole edge's " << tightest_gain / 60
            << "\n";
}

// segment_bound (the pieces' bound in two stages: half the pieces evaluated, the others bounded
// from them and the box centre) decides every threshold as the full weighted sum of
// segment_integrand_lower does: below the threshold it is that sum bit for bit, and an early value
// that reaches the threshold is at most the full sum. Thresholds around the full sum, on short and
// long random edges, for even and odd piece counts.
TEST_P(ManipulatorEnvironment, StagedPieceBoundDecidesAsTheFullSum) {
  auto env = load_builtin_environment(GetParam().name);
  const Problem& p = env->problem;
  const int d = p.dim();
  const MetricCache cache = directional_cache(p);
  ASSERT_TRUE(cache.directional());
  RandomStream rng(16, StreamId::kTesting);
  int early = 0;
  for (int e = 0; e < 40; ++e) {
    VectorX u(d), v(d);
    random_edge(p, rng, e % 2 == 0 ? 0.3 : 1.5, u, v);
    MetricCache::EdgeBounds bounds;
    cache.deflation(u.data(), v.data(), &bounds);
    ASSERT_TRUE(bounds.has_centre);
    for (int pieces : {2, 3, 8, 16}) {
      double lower[MetricCache::kMaxBoundSegments], weights[MetricCache::kMaxBoundSegments];
      for (int j = 0; j < pieces; ++j) weights[j] = (1.0 + 0.1 * j) / pieces;
      ASSERT_TRUE(cache.segment_integrand_lower(u.data(), v.data(), bounds, pieces, lower));
      double full = 0.0;
      for (int j = 0; j < pieces; ++j) full += weights[j] * lower[j];
      full *= 1.0 - 1e-12;
      for (double factor : {0.3, 0.9, 0.999, 1.0, 1.001, 1.5}) {
        const double threshold = factor * full;
        double staged = 0.0;
        ASSERT_TRUE(cache.segment_bound(u.data(), v.data(), bounds, pieces, weights, threshold, staged));
        EXPECT_EQ(staged >= threshold, full >= threshold) << "edge " << e << " pieces " << pieces << " x" << factor;
        EXPECT_LE(staged, full) << "edge " << e << " pieces " << pieces << " x" << factor;
        if (staged < threshold) {
          EXPECT_EQ(std::memcmp(&staged, &full, sizeof(double)), 0) << "edge " << e << " pieces " << pieces;
        }
        early += staged != full;
      }
    }
  }
  // The first stage alone decides some of them (why it exists).
  EXPECT_GT(early, 0);
}

// deflation() in its two steps (cell_bounds, then finish_deflation) gives deflation()'s eta_e
// and bounds bit for bit, and the cells' integrand bound alone is at most the box's.
TEST_P(ManipulatorEnvironment, DeflationInTwoStepsIsDeflation) {
  auto env = load_builtin_environment(GetParam().name);
  const Problem& p = env->problem;
  const int d = p.dim();
  const MetricCache cache = directional_cache(p);
  RandomStream rng(17, StreamId::kTesting);
  const auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; };
  for (int e = 0; e < 40; ++e) {
    VectorX u(d), v(d);
    random_edge(p, rng, e % 2 == 0 ? 0.3 : 1.5, u, v);
    if (e == 0) v = u;  // a zero-length edge
    MetricCache::EdgeBounds whole, steps;
    const double eta = cache.deflation(u.data(), v.data(), &whole);
    ASSERT_TRUE(cache.cell_bounds(u.data(), v.data(), steps));
    const double cells_only = steps.integrand_lower;
    EXPECT_FALSE(steps.has_centre);
    EXPECT_LE(cells_only, whole.integrand_lower) << "edge " << e;
    EXPECT_TRUE(same(cache.finish_deflation(u.data(), v.data(), steps), eta)) << "edge " << e;
    EXPECT_TRUE(same(steps.integrand_lower, whole.integrand_lower)) << "edge " << e;
    EXPECT_TRUE(same(steps.scale_lower, whole.scale_lower));
    EXPECT_EQ(steps.has_centre, whole.has_centre);
    for (int i = 0; i < d; ++i) {
      EXPECT_TRUE(same(steps.cell_lower[i], whole.cell_lower[i]));
      EXPECT_TRUE(same(steps.centre[i], whole.centre[i]));
      EXPECT_TRUE(same(steps.centre_values[i], whole.centre_values[i]));
    }
  }
}

// prepare_cost() with the pieces' bound before the box centre's diag(M(q)) (the default) decides
// every edge as the order deflation() then certified_bound() does, at the prepared threshold and
// below it (decide() at lower thresholds, as BIT*'s look-ahead does): the same outcome, cost and
// counters. Thresholds around the exact cost and around the whole box's bound, on short and long
// random edges; both orders are seen to decide some edges (the early one with a different bound
// value) and to pass others.
TEST_P(ManipulatorEnvironment, PiecesBeforeTheBoxDecideAsTheBoxFirst) {
  auto env = load_builtin_environment(GetParam().name);
  const Problem& p = env->problem;
  const int d = p.dim();
  const MetricCache cache = directional_cache(p);
  EdgeEvaluator pieces_first(*p.metric, *p.validity, MotionCheckSettings{}, 10);
  EdgeEvaluator box_first(*p.metric, *p.validity, MotionCheckSettings{}, 10);
  for (EdgeEvaluator* evaluator : {&pieces_first, &box_first}) {
    evaluator->set_cache(&cache);
    evaluator->set_bound_segments(8);
  }
  box_first.set_pieces_before_box(false);
  RandomStream rng(18, StreamId::kTesting);
  Counters scratch;
  int decided_early = 0, passed = 0;
  for (int e = 0; e < 40; ++e) {
    VectorX u(d), v(d);
    random_edge(p, rng, e % 2 == 0 ? 0.3 : 1.5, u, v);
    const double exact = pieces_first.exact_cost(u.data(), v.data(), scratch);
    MetricCache::EdgeBounds bounds;
    cache.deflation(u.data(), v.data(), &bounds);
    std::vector<double> thresholds;
    for (double f : {0.2, 0.5, 0.8, 0.95, 0.999, 1.001, 1.5}) thresholds.push_back(f * exact);
    for (double f : {1.0 - 1e-12, 1.0, 1.0 + 1e-12, 1.1, 1.5}) thresholds.push_back(f * bounds.integrand_lower);
    for (const double threshold : thresholds) {
      PreparedEdge a, b;
      pieces_first.prepare_cost(u.data(), v.data(), threshold, true, a);
      box_first.prepare_cost(u.data(), v.data(), threshold, true, b);
      decided_early += a.l1_certified != b.l1_certified;
      passed += a.l3_known;
      // decide() reads the motion check of an edge that reaches it.
      const double* up = u.data();
      const double* vp = v.data();
      PreparedEdge* ap = &a;
      PreparedEdge* bp = &b;
      if (a.needs_collision) pieces_first.prepare_collisions(&up, &vp, &ap, 1);
      if (b.needs_collision) box_first.prepare_collisions(&up, &vp, &bp, 1);
      for (double f : {1.0, 0.97, 0.6}) {
        const double t = f * threshold;
        Counters ca, cb;
        const EdgeEvaluation ra = pieces_first.decide(a, t, nullptr, ca);
        const EdgeEvaluation rb = box_first.decide(b, t, nullptr, cb);
        EXPECT_EQ(ra.outcome, rb.outcome) << "edge " << e << " threshold " << threshold << " x" << f;
        EXPECT_EQ(ra.cost, rb.cost) << "edge " << e;
        EXPECT_EQ(ra.cost_is_lower_bound, rb.cost_is_lower_bound);
        EXPECT_EQ(ca.rejected_l1, cb.rejected_l1) << "edge " << e;
        EXPECT_EQ(ca.rejected_by_bound, cb.rejected_by_bound) << "edge " << e;
        EXPECT_EQ(ca.rejected_l2, cb.rejected_l2) << "edge " << e;
        EXPECT_EQ(ca.rejected_l3, cb.rejected_l3) << "edge " << e;
        EXPECT_EQ(ca.collision_checks, cb.collision_checks) << "edge " << e;
      }
    }
  }
  EXPECT_GT(decided_early, 0);
  EXPECT_GT(passed, 0);
}

INSTANTIATE_TEST_SUITE_P(Robots, ManipulatorEnvironment, ::testing::ValuesIn(kManipulatorScenes),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace ritstar

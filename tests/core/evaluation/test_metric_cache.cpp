// Unit tests of the metric cache (core/evaluation/metric_cache.hpp), with and without CARM: exact at
// the grid nodes and for constant metrics, the deflation of Sec. IV-C (eigenvalue ratio and
// directional bound), the factored storage, copies, and the node layout the SIMD kernels read.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/evaluation/carm.hpp"
#include "core/evaluation/metric_cache.hpp"
#include "core/model/metric_fields.hpp"
#include "core/model/rng.hpp"
#include "core/model/types.hpp"
#include "kernels/interpolation.hpp"
#include "kernels/simd_quadrature.hpp"
#include "tests/support/metric_scenarios.hpp"
#include "tests/support/simd_targets.hpp"
#include "tests/support/test_metrics.hpp"

namespace ritstar {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using namespace test_support;

// ----------------------------------------------------------------------------------------------
// MetricCache
// ----------------------------------------------------------------------------------------------

TEST(MetricCache, ExactAtGridNodes) {
  RandomStream rng(4, StreamId::kTesting);
  for (int trial = 0; trial < 30; ++trial) {
    const CarmMode mode = trial % 3 == 0   ? CarmMode::kNone
                          : trial % 3 == 1 ? CarmMode::kInterpolated
                                           : CarmMode::kExact;
    const auto s = random_scenario(rng, mode, kind_for(trial));
    const std::size_t nodes = kernels::grid_node_count(s->cache->grid());
    EXPECT_EQ(s->cache->resolution(), s->res);
    for (std::size_t node = 0; node < nodes; ++node) {
      VectorX x(s->d);
      std::size_t rest = node;
      for (int i = s->d - 1; i >= 0; --i) {
        const auto j = static_cast<double>(rest % static_cast<std::size_t>(s->res));
        rest /= static_cast<std::size_t>(s->res);
        x[i] = s->bounds.lower[i] + (s->bounds.upper[i] - s->bounds.lower[i]) / (s->res - 1) * j;
      }
      const VectorX delta = random_vector(rng, s->d, -1, 1);
      double exact = eigen_quadratic(*s->base, x, delta);
      if (s->carm) exact *= s->carm->scale(x.data());
      EXPECT_NEAR(s->cache->quadratic_form(x.data(), delta.data()), exact, 1e-11 * (1 + std::abs(exact)))
          << s->description << " node " << node;
    }
  }
}

TEST(MetricCache, ExactEverywhereForConstantMetrics) {
  RandomStream rng(5, StreamId::kTesting);
  for (int trial = 0; trial < 40; ++trial) {
    const int d = 1 + static_cast<int>(rng.below(4));
    const Bounds b = random_bounds(rng, d);
    const MatrixX g = trial % 2 ? random_spd(rng, d) : random_diagonal(rng, d);
    const ConstantMetric metric(g);
    const RadialConformalMetric flat(g, VectorX::Zero(d), 0.0);
    MetricCache cache, flat_cache;
    const int res = 2 + static_cast<int>(rng.below(5));
    cache.build(metric, nullptr, b, res);
    flat_cache.build(flat, nullptr, b, res);
    for (int p = 0; p < 200; ++p) {
      // Points inside and (clamped) outside the bounds.
      const VectorX x = random_vector(rng, d, -4, 4), delta = random_vector(rng, d, -2, 2);
      const double exact = delta.dot(g * delta);
      EXPECT_NEAR(cache.quadratic_form(x.data(), delta.data()), exact, 1e-12 * (1 + exact));
      EXPECT_NEAR(flat_cache.quadratic_form(x.data(), delta.data()), exact, 1e-12 * (1 + exact));
    }
  }
}

TEST(MetricCache, DeflationIsOneForConstantMetricsWithoutCarm) {
  RandomStream rng(6, StreamId::kTesting);
  for (int trial = 0; trial < 40; ++trial) {
    const int d = 1 + static_cast<int>(rng.below(4));
    const Bounds b = random_bounds(rng, d);
    const ConstantMetric metric(trial % 2 ? random_spd(rng, d) : random_diagonal(rng, d));
    MetricCache cache;
    cache.build(metric, nullptr, b, 2 + static_cast<int>(rng.below(6)));
    EXPECT_TRUE(cache.conformal());
    for (int p = 0; p < 100; ++p) {
      VectorX u(d), v(d);
      for (int i = 0; i < d; ++i) {
        u[i] = rng.uniform(b.lower[i], b.upper[i]);
        v[i] = rng.uniform(b.lower[i], b.upper[i]);
      }
      EXPECT_EQ(cache.deflation(u.data(), v.data()), 1.0);
      EXPECT_EQ(cache.deflation(u.data(), u.data()), 1.0);
    }
  }
}

TEST(MetricCache, DeflationAtLeastOneAndGreaterForVaryingMetrics) {
  RandomStream rng(7, StreamId::kTesting);
  int above_one = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const CarmMode mode = static_cast<CarmMode>(trial % 3);
    const auto s = random_scenario(rng, mode, kind_for(trial / 3));
    for (int p = 0; p < 100; ++p) {
      VectorX u, v;
      random_edge(rng, *s, u, v);
      const double eta = s->cache->deflation(u.data(), v.data());
      EXPECT_GE(eta, 1.0) << s->description;
      EXPECT_TRUE(std::isfinite(eta)) << s->description;
      above_one += eta > 1.0;
    }
  }
  EXPECT_GT(above_one, 1000);
}

// The pointwise statement behind the cascade's safety (Sec. IV-C): for every pair of points x_t,
// x_r on the edge, eta^{-1} sqrt(D^T G~(x_t) D) <= sqrt(D^T G_L3(x_r) D), where G~ is the cached
// (interpolated) metric and G_L3 the metric L3 integrates (base times l3_scale). Every L1/L2
// estimate is a convex combination of the left side and every GL-n cost one of the right side.
TEST(MetricCache, DeflatedCachedIntegrandNeverExceedsExactIntegrandAlongTheEdge) {
  RandomStream rng(8, StreamId::kTesting);
  for (int trial = 0; trial < 90; ++trial) {
    const CarmMode mode = static_cast<CarmMode>(trial % 3);
    const auto s = random_scenario(rng, mode, kind_for(trial / 3));
    for (int p = 0; p < 40; ++p) {
      VectorX u, v;
      random_edge(rng, *s, u, v);
      const VectorX delta = v - u;
      const double eta = s->cache->deflation(u.data(), v.data());
      double cached_max = 0.0, exact_min = kInf;
      for (int k = 0; k <= 32; ++k) {
        const double t = k / 32.0;
        const VectorX x = u + t * delta;
        cached_max = std::max(cached_max, std::sqrt(std::max(s->cache->quadratic_form(x.data(), delta.data()), 0.0)));
        double q = s->base->quadratic_form(x.data(), delta.data());
        if (s->carm) q *= s->carm->l3_scale(x.data());
        exact_min = std::min(exact_min, std::sqrt(q));
      }
      EXPECT_LE(cached_max / eta, exact_min * (1 + 1e-12) + 1e-300) << s->description;
    }
  }
}

TEST(MetricCache, FactoredStorageIsTheFullGridInterpolant) {
  // A diagonal field with entry i depending on coordinates 0..i is stored factored, in fewer
  // values, and interpolates exactly like the full res^d grid (without CARM).
  RandomStream rng(12, StreamId::kTesting);
  for (int trial = 0; trial < 20; ++trial) {
    const int d = 2 + static_cast<int>(rng.below(3));
    const Bounds b = random_bounds(rng, d);
    VectorX g(d), beta(d);
    for (int i = 0; i < d; ++i) {
      g[i] = rng.uniform(0.2, 5.0);
      beta[i] = rng.uniform(0.0, 5.0);
    }
    const VectorX c = random_vector(rng, d, -2.0, 2.0);
    const TriangularSupportMetric factored_field(g, beta, c, false), full_field(g, beta, c, true);
    const int res = 3 + static_cast<int>(rng.below(5));
    MetricCache factored, full;
    factored.build(factored_field, nullptr, b, res);
    full.build(full_field, nullptr, b, res);
    EXPECT_TRUE(factored.factored());
    EXPECT_FALSE(full.factored());
    EXPECT_LT(factored.stored_values(), full.stored_values());
    for (int p = 0; p < 300; ++p) {
      const VectorX x = random_vector(rng, d, -2.5, 2.5), delta = random_vector(rng, d, -1.0, 1.0);
      const double q = full.quadratic_form(x.data(), delta.data());
      EXPECT_NEAR(factored.quadratic_form(x.data(), delta.data()), q, 1e-12 * (1 + q));
      VectorX u(d), v(d);
      for (int i = 0; i < d; ++i) {
        u[i] = rng.uniform(b.lower[i], b.upper[i]);
        v[i] = rng.uniform(b.lower[i], b.upper[i]);
      }
      EXPECT_EQ(factored.deflation(u.data(), v.data()), full.deflation(u.data(), v.data()));
    }
  }
}

// The estimate the run's memory check refuses settings by (core/planners/memory_budget.hpp) is
// what build() allocates: exactly for full, factored and directional caches, and at most the
// directional layout's 2d values per cell for a diagonal field whose deflation falls back to two.
TEST(MetricCache, EstimatedBytesAreWhatBuildAllocates) {
  RandomStream rng(21, StreamId::kTesting);
  for (int trial = 0; trial < 12; ++trial) {
    const auto s = random_scenario(rng, CarmMode::kNone, kind_for(trial));
    const double estimate = MetricCache::estimated_bytes(*s->base, s->res);
    const double allocated = static_cast<double>(s->cache->allocated_values() * sizeof(double));
    const bool exact = !s->base->is_diagonal() || s->base->conformal_base() != nullptr || s->cache->directional();
    if (exact) {
      EXPECT_EQ(estimate, allocated) << s->description;
    } else {
      EXPECT_GE(estimate, allocated) << s->description;
    }
  }
  const VectorX g = VectorX::Constant(3, 2.0), beta = VectorX::Constant(3, 1.0), c = VectorX::Zero(3);
  const TriangularSupportMetric factored_field(g, beta, c, false);
  const Bounds b{VectorX::Constant(3, -1.0), VectorX::Constant(3, 1.0)};
  MetricCache factored;
  factored.build(factored_field, nullptr, b, 7);
  ASSERT_TRUE(factored.factored());
  EXPECT_GE(MetricCache::estimated_bytes(factored_field, 7),
            static_cast<double>(factored.allocated_values() * sizeof(double)));
  // No overflow where res^d exceeds every integer type: 32^14 nodes.
  const ConstantMetric big = ConstantMetric::identity(14);
  EXPECT_GT(MetricCache::estimated_bytes(big, 32), 1e21);
}

// A build whose stop condition fires (the run's time limit, RunContext::build_metric_cache) gives
// up and leaves the complete res = 2 cache, which for a constant metric is still exact.
TEST(MetricCache, StoppedBuildLeavesTheCoarsestCompleteCache) {
  const ConstantMetric metric = ConstantMetric::identity(3);
  const Bounds b{VectorX::Zero(3), VectorX::Ones(3)};
  MetricCache cache;
  int asked = 0;
  const StopCondition stop = [&asked] { return ++asked >= 1; };
  EXPECT_FALSE(cache.build(metric, nullptr, b, 20, CascadeDeflation::kDirectional, &stop));
  EXPECT_EQ(asked, 1);
  EXPECT_EQ(cache.resolution(), 2);
  const double x[3] = {0.3, 0.6, 0.9}, delta[3] = {1.0, -2.0, 0.5};
  EXPECT_NEAR(cache.quadratic_form(x, delta), 5.25, 1e-12);
  const double v[3] = {0.9, 0.1, 0.2};
  EXPECT_EQ(cache.deflation(x, v), 1.0);
  const StopCondition never = [] { return false; };
  EXPECT_TRUE(cache.build(metric, nullptr, b, 20, CascadeDeflation::kDirectional, &never));
  EXPECT_EQ(cache.resolution(), 20);
}

// BUG (latent, core/evaluation/metric_cache.hpp): MetricCache is implicitly copyable, but its grid_ holds raw
// pointers into its own lower_/upper_ vectors, so a copy keeps reading the original's storage
// (and dangles once the original is destroyed). The same holds for CollisionAdaptiveMetric's
// grid_. Nothing copies either today; the copy constructor should be deleted or fixed.
TEST(MetricCache, CopyDoesNotAliasTheOriginalsBounds) {
  const ConstantMetric metric = ConstantMetric::identity(2);
  const Bounds a{VectorX::Zero(2), VectorX::Ones(2)};
  MetricCache original;
  original.build(metric, nullptr, a, 3);
  const MetricCache copy = original;
  const Bounds b{VectorX::Constant(2, 5.0), VectorX::Constant(2, 7.0)};
  original.build(metric, nullptr, b, 3);  // same sizes: the vectors keep their buffers
  EXPECT_EQ(copy.grid().lower[0], 0.0) << "the copy's grid reads the original's bounds";
  EXPECT_EQ(copy.grid().upper[1], 1.0);
}

// An edge so short that the squares of its components underflow gets the bound of any short edge
// from the same point, not the zero-length edge's 1 (which would switch the deflation off).
TEST(CascadeDeflation, DirectionalBoundDoesNotUnderflowOnTinyEdges) {
  const int d = 3;
  const TriangularSupportMetric metric(Eigen::Vector3d(1.0, 4.0, 0.5), Eigen::Vector3d(2.0, 1.0, 3.0),
                                       Eigen::Vector3d(0.3, -0.2, 0.5), false);
  MetricCache cache;
  cache.build(metric, nullptr, Bounds{VectorX::Constant(d, -1.0), VectorX::Constant(d, 1.0)}, 3);
  ASSERT_TRUE(cache.directional());
  const VectorX u = VectorX::Zero(d), direction = Eigen::Vector3d(1.0, -0.5, 0.25);
  const VectorX tiny = 1e-170 * direction, short_edge = 1e-9 * direction;
  const double at_tiny = cache.deflation(u.data(), tiny.data());
  const double at_short = cache.deflation(u.data(), short_edge.data());
  EXPECT_GT(at_short, 1.0);
  EXPECT_NEAR(at_tiny, at_short, 1e-6 * at_short);
  EXPECT_EQ(cache.deflation(u.data(), u.data()), 1.0);  // zero length: every estimate is 0
}

// The directional deflation is never looser than the eigenvalue ratio on the same cells (its
// bounds along Delta lie within [lambda_min, lambda_max]), and tighter where the entries differ
// in scale, which is what lets L1/L2 reject edges of an anisotropic field.
TEST(CascadeDeflation, DirectionalIsAtMostTheEigenvalueRatioAndTighterForAnisotropicEntries) {
  RandomStream rng(1030, StreamId::kTesting);
  int tighter = 0, edges = 0;
  for (int sc = 0; sc < 30; ++sc) {
    RandomStream twin = rng;  // the same scenario twice, one per deflation
    const auto directional = random_scenario(rng, CarmMode::kNone, MetricKind::kFactored);
    const auto eigenvalues =
        random_scenario(twin, CarmMode::kNone, MetricKind::kFactored, CascadeDeflation::kEigenvalues);
    ASSERT_TRUE(directional->cache->directional());
    ASSERT_FALSE(eigenvalues->cache->directional());
    for (int e = 0; e < 40; ++e) {
      VectorX u, v;
      random_edge(rng, *directional, u, v);
      const double a = directional->cache->deflation(u.data(), v.data());
      const double b = eigenvalues->cache->deflation(u.data(), v.data());
      EXPECT_GE(a, 1.0);
      EXPECT_LE(a, b * (1 + 1e-12)) << directional->description;
      tighter += a < 0.9 * b;
      ++edges;
    }
  }
  EXPECT_GT(tighter, edges / 2);
}
// The node layout is MetricCache's: its interpolated form for a full diagonal grid (a radial
// conformal field on a diagonal base is not factored) equals the kernel's on values sampled
// the way MetricCache::build samples them.
TEST(SimdQuadrature, DiagonalGridLayoutIsMetricCaches) {
  for_each_target([&] {
    const int d = 3, res = 9;
    RadialConformalMetric metric(Eigen::Vector3d(1, 3, 6).asDiagonal(), Eigen::Vector3d(0.5, 0.4, 0.6), 2.0);
    Bounds bounds{Eigen::Vector3d(-1.0, 0.0, 0.5), Eigen::Vector3d(1.0, 2.0, 1.5)};
    MetricCache cache;
    cache.build(metric, nullptr, bounds, res);
    ASSERT_FALSE(cache.factored());
    const kernels::RegularGrid grid = cache.grid();
    std::vector<double> values(kernels::grid_node_count(grid) * rows(d));
    int index[3] = {0, 0, 0};
    for (std::size_t node = 0; node < kernels::grid_node_count(grid); ++node) {
      double x[3], g[9];
      for (int a = 0; a < d; ++a) x[a] = grid.lower[a] + (grid.upper[a] - grid.lower[a]) / (res - 1) * index[a];
      metric.evaluate(x, g);
      for (int a = 0; a < d; ++a) values[node * rows(d) + rows(a)] = g[a * d + a];
      for (int a = d - 1; a >= 0; --a) {
        if (++index[a] < res) break;
        index[a] = 0;
      }
    }
    const std::size_t n = 101;
    const auto points = uniform_values(n * rows(d), 90, -1.0, 2.0);
    const auto delta = uniform_values(n * rows(d), 91, -0.5, 0.5);
    std::vector<double> q(n);
    kernels::simd::diagonal_grid_quadratic_forms(grid, values.data(), points.data(), delta.data(), n, n, q.data());
    for (std::size_t i = 0; i < n; ++i) {
      double x[3], dl[3];
      for (int a = 0; a < d; ++a) {
        x[a] = points[rows(a) * n + i];
        dl[a] = delta[rows(a) * n + i];
      }
      ASSERT_EQ(q[i], cache.quadratic_form(x, dl)) << i;
    }
  });
}

}  // namespace
}  // namespace ritstar

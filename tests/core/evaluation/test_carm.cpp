// Unit tests of the Collision-Adaptive Riemannian Metric (core/evaluation/carm.hpp): the range of the scale
// s = 1 + alpha f, grid-node consistency, the returned sup-norm change, the freeze rule of
// Corollary 1 and the per-cell bounds the cascade relies on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "core/evaluation/carm.hpp"
#include "core/model/parallel.hpp"
#include "core/model/rng.hpp"
#include "kernels/interpolation.hpp"

namespace ritstar {
namespace {

struct Grid {
  std::vector<double> lower, upper;
  kernels::RegularGrid grid;
  Grid(std::vector<double> lo, std::vector<double> hi, int res) : lower(std::move(lo)), upper(std::move(hi)) {
    grid = kernels::RegularGrid{static_cast<int>(lower.size()), res, lower.data(), upper.data()};
  }
  Grid(const Grid&) = delete;
  Grid& operator=(const Grid&) = delete;
  int dim() const { return grid.dim; }
  std::size_t nodes() const { return kernels::grid_node_count(grid); }
  std::size_t cells() const { return kernels::grid_cell_count(grid); }
  double h(int i) const { return (upper[static_cast<std::size_t>(i)] - lower[static_cast<std::size_t>(i)]) / (grid.res - 1); }
  std::vector<double> node(std::size_t index) const {
    std::vector<double> x(lower.size());
    for (int i = dim() - 1; i >= 0; --i) {
      const auto j = static_cast<double>(index % static_cast<std::size_t>(grid.res));
      index /= static_cast<std::size_t>(grid.res);
      x[static_cast<std::size_t>(i)] = lower[static_cast<std::size_t>(i)] + h(i) * j;
    }
    return x;
  }
  void cell_box(std::size_t index, std::vector<double>& lo, std::vector<double>& hi) const {
    lo.resize(lower.size());
    hi.resize(lower.size());
    for (int i = dim() - 1; i >= 0; --i) {
      const auto j = static_cast<double>(index % static_cast<std::size_t>(grid.res - 1));
      index /= static_cast<std::size_t>(grid.res - 1);
      lo[static_cast<std::size_t>(i)] = lower[static_cast<std::size_t>(i)] + h(i) * j;
      hi[static_cast<std::size_t>(i)] = lower[static_cast<std::size_t>(i)] + h(i) * (j + 1);
    }
  }
};

std::unique_ptr<Grid> make_grid(int d, int res) {
  std::vector<double> lo, hi;
  for (int i = 0; i < d; ++i) {
    lo.push_back(-1.0 + 0.25 * i);
    hi.push_back(1.0 + 0.5 * i);
  }
  return std::make_unique<Grid>(lo, hi, res);
}

std::vector<double> random_point(RandomStream& rng, const Grid& g, double margin) {
  std::vector<double> x(g.lower.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double span = g.upper[i] - g.lower[i];
    x[i] = rng.uniform(g.lower[i] - margin * span, g.upper[i] + margin * span);
  }
  return x;
}

// The density of eq. (13) by a direct loop over the points.
double density_by_hand(const std::vector<std::vector<double>>& points, const std::vector<double>& x, double sigma) {
  double sum = 0.0;
  for (const auto& c : points) {
    double r2 = 0.0;
    for (std::size_t k = 0; k < x.size(); ++k) r2 += (x[k] - c[k]) * (x[k] - c[k]);
    sum += std::exp(-r2 / (2.0 * sigma * sigma));
  }
  return points.empty() ? 0.0 : sum / static_cast<double>(points.size());
}

CarmSettings settings_with(double sigma, double alpha, bool exact, double freeze = 0.0) {
  CarmSettings s;
  s.sigma = sigma;
  s.alpha = alpha;
  s.scale = exact ? CarmScaleMode::kExact : CarmScaleMode::kInterpolated;
  s.freeze_tolerance = freeze;
  return s;
}

TEST(Carm, InactiveBeforeAnyUpdate) {
  CollisionAdaptiveMetric carm(2, settings_with(0.2, 10.0, false));
  EXPECT_FALSE(carm.active());
  EXPECT_FALSE(carm.frozen());
  EXPECT_EQ(carm.updates(), 0);
  const double x[2] = {0.3, -0.2};
  EXPECT_EQ(carm.scale(x), 1.0);
  EXPECT_EQ(carm.interpolated_scale(x), 1.0);
  EXPECT_EQ(carm.density(x), 0.0);
  carm.record_collision(x);
  EXPECT_EQ(carm.recorded(), 1u);
  EXPECT_EQ(carm.scale(x), 1.0);  // recording alone changes nothing until update()
}

class CarmRange : public ::testing::TestWithParam<std::tuple<int, bool>> {};

TEST_P(CarmRange, ScaleBetweenOneAndOnePlusAlphaAndDensityMatchesEquation13) {
  const int d = std::get<0>(GetParam());
  const bool exact = std::get<1>(GetParam());
  RandomStream rng(100 + static_cast<std::uint64_t>(d) * 2 + exact, StreamId::kTesting);
  const auto g = make_grid(d, d == 2 ? 11 : 6);
  for (int trial = 0; trial < 6; ++trial) {
    const double sigma = rng.uniform(0.05, 0.6), alpha = rng.uniform(0.5, 40.0);
    CollisionAdaptiveMetric carm(d, settings_with(sigma, alpha, exact));
    std::vector<std::vector<double>> points;
    const int n = 1 + static_cast<int>(rng.below(40));
    for (int p = 0; p < n; ++p) {
      points.push_back(random_point(rng, *g, 0.2));
      carm.record_collision(points.back().data());
    }
    carm.update(g->grid);
    EXPECT_TRUE(carm.active());
    EXPECT_EQ(carm.centres(), static_cast<std::size_t>(n));
    double max_scale = 1.0;
    for (int p = 0; p < 2000; ++p) {
      // Inside the grid, outside it, and at the collision points themselves.
      const auto x = p < n ? points[static_cast<std::size_t>(p)] : random_point(rng, *g, 0.3);
      const double s = carm.scale(x.data());
      const double si = carm.interpolated_scale(x.data());
      EXPECT_GE(s, 1.0);
      EXPECT_LE(s, 1.0 + alpha);
      // The interpolated scale is a convex combination of node values in [1, 1 + alpha]; the
      // multilinear weights sum to 1 only up to round-off, so allow a few ulps (it returns
      // 1 - 2^-53 far from every collision point).
      EXPECT_GE(si, 1.0 - 4e-16);
      EXPECT_LE(si, (1.0 + alpha) * (1 + 4e-16));
      EXPECT_GE(carm.l3_scale(x.data()), 1.0 - 4e-16);
      max_scale = std::max(max_scale, s);
      // G_CARM = s G >= G in the Loewner order: s >= 1 is the whole condition for a scalar.
      const double f = density_by_hand(points, x, sigma);
      EXPECT_NEAR(carm.density(x.data()), f, 1e-13);
      EXPECT_NEAR(s, 1.0 + alpha * f, 1e-12 * (1 + alpha));
      EXPECT_EQ(carm.l3_scale(x.data()), exact ? s : si);
    }
    // At a collision point the density is at least 1/N: the scale really is inflated.
    EXPECT_GE(max_scale, 1.0 + alpha / n * (1 - 1e-12));
  }
}

INSTANTIATE_TEST_SUITE_P(DimsAndModes, CarmRange, ::testing::Combine(::testing::Values(2, 3), ::testing::Bool()));

TEST(Carm, InterpolatedScaleEqualsScaleAtGridNodes) {
  RandomStream rng(7, StreamId::kTesting);
  for (int d : {1, 2, 3, 4}) {
    const auto g = make_grid(d, d <= 2 ? 9 : 5);
    CollisionAdaptiveMetric carm(d, settings_with(0.3, 12.0, false));
    for (int p = 0; p < 17; ++p) carm.record_collision(random_point(rng, *g, 0.1).data());
    carm.update(g->grid);
    ASSERT_EQ(carm.node_scale().size(), g->nodes());
    for (std::size_t j = 0; j < g->nodes(); ++j) {
      const auto x = g->node(j);
      EXPECT_NEAR(carm.interpolated_scale(x.data()), carm.scale(x.data()), 1e-12) << "d=" << d << " node " << j;
      EXPECT_NEAR(carm.node_scale()[j], carm.scale(x.data()), 1e-12) << "d=" << d << " node " << j;
    }
    // Between nodes the interpolation is multilinear: at a cell centre it is the corners' mean.
    if (d == 2) {
      const double x[2] = {g->lower[0] + 0.5 * g->h(0), g->lower[1] + 0.5 * g->h(1)};
      const double mean = 0.25 * (carm.node_scale()[0] + carm.node_scale()[1] + carm.node_scale()[9] + carm.node_scale()[10]);
      EXPECT_NEAR(carm.interpolated_scale(x), mean, 1e-13);
    }
  }
}

TEST(Carm, ReturnedChangeIsSupNormOfDensityDifferenceAtNodes) {
  // Interpolated mode: the sup is over the grid nodes, where s is represented.
  RandomStream rng(8, StreamId::kTesting);
  for (int d : {2, 3}) {
    const auto g = make_grid(d, d == 2 ? 10 : 6);
    const double sigma = 0.25;
    CollisionAdaptiveMetric carm(d, settings_with(sigma, 7.5, false));
    std::vector<std::vector<double>> points;
    std::vector<double> previous(g->nodes(), 0.0);
    for (int update = 0; update < 4; ++update) {
      const int fresh = 1 + static_cast<int>(rng.below(20));
      for (int p = 0; p < fresh; ++p) {
        points.push_back(random_point(rng, *g, 0.1));
        carm.record_collision(points.back().data());
      }
      std::vector<double> current(g->nodes());
      double expected = 0.0;
      for (std::size_t j = 0; j < g->nodes(); ++j) {
        current[j] = density_by_hand(points, g->node(j), sigma);
        expected = std::max(expected, std::abs(current[j] - previous[j]));
      }
      const double change = carm.update(g->grid);
      EXPECT_NEAR(change, expected, 1e-12) << "d=" << d << " update " << update;
      EXPECT_GT(change, 0.0);
      EXPECT_FALSE(carm.frozen());  // freeze_tolerance 0 never freezes
      EXPECT_EQ(carm.updates(), update + 1);
      EXPECT_EQ(carm.centres(), points.size());
      previous = current;
    }
  }
}

TEST(Carm, ExactModeChangeIsSupNormOverTheCollisionPoints) {
  // Exact mode: the sup is over the centres recorded so far (f_{t-1} = 0 before the first update).
  RandomStream rng(9, StreamId::kTesting);
  for (int d : {2, 3, 6}) {
    const auto g = make_grid(d, d == 6 ? 3 : 6);
    const double sigma = 0.3;
    CollisionAdaptiveMetric carm(d, settings_with(sigma, 4.0, true));
    std::vector<std::vector<double>> points, before;
    for (int update = 0; update < 4; ++update) {
      before = points;
      const int fresh = 1 + static_cast<int>(rng.below(25));
      for (int p = 0; p < fresh; ++p) {
        points.push_back(random_point(rng, *g, 0.1));
        carm.record_collision(points.back().data());
      }
      double expected = 0.0;
      for (const auto& c : points)
        expected = std::max(expected, std::abs(density_by_hand(points, c, sigma) - density_by_hand(before, c, sigma)));
      const double change = carm.update(g->grid);
      EXPECT_NEAR(change, expected, 1e-12) << "d=" << d << " update " << update;
      EXPECT_TRUE(carm.exact());
      EXPECT_TRUE(carm.node_scale().empty());  // no res^d node field in exact mode
    }
  }
}

// The exact mode's sums over the centres split into fixed chunks over a pool of workers
// (CollisionAdaptiveMetric::update with ParallelWorkers): the same change, the same cell bounds
// and the same scales as on one thread, bit for bit. More than one chunk of 64 centres, and a
// remainder. The ThreadSanitizer pass runs this (scripts/ci/tsan.sh).
TEST(Carm, ExactSumsAreTheSameOnTwoWorkers) {
  RandomStream rng(21, StreamId::kTesting);
  const auto g = make_grid(3, 6);
  CollisionAdaptiveMetric one(3, settings_with(0.3, 4.0, true));
  CollisionAdaptiveMetric two(3, settings_with(0.3, 4.0, true));
  ParallelWorkers workers(2);
  for (int update = 0; update < 3; ++update) {
    for (int p = 0; p < 70; ++p) {
      const std::vector<double> x = random_point(rng, *g, 0.1);
      one.record_collision(x.data());
      two.record_collision(x.data());
    }
    EXPECT_EQ(one.update(g->grid), two.update(g->grid, &workers)) << "update " << update;
    EXPECT_EQ(one.cell_scale_lower(), two.cell_scale_lower());
    EXPECT_EQ(one.cell_scale_upper(), two.cell_scale_upper());
    for (int q = 0; q < 20; ++q) {
      const std::vector<double> x = random_point(rng, *g, 0.0);
      EXPECT_EQ(one.scale(x.data()), two.scale(x.data()));
    }
  }
}

TEST(Carm, AutomaticModeIsExactWhereTheGridDoesNotResolveSigma) {
  // make_grid(2, 11) has node spacing 0.2 and 0.25: sigma 0.3 is resolved, sigma 0.1 is not.
  const auto g = make_grid(2, 11);
  const double x[2] = {0.1, 0.2};
  CarmSettings resolved = settings_with(0.3, 5.0, false);
  resolved.scale = CarmScaleMode::kAutomatic;
  CarmSettings coarse = resolved;
  coarse.sigma = 0.1;
  CollisionAdaptiveMetric fine_carm(2, resolved), coarse_carm(2, coarse);
  fine_carm.record_collision(x);
  coarse_carm.record_collision(x);
  fine_carm.update(g->grid);
  coarse_carm.update(g->grid);
  EXPECT_FALSE(fine_carm.exact());
  EXPECT_TRUE(coarse_carm.exact());
  // Between nodes, far from every node, the coarse grid's interpolant would nearly vanish; the
  // exact scale is what L3 reads.
  EXPECT_DOUBLE_EQ(coarse_carm.l3_scale(x), 1.0 + 5.0);
  EXPECT_LT(fine_carm.l3_scale(x), 1.0 + 5.0);
}

TEST(Carm, FourteenDimensionalUpdateKeepsCellBoundsValidWithoutANodeGrid) {
  // The 14-D benchmark's cache grid (res = 3): 3^14 nodes would be 38 MB per field and 2^14
  // corners per lookup; in exact mode only the 2^14 cell bounds are kept.
  const int d = 14;
  const auto g = make_grid(d, 3);
  RandomStream rng(10, StreamId::kTesting);
  CarmSettings settings = settings_with(0.1, 10.0, false);
  settings.scale = CarmScaleMode::kAutomatic;
  CollisionAdaptiveMetric carm(d, settings);
  std::vector<std::vector<double>> points;
  for (int p = 0; p < 300; ++p) {
    points.push_back(random_point(rng, *g, 0.0));
    carm.record_collision(points.back().data());
  }
  carm.update(g->grid);
  ASSERT_TRUE(carm.exact());
  EXPECT_TRUE(carm.node_scale().empty());
  ASSERT_EQ(carm.cell_scale_lower().size(), g->cells());
  std::vector<int> cell(d);
  std::vector<double> local(d);
  for (int p = 0; p < 300; ++p) {
    // Random points and points next to collision points, where s is far from 1.
    std::vector<double> x = random_point(rng, *g, 0.0);
    if (p % 2 == 0) {
      x = points[static_cast<std::size_t>(p)];
      for (double& v : x) v += 0.05 * (rng.uniform01() - 0.5);
    }
    for (int k = 0; k < d; ++k) x[k] = std::clamp(x[k], g->lower[k], g->upper[k]);
    kernels::grid_locate(g->grid, x.data(), cell.data(), local.data());
    const std::size_t c = kernels::grid_cell_index(g->grid, cell.data());
    const double s = carm.l3_scale(x.data());
    EXPECT_NEAR(s, 1.0 + 10.0 * density_by_hand(points, x, 0.1), 1e-12);
    EXPECT_LE(carm.cell_scale_lower()[c], s * (1 + 1e-12));
    EXPECT_GE(carm.cell_scale_upper()[c] * (1 + 1e-12), s);
  }
}

TEST(Carm, L3ScalesOfAnEdgeEqualTheScaleAtEachNodeBitForBit) {
  // l3_scales sums over the collision points near the edge's line only (kernels/kde.hpp); the
  // values must be scale()'s, the truncated sum over every point, bit for bit: the edge evaluator
  // uses the former and a seeded run's costs must not move. Clustered points (as collisions are),
  // 6-D and 14-D, GL-10 nodes and the cascade's (u, mid, v), counts not a multiple of any width.
  for (const int d : {6, 14}) {
    const auto g = make_grid(d, 3);
    RandomStream rng(40 + static_cast<std::uint64_t>(d), StreamId::kTesting);
    CarmSettings settings = settings_with(0.1, 10.0, false);
    settings.scale = CarmScaleMode::kExact;
    CollisionAdaptiveMetric carm(d, settings);
    std::vector<std::vector<double>> anchors;
    for (int a = 0; a < 5; ++a) anchors.push_back(random_point(rng, *g, 0.0));
    for (int p = 0; p < 1237; ++p) {
      std::vector<double> x = anchors[static_cast<std::size_t>(p % 5)];
      for (double& v : x) v += 0.6 * (rng.uniform01() - 0.5);
      carm.record_collision(x.data());
    }
    carm.update(g->grid);
    ASSERT_TRUE(carm.exact());
    int inflated = 0;
    for (int e = 0; e < 200; ++e) {
      std::vector<double> u = anchors[static_cast<std::size_t>(e % 5)], delta(static_cast<std::size_t>(d));
      double length2 = 0.0;
      for (int k = 0; k < d; ++k) {
        u[static_cast<std::size_t>(k)] += 0.4 * (rng.uniform01() - 0.5);
        delta[static_cast<std::size_t>(k)] = rng.uniform(-0.5, 0.5);
        length2 += delta[static_cast<std::size_t>(k)] * delta[static_cast<std::size_t>(k)];
      }
      std::vector<double> mid(static_cast<std::size_t>(d));
      for (int k = 0; k < d; ++k)
        mid[static_cast<std::size_t>(k)] = u[static_cast<std::size_t>(k)] + 0.5 * delta[static_cast<std::size_t>(k)];
      for (const int m : {10, 3}) {
        std::vector<double> points;
        for (int p = 0; p < m; ++p) {
          const double t = m == 3 ? 0.5 * p : (p + 0.5) / m;
          for (int k = 0; k < d; ++k)
            points.push_back(u[static_cast<std::size_t>(k)] + t * delta[static_cast<std::size_t>(k)]);
        }
        std::vector<double> scales(static_cast<std::size_t>(m));
        carm.l3_scales(points.data(), m, mid.data(), 0.5 * std::sqrt(length2), scales.data());
        for (int p = 0; p < m; ++p) {
          EXPECT_EQ(scales[static_cast<std::size_t>(p)], carm.scale(points.data() + static_cast<std::size_t>(p * d)))
              << "d=" << d << " edge " << e << " node " << p;
          inflated += scales[static_cast<std::size_t>(p)] > 1.0 + 1e-6;
        }
      }
    }
    // The edges run through the clusters: most nodes see collision points.
    EXPECT_GT(inflated, 300) << "d=" << d;
  }
}

TEST(Carm, FreezesWhenTheChangeIsBelowTolerance) {
  RandomStream rng(9, StreamId::kTesting);
  const auto g = make_grid(2, 9);
  const double sigma = 0.3;
  CollisionAdaptiveMetric carm(2, settings_with(sigma, 10.0, false, 1e-3));
  std::vector<std::vector<double>> points;
  for (int p = 0; p < 12; ++p) {
    points.push_back(random_point(rng, *g, 0.0));
    carm.record_collision(points.back().data());
  }
  const double first = carm.update(g->grid);
  EXPECT_GT(first, 1e-3);
  EXPECT_FALSE(carm.frozen());
  // The same points once more: the normalised density is unchanged, so the change is ~0.
  for (const auto& p : points) carm.record_collision(p.data());
  const double second = carm.update(g->grid);
  EXPECT_LT(second, 1e-12);
  EXPECT_TRUE(carm.frozen());
  EXPECT_EQ(carm.updates(), 2);
  const std::vector<double> nodes = carm.node_scale();
  const std::vector<double> lower = carm.cell_scale_lower(), upper = carm.cell_scale_upper();
  const auto probe = random_point(rng, *g, 0.0);
  const double s = carm.scale(probe.data()), si = carm.interpolated_scale(probe.data());
  // Frozen: far-away new collisions change nothing at all.
  for (int p = 0; p < 30; ++p) {
    const double x[2] = {0.9 + 0.001 * p, 1.4};
    carm.record_collision(x);
  }
  EXPECT_EQ(carm.update(g->grid), 0.0);
  EXPECT_TRUE(carm.frozen());
  EXPECT_EQ(carm.updates(), 2);
  EXPECT_EQ(carm.centres(), 24u);
  EXPECT_EQ(carm.node_scale(), nodes);
  EXPECT_EQ(carm.cell_scale_lower(), lower);
  EXPECT_EQ(carm.cell_scale_upper(), upper);
  EXPECT_EQ(carm.scale(probe.data()), s);
  EXPECT_EQ(carm.interpolated_scale(probe.data()), si);
}

TEST(Carm, LargeToleranceFreezesAfterFirstUpdateAndSmallChangeIsNotFrozen) {
  RandomStream rng(10, StreamId::kTesting);
  const auto g = make_grid(3, 5);
  CollisionAdaptiveMetric big(3, settings_with(0.2, 5.0, true, 10.0));  // density <= 1 < 10
  const auto x = random_point(rng, *g, 0.0);
  big.record_collision(x.data());
  EXPECT_LT(big.update(g->grid), 10.0);
  EXPECT_TRUE(big.frozen());
  const double before = big.scale(x.data());
  const auto y = random_point(rng, *g, 0.0);
  big.record_collision(y.data());
  EXPECT_EQ(big.update(g->grid), 0.0);
  EXPECT_EQ(big.scale(x.data()), before);
  EXPECT_EQ(big.updates(), 1);

  // A change just above the tolerance does not freeze.
  CollisionAdaptiveMetric small(3, settings_with(0.2, 5.0, false, 1e-6));
  small.record_collision(x.data());
  small.update(g->grid);
  small.record_collision(y.data());
  const double change = small.update(g->grid);
  EXPECT_GT(change, 1e-6);
  EXPECT_FALSE(small.frozen());
}

class CarmCellBounds : public ::testing::TestWithParam<std::tuple<int, bool>> {};

TEST_P(CarmCellBounds, CellBoundsBoundTheScaleL3Uses) {
  const int d = std::get<0>(GetParam());
  const bool exact = std::get<1>(GetParam());
  RandomStream rng(200 + static_cast<std::uint64_t>(d) * 2 + exact, StreamId::kTesting);
  const auto g = make_grid(d, d == 2 ? 8 : 5);
  for (int trial = 0; trial < 4; ++trial) {
    // A bandwidth comparable to the cell size: the bounds are tight enough to matter.
    const double sigma = rng.uniform(0.5, 2.0) * g->h(0);
    CollisionAdaptiveMetric carm(d, settings_with(sigma, rng.uniform(1.0, 30.0), exact));
    const int updates = 1 + static_cast<int>(rng.below(3));
    for (int u = 0; u < updates; ++u) {
      const int n = 1 + static_cast<int>(rng.below(33));
      for (int p = 0; p < n; ++p) carm.record_collision(random_point(rng, *g, 0.1).data());
      carm.update(g->grid);
    }
    ASSERT_EQ(carm.cell_scale_lower().size(), g->cells());
    ASSERT_EQ(carm.cell_scale_upper().size(), g->cells());
    std::vector<double> lo, hi, x(static_cast<std::size_t>(d));
    int non_trivial = 0;
    for (std::size_t c = 0; c < g->cells(); ++c) {
      g->cell_box(c, lo, hi);
      const double lower = carm.cell_scale_lower()[c], upper = carm.cell_scale_upper()[c];
      EXPECT_GE(lower, 1.0);
      EXPECT_LE(lower, upper);
      non_trivial += upper > lower * (1 + 1e-6);
      for (int p = 0; p < 40; ++p) {
        for (int k = 0; k < d; ++k) {
          const double u = p < (1 << d) ? static_cast<double>((p >> k) & 1) : rng.uniform01();
          x[static_cast<std::size_t>(k)] = lo[static_cast<std::size_t>(k)] + u * (hi[static_cast<std::size_t>(k)] - lo[static_cast<std::size_t>(k)]);
        }
        const double s = exact ? carm.scale(x.data()) : carm.interpolated_scale(x.data());
        EXPECT_LE(lower, s * (1 + 1e-12)) << "cell " << c;
        EXPECT_GE(upper * (1 + 1e-12), s) << "cell " << c;
        EXPECT_EQ(carm.l3_scale(x.data()), s);
      }
    }
    EXPECT_GT(non_trivial, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(DimsAndModes, CarmCellBounds, ::testing::Combine(::testing::Values(2, 3), ::testing::Bool()));

TEST(Carm, InterpolatedCellBoundsAreTheCornerExtremes) {
  // Interpolated mode: the bounds of a cell are exactly the min and max of its corner values.
  RandomStream rng(11, StreamId::kTesting);
  const auto g = make_grid(2, 6);
  CollisionAdaptiveMetric carm(2, settings_with(0.3, 10.0, false));
  for (int p = 0; p < 9; ++p) carm.record_collision(random_point(rng, *g, 0.0).data());
  carm.update(g->grid);
  const int res = 6;
  for (int i = 0; i < res - 1; ++i)
    for (int j = 0; j < res - 1; ++j) {
      const auto& s = carm.node_scale();
      const double corners[4] = {s[static_cast<std::size_t>(i * res + j)], s[static_cast<std::size_t>(i * res + j + 1)],
                                 s[static_cast<std::size_t>((i + 1) * res + j)], s[static_cast<std::size_t>((i + 1) * res + j + 1)]};
      const std::size_t c = static_cast<std::size_t>(i * (res - 1) + j);
      EXPECT_DOUBLE_EQ(carm.cell_scale_lower()[c], *std::min_element(corners, corners + 4));
      EXPECT_DOUBLE_EQ(carm.cell_scale_upper()[c], *std::max_element(corners, corners + 4));
    }
}

// BUG (core/evaluation/carm.cpp, update): an update with no recorded collision point normalises by
// 1 / N = 1 / 0, so every node scale and cell bound becomes NaN (and, since max(0, NaN) keeps 0,
// the "change" is 0 and the field freezes as NaN), while scale() still returns 1. The planner
// only calls update() with recorded() > 0, but the public contract does not say so.
TEST(Carm, UpdateWithoutCollisionPointsKeepsScaleOne) {
  const auto g = make_grid(2, 5);
  CollisionAdaptiveMetric carm(2, settings_with(0.2, 10.0, false, 1e-3));
  carm.update(g->grid);
  const double x[2] = {0.1, 0.2};
  EXPECT_EQ(carm.scale(x), 1.0);
  EXPECT_EQ(carm.interpolated_scale(x), 1.0);
  for (double s : carm.node_scale()) EXPECT_EQ(s, 1.0);
  for (double s : carm.cell_scale_lower()) EXPECT_EQ(s, 1.0);
  EXPECT_FALSE(carm.frozen());
}

// BUG (core/evaluation/carm.cpp, update): the previous density at a node is reconstructed from the scale as
// (s - 1) / alpha, which is 0 / 0 = NaN when alpha = 0 (allowed: carm.alpha must only be
// non-negative). std::max(change, NaN) then keeps the old value, so the second and later
// updates return 0 instead of ||f_t - f_{t-1}||_inf and the field freezes at once.
TEST(Carm, ChangeIsDensityDifferenceEvenWithZeroAlpha) {
  RandomStream rng(12, StreamId::kTesting);
  const auto g = make_grid(2, 7);
  const double sigma = 0.3;
  CollisionAdaptiveMetric carm(2, settings_with(sigma, 0.0, false, 1e-3));
  std::vector<std::vector<double>> points = {random_point(rng, *g, 0.0)};
  carm.record_collision(points[0].data());
  carm.update(g->grid);
  points.push_back(random_point(rng, *g, 0.0));
  carm.record_collision(points[1].data());
  double expected = 0.0;
  for (std::size_t j = 0; j < g->nodes(); ++j) {
    const auto x = g->node(j);
    const double before = density_by_hand({points[0]}, x, sigma);
    expected = std::max(expected, std::abs(density_by_hand(points, x, sigma) - before));
  }
  ASSERT_GT(expected, 1e-3);
  EXPECT_NEAR(carm.update(g->grid), expected, 1e-12);
  EXPECT_FALSE(carm.frozen());
}

}  // namespace
}  // namespace ritstar

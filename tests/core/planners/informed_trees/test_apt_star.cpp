// APT* (Zhang et al., RA-L 2025): its two modules on their own -- the adaptive batch size, the
// charge schedule, the prolate neighbourhood and the Coulomb force -- the neighbour selection of
// the extension on EIT*'s graph among obstacles, and the planner against its base (EIT*) (its
// registration: experiments/app/test_planners.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "core/model/error.hpp"
#include "core/planners/informed_trees/apt_star.hpp"
#include "core/planners/informed_trees/bidirectional_graph.hpp"
#include "tests/support/box_problems.hpp"
#include "tests/support/planner_registry.hpp"

namespace ritstar {
namespace {

using test_support::make_planner;
using test_support::planner_entry;

TEST(AptBatchSize, FullAtTheFirstSolutionAndDecaysWithTheInformedVolume) {
  // rho = 1: s = 1 / (1 + e^-5), m = 1 + 99 log(1 + 50.5 s) / log(51.5) = 99.85, truncated.
  EXPECT_EQ(apt_batch_size(1.0, 1, 100, 2, 10.0), 99);
  // rho = 0: s = 1 / (1 + e^5) = 0.006693, m = 1 + 99 log(1.33799) / log(51.5) = 8.31.
  EXPECT_EQ(apt_batch_size(0.0, 1, 100, 2, 10.0), 8);
  int previous = 0;
  for (int i = 0; i <= 100; ++i) {
    const int m = apt_batch_size(i / 100.0, 1, 100, 2, 10.0);
    EXPECT_GE(m, previous);
    EXPECT_GE(m, 1);
    EXPECT_LE(m, 100);
    previous = m;
  }
  // Higher dimension, smaller lambda = (m_min + m_max) / d: a deeper decay for a small set.
  EXPECT_LT(apt_batch_size(0.0, 1, 100, 8, 10.0), apt_batch_size(0.0, 1, 100, 2, 10.0));
  EXPECT_EQ(apt_batch_size(std::nan(""), 3, 100, 2, 10.0), 3);
  EXPECT_EQ(apt_batch_size(50.0, 1, 100, 2, 10.0), 100);
}

TEST(AptCharge, TanhDecayFromTheLargestChargeForSmallBatchesToTheSmallestForFullOnes) {
  EXPECT_NEAR(apt_charge(1, 1, 100, 1.9, 0.1, 6.0), 1.9 - 1.8 * 0.5 * (1.0 + std::tanh(-3.0)), 1e-12);
  EXPECT_NEAR(apt_charge(100, 1, 100, 1.9, 0.1, 6.0), 1.9 - 1.8 * 0.5 * (1.0 + std::tanh(3.0)), 1e-12);
  EXPECT_GT(apt_charge(1, 1, 100, 1.9, 0.1, 6.0), 1.89);
  EXPECT_LT(apt_charge(100, 1, 100, 1.9, 0.1, 6.0), 0.11);
  for (int m = 2; m <= 100; ++m) EXPECT_LT(apt_charge(m, 1, 100, 1.9, 0.1, 6.0), apt_charge(m - 1, 1, 100, 1.9, 0.1, 6.0));
}

TEST(AptGeometry, ProlateNeighbourhoodStretchesOnlyAlongItsAxis) {
  const double c[2] = {1.0, 1.0};
  const double axis[2] = {std::sqrt(0.5), std::sqrt(0.5)};
  const double r = 0.2, a = 0.5;
  const auto at = [&](double along, double across) {
    const double x[2] = {c[0] + along * axis[0] - across * axis[1], c[1] + along * axis[1] + across * axis[0]};
    return in_prolate_neighbourhood(c, x, axis, r, a, 2);
  };
  EXPECT_TRUE(at(0.49, 0.0));
  EXPECT_TRUE(at(-0.49, 0.0));
  EXPECT_FALSE(at(0.51, 0.0));
  EXPECT_TRUE(at(0.0, 0.199));
  EXPECT_FALSE(at(0.0, 0.201));
  EXPECT_FALSE(at(0.4, 0.15));  // 0.64 + 0.5625 > 1
  // a = r is the ball.
  const double x[2] = {1.0, 1.0 + 0.19};
  EXPECT_TRUE(in_prolate_neighbourhood(c, x, axis, r, r, 2));
}

TEST(AptGeometry, CoulombForceIsInverseSquareAttractiveOrRepulsive) {
  const double at[3] = {0.0, 0.0, 0.0};
  const double source[3] = {0.0, 2.0, 0.0};
  double f[3] = {0.0, 0.0, 0.0};
  add_coulomb_force(at, source, 1.0, f, 3);
  EXPECT_DOUBLE_EQ(f[1], 0.25);
  EXPECT_EQ(f[0], 0.0);
  add_coulomb_force(at, source, -2.0, f, 3);
  EXPECT_DOUBLE_EQ(f[1], -0.25);
  add_coulomb_force(at, at, 1.0, f, 3);  // coincident: nothing
  EXPECT_DOUBLE_EQ(f[1], -0.25);
}

// A 2-D unit square, identity metric, point robot among axis-aligned boxes.
std::unique_ptr<test_support::BoxProblem> square(double sx, double sy, double gx, double gy,
                                                 const std::vector<test_support::Rect>& boxes) {
  return test_support::make_box_problem(VectorX::Zero(2), VectorX::Ones(2), (VectorX(2) << sx, sy).finished(),
                                        (VectorX(2) << gx, gy).finished(), MatrixX::Identity(2, 2), boxes, 0.0,
                                        "apt test");
}

TEST(AptExtension, BatchSizeFollowsTheInformedVolume) {
  auto scene = square(0.1, 0.5, 0.9, 0.5, {});
  PlannerSettings settings;
  auto extension = make_apt_extension(scene->problem, settings);
  InformedSampler sampler(scene->problem.bounds, scene->problem.start, scene->problem.goal);
  EXPECT_EQ(extension->batch_size(sampler, std::numeric_limits<double>::infinity()), 100);
  EXPECT_EQ(extension->batch_size(sampler, 2.0), 99);  // the first solution: rho = 1
  const int late = extension->batch_size(sampler, 0.8001);
  EXPECT_LT(late, 10);  // the informed set has all but vanished
  EXPECT_GE(late, 1);
}

// The extension on EIT*'s graph among obstacles: every state keeps its r-ball (the prolate
// ellipsoid with semi-axes (r (1 + q), r, ..., r) contains it), some reach beyond it along the
// force, and the graph stays symmetric.
TEST(AptExtension, EllipsoidsContainTheBallAndReachFurther) {
  auto scene = square(0.1, 0.5, 0.9, 0.5, {{0.30, 0.15, 0.40, 0.85}, {0.60, 0.00, 0.70, 0.45}});
  PlannerSettings settings = planner_entry("apt").defaults;
  auto extension = make_apt_extension(scene->problem, settings);
  RggSettings rgg;
  rgg.use_k_nearest = false;
  rgg.rewire_factor = settings.eit.rewire_factor;
  BidirectionalGraph graph(scene->problem, settings, rgg, 9, {}, extension.get());
  graph.add_batch();
  graph.add_batch();
  ASSERT_GT(graph.counters().samples_rejected, 0u);  // invalid samples charge the force
  ASSERT_TRUE(std::isfinite(graph.radius()));
  std::size_t beyond = 0;
  std::vector<std::uint32_t> ball;
  for (std::uint32_t i = 0; i < graph.size(); ++i) {
    const auto& list = graph.neighbours(i);
    graph.index().radius_search(graph.coordinates(i), graph.radius(), ball);
    for (const std::uint32_t j : ball) {
      if (j != i) {
        EXPECT_TRUE(std::binary_search(list.begin(), list.end(), j)) << i << " " << j;
      }
    }
    for (const std::uint32_t j : list) {
      EXPECT_NE(j, i);
      const auto& back = graph.neighbours(j);
      EXPECT_TRUE(std::binary_search(back.begin(), back.end(), i)) << i << " " << j;
      if (std::find(ball.begin(), ball.end(), j) == ball.end()) ++beyond;
    }
  }
  EXPECT_GT(beyond, 0u) << "the ellipsoids reach beyond the ball";

  // Without the elliptical module the neighbourhoods are EIT*'s r-disc exactly.
  settings.apt.elliptical_neighbours = false;
  auto plain = make_apt_extension(scene->problem, settings);
  BidirectionalGraph disc(scene->problem, settings, rgg, 9, {}, plain.get());
  disc.add_batch();
  disc.add_batch();
  for (std::uint32_t i = 0; i < disc.size(); ++i) {
    disc.index().radius_search(disc.coordinates(i), disc.radius(), ball);
    ball.erase(std::remove(ball.begin(), ball.end(), i), ball.end());
    std::sort(ball.begin(), ball.end());
    // The symmetric closure of a symmetric relation is the relation itself.
    EXPECT_EQ(disc.neighbours(i), ball) << i;
  }
}

PlanResult run(const std::string& name, const Problem& problem, std::uint64_t seed, int batches,
               void (*tweak)(PlannerSettings&) = nullptr) {
  const PlannerEntry& spec = planner_entry(name);
  PlannerSettings settings = spec.defaults;
  settings.max_batches = batches;
  if (tweak) tweak(settings);
  return make_planner(spec, settings)->solve(problem, seed);
}

TEST(AptStar, WithBothModulesOffItIsItsBaseBitIdentically) {
  // The hooks are inert without the modules: APT* with neither module is EIT* on the r-disc RGG.
  auto scene = square(0.1, 0.5, 0.9, 0.5, {{0.30, 0.15, 0.40, 0.85}, {0.60, 0.00, 0.70, 0.45}});
  const PlanResult apt = run("apt", scene->problem, 7, 25, [](PlannerSettings& s) {
    s.apt.adaptive_batch_size = false;
    s.apt.elliptical_neighbours = false;
  });
  const PlanResult eit = run("eit", scene->problem, 7, 25, [](PlannerSettings& s) { s.eit.use_k_nearest = false; });
  ASSERT_TRUE(apt.success);
  EXPECT_EQ(apt.final_cost, eit.final_cost);
  EXPECT_EQ(apt.path.waypoints, eit.path.waypoints);
  EXPECT_EQ(apt.counters.edges_considered, eit.counters.edges_considered);
  EXPECT_EQ(apt.counters.collision_checks, eit.counters.collision_checks);
  EXPECT_EQ(apt.counters.samples, eit.counters.samples);
}
TEST(AptStar, AdaptiveBatchesShrinkAfterTheFirstSolution) {
  auto scene = square(0.1, 0.5, 0.9, 0.5, {{0.30, 0.15, 0.40, 0.85}, {0.60, 0.00, 0.70, 0.45}});
  const int batches = 40;
  const PlanResult fixed = run("apt", scene->problem, 3, batches, [](PlannerSettings& s) { s.apt.adaptive_batch_size = false; });
  const PlanResult adaptive = run("apt", scene->problem, 3, batches);
  ASSERT_TRUE(adaptive.success);
  EXPECT_EQ(fixed.counters.samples, static_cast<std::uint64_t>(batches) * 100u);
  EXPECT_LT(adaptive.counters.samples, fixed.counters.samples);
  EXPECT_GE(adaptive.counters.samples, static_cast<std::uint64_t>(batches));  // m_min = 1 per batch at least
  EXPECT_EQ(adaptive.counters.batches, static_cast<std::uint64_t>(batches));
}

TEST(AptStar, EllipticalNeighboursChangeTheSearchAndStayCorrect) {
  auto scene = square(0.1, 0.5, 0.9, 0.5, {{0.30, 0.15, 0.40, 0.85}, {0.60, 0.00, 0.70, 0.45}});
  const PlanResult ball = run("apt", scene->problem, 4, 30, [](PlannerSettings& s) { s.apt.elliptical_neighbours = false; });
  const PlanResult prolate = run("apt", scene->problem, 4, 30);
  ASSERT_TRUE(prolate.success);
  EXPECT_TRUE(prolate.path_valid_exact);
  EXPECT_NE(ball.counters.edges_considered, prolate.counters.edges_considered);
}

}  // namespace
}  // namespace ritstar

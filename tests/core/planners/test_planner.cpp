// One abstract suite that every registered planner must pass (the habit of Drake's
// collision-checker suites): free space, a few-box 2-D scene against a visibility-graph optimum
// (tests/support/reference_optimum.hpp, which also holds the 3-D one of test_reference_optimum.cpp),
// monotone best cost, exact collision-freedom, a-posteriori costs and bit-identical results. The
// planners come from core's registry (core/planners/registry.hpp), with their published defaults.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "core/evaluation/path_cost.hpp"
#include "tests/support/box_problems.hpp"
#include "tests/support/planner_registry.hpp"
#include "tests/support/reference_optimum.hpp"

namespace ritstar {
namespace {

using test_support::make_planner;
using test_support::planner_entry;

using test_support::BoxProblem;
using test_support::segment_enters_box;
using test_support::visibility_graph_optimum;
using Box2 = test_support::Rect;

std::unique_ptr<BoxProblem> make_problem(const VectorX& lower, const VectorX& upper, const VectorX& start,
                                         const VectorX& goal, const MatrixX& g, const std::vector<Box2>& boxes,
                                         double beta = 0.0) {
  return test_support::make_box_problem(lower, upper, start, goal, g, boxes, beta);
}

VectorX vec(std::initializer_list<double> values) {
  VectorX v(static_cast<int>(values.size()));
  int i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

std::vector<Box2> few_boxes() {
  return {{0.30, 0.15, 0.40, 0.85}, {0.60, 0.00, 0.70, 0.45}, {0.60, 0.55, 0.70, 1.00}};
}

class EveryPlanner : public ::testing::TestWithParam<std::string> {
 protected:
  PlanResult plan(const Problem& problem, std::uint64_t seed, int batches, int threads = 1,
                  CarmScaleMode carm_scale = CarmScaleMode::kAutomatic, int edge_batch = 0) {
    PlannerSettings settings = planner_entry(GetParam()).defaults;
    settings.max_batches = batches;
    settings.bit.threads = threads;
    settings.bit.edge_batch = edge_batch;
    settings.carm.scale = carm_scale;
    // Batch budgets only: under a loaded machine a wall-clock limit would make the outcome depend
    // on timing.
    settings.time_limit_s = 1e9;
    auto planner = make_planner(planner_entry(GetParam()), settings);
    return planner->solve(problem, seed);
  }
};

TEST_P(EveryPlanner, FreeSpaceConstantMetricReachesTheStraightLineCost) {
  MatrixX g(3, 3);
  g << 2.0, 0.3, 0.1, 0.3, 1.5, -0.2, 0.1, -0.2, 3.0;
  auto p = make_problem(vec({0, 0, 0}), vec({1, 1, 1}), vec({0.1, 0.2, 0.3}), vec({0.9, 0.7, 0.8}), g, {});
  const VectorX delta = p->problem.goal - p->problem.start;
  const double optimum = std::sqrt(delta.dot(g * delta));
  const PlanResult r = plan(p->problem, 60, 100);
  ASSERT_TRUE(r.success);
  EXPECT_LE(r.final_cost, optimum * 1.01);
  EXPECT_GE(r.final_cost, optimum * (1.0 - 1e-12));
}

TEST_P(EveryPlanner, ConvergesToTheVisibilityGraphOptimumAmongBoxes) {
  const auto boxes = few_boxes();
  auto p = make_problem(vec({0, 0}), vec({1, 1}), vec({0.1, 0.5}), vec({0.9, 0.5}), MatrixX::Identity(2, 2), boxes);
  const double optimum = visibility_graph_optimum(p->problem.start, p->problem.goal, boxes);
  ASSERT_GT(optimum, 0.85);  // the boxes force a real detour
  const PlanResult r = plan(p->problem, 61, 200);
  ASSERT_TRUE(r.success);
  EXPECT_GE(r.final_cost, optimum * (1.0 - 1e-9));
  EXPECT_LE(r.final_cost, optimum * 1.02) << "optimum " << optimum;
}

// Baselines keep Euclidean informed sets scaled by sqrt(lambda_min): with every eigenvalue of G
// below 1 an unscaled Euclidean set would exclude the optimum and the planner would stall.
TEST_P(EveryPlanner, StaysAdmissibleWhenTheMetricHasEigenvaluesBelowOne) {
  const auto boxes = few_boxes();
  const double scale = 0.25;
  auto p = make_problem(vec({0, 0}), vec({1, 1}), vec({0.1, 0.5}), vec({0.9, 0.5}), scale * MatrixX::Identity(2, 2), boxes);
  const double optimum = std::sqrt(scale) * visibility_graph_optimum(p->problem.start, p->problem.goal, boxes);
  const PlanResult r = plan(p->problem, 62, 200);
  ASSERT_TRUE(r.success);
  EXPECT_LE(r.final_cost, optimum * 1.03) << "optimum " << optimum;

  MatrixX g(3, 3);
  g << 0.3, 0.05, 0.0, 0.05, 0.2, 0.0, 0.0, 0.0, 0.6;
  auto free = make_problem(vec({0, 0, 0}), vec({1, 1, 1}), vec({0.1, 0.2, 0.3}), vec({0.9, 0.7, 0.8}), g, {});
  const VectorX delta = free->problem.goal - free->problem.start;
  const PlanResult f = plan(free->problem, 63, 100);
  ASSERT_TRUE(f.success);
  EXPECT_LE(f.final_cost, std::sqrt(delta.dot(g * delta)) * 1.01);
}

TEST_P(EveryPlanner, BestCostNeverIncreasesAndPathsAreCollisionFree) {
  const auto boxes = few_boxes();
  auto p = make_problem(vec({0, 0}), vec({1, 1}), vec({0.1, 0.5}), vec({0.9, 0.5}), MatrixX::Identity(2, 2), boxes);
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const PlanResult r = plan(p->problem, seed, 40);
    ASSERT_TRUE(r.success);
    ASSERT_FALSE(r.progress.empty());
    for (std::size_t i = 1; i < r.progress.size(); ++i) {
      EXPECT_LE(r.progress[i].best_cost, r.progress[i - 1].best_cost);
      EXPECT_GE(r.progress[i].time_s, r.progress[i - 1].time_s);
    }
    EXPECT_EQ(r.progress.back().best_cost, r.final_cost);
    EXPECT_EQ(r.progress.front().best_cost, r.initial_cost);
    EXPECT_TRUE(r.path_valid_exact);
    // Independently of Embree: no segment enters a box, and the ends are the query's.
    ASSERT_GE(r.path.size(), 2u);
    for (std::size_t i = 0; i + 1 < r.path.size(); ++i)
      for (const auto& b : boxes) EXPECT_FALSE(segment_enters_box(r.path.at(i), r.path.at(i + 1), b, 0.0));
    EXPECT_EQ(r.path.at(0)[0], 0.1);
    EXPECT_EQ(r.path.at(r.path.size() - 1)[0], 0.9);
    // The reported cost is recomputed under the base metric.
    EXPECT_NEAR(r.final_cost, path_cost(*p->problem.metric, r.path), 1e-12);
  }
}

TEST_P(EveryPlanner, SameSeedGivesIdenticalResults) {
  const auto boxes = few_boxes();
  auto p = make_problem(vec({0, 0}), vec({1, 1}), vec({0.1, 0.5}), vec({0.9, 0.5}), MatrixX::Identity(2, 2), boxes);
  const PlanResult a = plan(p->problem, 5, 30);
  const PlanResult b = plan(p->problem, 5, 30);
  const PlanResult c = plan(p->problem, 6, 30);
  EXPECT_EQ(a.final_cost, b.final_cost);
  EXPECT_EQ(a.path.waypoints, b.path.waypoints);
  EXPECT_EQ(a.counters.edges_considered, b.counters.edges_considered);
  EXPECT_EQ(a.counters.collision_checks, b.counters.collision_checks);
  EXPECT_NE(a.path.waypoints, c.path.waypoints);
}

void expect_same_counts(const Counters& a, const Counters& b) {
  EXPECT_EQ(a.batches, b.batches);
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_EQ(a.samples_rejected, b.samples_rejected);
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.edges_considered, b.edges_considered);
  EXPECT_EQ(a.rejected_l1, b.rejected_l1);
  EXPECT_EQ(a.rejected_l2, b.rejected_l2);
  EXPECT_EQ(a.rejected_l3, b.rejected_l3);
  EXPECT_EQ(a.rejected_collision, b.rejected_collision);
  EXPECT_EQ(a.collision_checks, b.collision_checks);
  EXPECT_EQ(a.neighbour_queries, b.neighbour_queries);
  EXPECT_EQ(a.rewirings, b.rewirings);
  EXPECT_EQ(a.carm_updates, b.carm_updates);
  EXPECT_EQ(a.collision_points, b.collision_points);
  EXPECT_EQ(a.pruned_vertices, b.pruned_vertices);
}

// Threads inside one run (settings.bit.threads: RIT*/BIT* prepare queued edges in parallel) change
// nothing but the timings, with CARM interpolated and exact alike.
void expect_same_run(const PlanResult& one, const PlanResult& other) {
  EXPECT_EQ(one.final_cost, other.final_cost);
  EXPECT_EQ(one.initial_cost, other.initial_cost);
  EXPECT_EQ(one.path.waypoints, other.path.waypoints);
  ASSERT_EQ(one.progress.size(), other.progress.size());
  for (std::size_t i = 0; i < one.progress.size(); ++i) EXPECT_EQ(one.progress[i].best_cost, other.progress[i].best_cost);
  expect_same_counts(one.counters, other.counters);
}

TEST_P(EveryPlanner, SameResultsAtOneAndTwoThreadsInsideARun) {
  // Only the batch-informed family has a threads setting (the others are single-threaded).
  if (planner_entry(GetParam()).family != PlannerFamily::kBatchInformed) GTEST_SKIP() << "no threads setting";
  const auto boxes = few_boxes();
  // A radial field on a diagonal base: the cache is a full diagonal grid, so a batch of queued
  // edges goes through the SIMD cascade kernels (MetricCache::has_simd_forms) while one edge at
  // a time goes through the scalar path, and the two must agree.
  auto p = make_problem(vec({0, 0}), vec({1, 1}), vec({0.1, 0.5}), vec({0.9, 0.5}), MatrixX::Identity(2, 2), boxes,
                        2.0);
  for (const CarmScaleMode mode : {CarmScaleMode::kAutomatic, CarmScaleMode::kExact}) {
    SCOPED_TRACE(std::string("carm.scale ") + carm_scale_mode_name(mode));
    const PlanResult one = plan(p->problem, 7, 40, 1, mode);  // one edge at a time
    ASSERT_TRUE(one.success);
    {
      SCOPED_TRACE("threads 2");
      expect_same_run(one, plan(p->problem, 7, 40, 2, mode));
    }
    {
      // More than one of prepare_costs' blocks of 16, and a remainder.
      SCOPED_TRACE("one thread, edge_batch 37");
      expect_same_run(one, plan(p->problem, 7, 40, 1, mode, 37));
    }
  }
}

// Every planner of ours. OMPL's planners (the ompl_* validation references) have their own
// tests in tests/experiments/app/test_ompl_bridge.cpp: they run at OMPL's speed, minutes for this suite.
std::vector<std::string> planner_names() {
  std::vector<std::string> names;
  for (const auto& entry : core_planners()) names.push_back(entry.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Planners, EveryPlanner, ::testing::ValuesIn(planner_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace ritstar

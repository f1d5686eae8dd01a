// The k-nearest form of the connection rule (issue 13, "Neighbours in 14-D"; NeighbourConnection in
// core/planners/settings.hpp) on the batch planners whose default is the r-disc: RIT*/BIT* with
// connection = k_nearest, APT* with apt.connection = k_nearest (AIT* and EIT* run on OMPL's
// k-nearest graph by default, so the EveryPlanner suite of test_planner.cpp covers them). Each solves the few-box scene with exactly valid paths whose costs are the base metric's,
// a seed gives one result (at one and two threads inside a run for RIT*/BIT*), and RIT*/BIT*'s
// queries list exactly min(k, live states) states. The r-disc default is checked against the build
// before the change by scripts/results-snapshot.sh and scripts/compare-results.py (bench/README.md).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/evaluation/path_cost.hpp"
#include "core/model/error.hpp"
#include "core/search/planning_support.hpp"
#include "core/search/sampler.hpp"
#include "tests/support/box_problems.hpp"
#include "tests/support/planner_registry.hpp"
#include "tests/support/reference_optimum.hpp"
#include "tests/support/same_run.hpp"

namespace ritstar {
namespace {

using test_support::make_planner;
using test_support::planner_entry;
using test_support::vec;

std::vector<test_support::Rect> few_boxes() {
  return {{0.30, 0.15, 0.40, 0.85}, {0.60, 0.00, 0.70, 0.45}, {0.60, 0.55, 0.70, 1.00}};
}

std::unique_ptr<test_support::BoxProblem> box_scene() {
  return test_support::make_box_problem(vec({0, 0}), vec({1, 1}), vec({0.1, 0.5}), vec({0.9, 0.5}),
                                        MatrixX::Identity(2, 2), few_boxes());
}

// The planner's published defaults with its k-nearest graph and a batch budget only.
PlannerSettings k_nearest_settings(const std::string& planner, int batches) {
  PlannerSettings s = planner_entry(planner).defaults;
  s.bit.connection = NeighbourConnection::kKNearest;
  s.apt.connection = NeighbourConnection::kKNearest;
  s.apt.elliptical_neighbours = false;  // it deforms the r-disc (AptSettings::validate)
  s.max_batches = batches;
  s.time_limit_s = 1e9;
  return s;
}

PlanResult solve(const std::string& planner, const PlannerSettings& settings, const Problem& problem,
                 std::uint64_t seed) {
  return make_planner(planner_entry(planner), settings)->solve(problem, seed);
}

class KNearestConnection : public ::testing::TestWithParam<std::string> {};

TEST_P(KNearestConnection, SolvesTheBoxSceneWithValidPathsAndRecomputedCosts) {
  auto p = box_scene();
  const double optimum = test_support::visibility_graph_optimum(p->problem.start, p->problem.goal, few_boxes());
  // APT*'s runs take seconds (AIT*/EIT*'s search): one seed there.
  const std::uint64_t seeds = planner_entry(GetParam()).family == PlannerFamily::kBatchInformed ? 2 : 1;
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const PlanResult r = solve(GetParam(), k_nearest_settings(GetParam(), 100), p->problem, seed);
    ASSERT_TRUE(r.success);
    EXPECT_TRUE(r.path_valid_exact);
    EXPECT_TRUE(path_is_valid_exact(p->problem, r.path));
    for (std::size_t i = 0; i + 1 < r.path.size(); ++i)
      for (const auto& b : few_boxes()) EXPECT_FALSE(test_support::segment_enters_box(r.path.at(i), r.path.at(i + 1), b, 0.0));
    EXPECT_NEAR(r.final_cost, path_cost(*p->problem.metric, r.path), 1e-12);
    EXPECT_GE(r.final_cost, optimum * (1.0 - 1e-9));
    EXPECT_LE(r.final_cost, optimum * 1.05) << "optimum " << optimum;
    for (std::size_t i = 1; i < r.progress.size(); ++i) EXPECT_LE(r.progress[i].best_cost, r.progress[i - 1].best_cost);
  }
}

TEST_P(KNearestConnection, SameSeedGivesTheSameRunAtOneAndTwoThreads) {
  // A radial field, as EveryPlanner's thread test has it: batches of queued edges go through the
  // SIMD cascade, one edge at a time through the scalar path.
  auto p = test_support::make_box_problem(vec({0, 0}), vec({1, 1}), vec({0.1, 0.5}), vec({0.9, 0.5}),
                                          MatrixX::Identity(2, 2), few_boxes(), 2.0);
  PlannerSettings settings = k_nearest_settings(GetParam(), 30);
  const PlanResult one = solve(GetParam(), settings, p->problem, 7);
  ASSERT_TRUE(one.success);
  test_support::expect_same_run(one, solve(GetParam(), settings, p->problem, 7));
  EXPECT_NE(one.path.waypoints, solve(GetParam(), settings, p->problem, 8).path.waypoints);
  if (planner_entry(GetParam()).family != PlannerFamily::kBatchInformed) return;  // no threads setting
  settings.bit.threads = 2;
  test_support::expect_same_run(one, solve(GetParam(), settings, p->problem, 7));
  settings.bit.threads = 1;
  settings.bit.edge_batch = 37;
  test_support::expect_same_run(one, solve(GetParam(), settings, p->problem, 7));
}

// rit_no_carm is RIT* without CARM's whitening updates.
INSTANTIATE_TEST_SUITE_P(BatchPlanners, KNearestConnection, ::testing::Values("rit", "rit_no_carm", "bit", "apt"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

// In the first batch every live state is new (the start, the goal and the B samples), so each is
// queried exactly once (the samples by query_new_samples, the start by its expansion) and
// neighbours_listed sums one list per live state. Each list holds min(k, live) states, itself
// included: k of them with B = 100 (in 2-D k = 19 of 102 for RIT*, 21 for BIT*, whose
// radius_factor is 1.1), all of them with B = 5 (k = 8 or 9 > 7).
TEST(KNearestConnectionCount, EachQueryListsTheMinimumOfKAndTheLiveStates) {
  auto p = box_scene();
  for (const std::string planner : {"rit", "bit"}) {
    for (const int batch : {100, 5}) {
      SCOPED_TRACE(planner + ", B = " + std::to_string(batch));
      PlannerSettings s = k_nearest_settings(planner, 1);
      s.batch_size = batch;
      const PlanResult r = solve(planner, s, p->problem, 3);
      const std::size_t live = static_cast<std::size_t>(batch) + 2;
      const double factor = s.bit.k_factor * s.radius_factor;
      const std::size_t k = connection_k(2, live, factor);
      EXPECT_EQ(k, static_cast<std::size_t>(std::ceil(factor * std::exp(1.0) * 1.5 * std::log(double(live)))));
      EXPECT_EQ(r.counters.samples, static_cast<std::uint64_t>(batch));
      EXPECT_EQ(r.counters.neighbours_listed, live * std::min(k, live));
    }
  }
  // k_factor and radius_factor scale k alike.
  PlannerSettings s = k_nearest_settings("bit", 1);
  s.bit.k_factor = 2.0;
  s.radius_factor = 0.5;  // BIT*'s default is 1.1
  const PlanResult same = solve("bit", s, p->problem, 3);
  EXPECT_EQ(same.counters.neighbours_listed, 102u * connection_k(2, 102, 1.0));
  s.radius_factor = 1.0;
  const PlanResult doubled = solve("bit", s, p->problem, 3);
  EXPECT_EQ(doubled.counters.neighbours_listed, 102u * connection_k(2, 102, 2.0));
}

// APT* on EIT*'s k-nearest graph without its two modules is EIT* (OMPL's default graph), bit for
// bit; with the elliptical module on it is refused, as that module stretches an r-ball.
TEST(KNearestConnectionApt, WithoutItsModulesIsEitStar) {
  auto p = box_scene();
  PlannerSettings apt = k_nearest_settings("apt", 20);
  apt.apt.adaptive_batch_size = false;
  PlannerSettings eit = planner_entry("eit").defaults;
  eit.max_batches = 20;
  eit.time_limit_s = 1e9;
  ASSERT_TRUE(eit.eit.use_k_nearest);
  test_support::expect_same_run(solve("apt", apt, p->problem, 4), solve("eit", eit, p->problem, 4));
  apt.apt.elliptical_neighbours = true;
  EXPECT_THROW(make_planner(planner_entry("apt"), apt), InputError);
  PlannerSettings bad = k_nearest_settings("rit", 1);
  bad.bit.k_factor = 0.0;
  EXPECT_THROW(make_planner(planner_entry("rit"), bad), InputError);
}

}  // namespace
}  // namespace ritstar

// RIT* and BIT* (core/planners/batch_informed_trees.hpp) specifics the shared EveryPlanner suite
// (test_planner.cpp) does not cover: the cascade's deflation on the manipulator scenes.
#include <gtest/gtest.h>

#include <string>

#include "experiments/app/planners.hpp"
#include "experiments/scenes/environment.hpp"
#include "tests/support/robot_scenes.hpp"

namespace ritstar {
namespace {

using test_support::EnvCase;
using test_support::kManipulatorScenes;

class ManipulatorEnvironment : public ::testing::TestWithParam<EnvCase> {};

// The deflation changes which level rejects an edge, never which edges are rejected: RIT* and
// BIT* find the same paths at the same costs under both (the edge counters may differ).
TEST_P(ManipulatorEnvironment, SamePathsUnderBothDeflations) {
  auto env = load_builtin_environment(GetParam().name);
  for (const std::string name : {"rit", "bit"}) {
    SCOPED_TRACE(name);
    const PlannerSpec& spec = find_planner(name);
    PlanResult results[2];
    int k = 0;
    for (const char* deflation : {"directional", "eigenvalues"}) {
      const PlannerSettings settings = resolve_settings(
          spec, *env, {{"max_batches", "8"}, {"time_limit", "1e9"}, {"cascade_deflation", deflation}});
      results[k++] = make_planner(spec, settings)->solve(env->problem, 61);
    }
    EXPECT_EQ(results[0].success, results[1].success);
    EXPECT_EQ(results[0].final_cost, results[1].final_cost);
    EXPECT_EQ(results[0].path.waypoints, results[1].path.waypoints);
    ASSERT_EQ(results[0].progress.size(), results[1].progress.size());
    for (std::size_t i = 0; i < results[0].progress.size(); ++i)
      EXPECT_EQ(results[0].progress[i].best_cost, results[1].progress[i].best_cost);
  }
}

// The cascade's certified bounds (cascade_bound_segments) only move rejections to an earlier
// level: with CARM updating within the run, RIT* and BIT* return the same paths, costs and
// progress with the bounds off, with the whole edge's bound and with eight pieces, and the same
// edges are considered, rejected (at some level) and found in collision.
TEST_P(ManipulatorEnvironment, SamePathsWithAndWithoutTheCertifiedBounds) {
  auto env = load_builtin_environment(GetParam().name);
  for (const std::string name : {"rit", "bit"}) {
    SCOPED_TRACE(name);
    const PlannerSpec& spec = find_planner(name);
    std::vector<PlanResult> results;
    for (const char* segments : {"0", "1", "8"}) {
      const PlannerSettings settings = resolve_settings(spec, *env,
                                                        {{"max_batches", "8"},
                                                         {"time_limit", "1e9"},
                                                         {"carm.update_every", "3"},
                                                         {"cascade_bound_segments", segments}});
      results.push_back(make_planner(spec, settings)->solve(env->problem, 61));
    }
    const auto rejected = [](const Counters& c) { return c.rejected_l1 + c.rejected_l2 + c.rejected_l3; };
    EXPECT_EQ(results[0].counters.rejected_by_bound, 0u);
    EXPECT_GT(results[2].counters.rejected_by_bound, 0u);
    for (std::size_t k = 1; k < results.size(); ++k) {
      SCOPED_TRACE(k);
      EXPECT_EQ(results[0].success, results[k].success);
      EXPECT_EQ(results[0].final_cost, results[k].final_cost);
      EXPECT_EQ(results[0].path.waypoints, results[k].path.waypoints);
      EXPECT_EQ(results[0].counters.edges_considered, results[k].counters.edges_considered);
      EXPECT_EQ(rejected(results[0].counters), rejected(results[k].counters));
      EXPECT_EQ(results[0].counters.rejected_collision, results[k].counters.rejected_collision);
      EXPECT_EQ(results[0].counters.carm_updates, results[k].counters.carm_updates);
      ASSERT_EQ(results[0].progress.size(), results[k].progress.size());
      for (std::size_t i = 0; i < results[0].progress.size(); ++i)
        EXPECT_EQ(results[0].progress[i].best_cost, results[k].progress[i].best_cost);
    }
    // Each finer bound reaches L3 with no more edges.
    EXPECT_GE(results[0].counters.rejected_l3, results[1].counters.rejected_l3);
    EXPECT_GE(results[1].counters.rejected_l3, results[2].counters.rejected_l3);
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, ManipulatorEnvironment, ::testing::ValuesIn(kManipulatorScenes),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace ritstar

// Descendant re-sorting in RIT*/BIT* (Search::connect in core/planners/batch_informed_trees.cpp):
// after a rewiring, the rewired vertex's descendants are requeued with their lowered keys.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "core/evaluation/path_cost.hpp"
#include "experiments/app/planners.hpp"
#include "experiments/scenes/environment.hpp"
#include "tests/support/same_run.hpp"

namespace ritstar {
namespace {

PlanResult run(const std::string& planner, const std::string& scene, std::uint64_t seed, const KeyValues& extra) {
  auto env = load_builtin_environment(scene);
  const PlannerSpec& spec = find_planner(planner);
  KeyValues overrides = {{"max_batches", "40"}, {"time_limit", "1e9"}};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return make_planner(spec, resolve_settings(spec, *env, overrides))->solve(env->problem, seed);
}

// The case itself. Without re-sorting, batches end with vertices whose key g + h_hat is below
// c_best but which were never expanded at their current cost (descendants of rewired vertices,
// dropped with their stale keys when the queues were cleared: their edges to that batch's
// samples are never considered). With it, no batch ends so, the re-sorting happens, it changes
// the search, and every answer is still a valid path whose reported cost is its own.
TEST(DescendantResorting, NoVertexBelowTheBestCostIsLeftUnexpanded) {
  std::uint64_t left_without = 0;
  int differing = 0;
  for (const std::string planner : {"bit", "rit_no_carm", "rit"}) {
    for (const std::string scene : {"random_world_2d", "diagonal_3d"}) {
      for (std::uint64_t seed = 60; seed <= 61; ++seed) {
        SCOPED_TRACE(planner + " " + scene + " seed " + std::to_string(seed));
        const PlanResult off = run(planner, scene, seed, {{"resort_descendants", "false"}});
        const PlanResult on = run(planner, scene, seed, {});
        EXPECT_EQ(off.counters.resorted_vertices, 0u);
        left_without += off.counters.unexpanded_vertices;
        EXPECT_GT(on.counters.resorted_vertices, 0u);
        EXPECT_EQ(on.counters.unexpanded_vertices, 0u);
        differing += on.final_cost != off.final_cost || on.counters.edges_considered != off.counters.edges_considered;
        ASSERT_TRUE(on.success);
        EXPECT_TRUE(on.path_valid_exact);
        EXPECT_EQ(on.progress.back().best_cost, on.final_cost);
        for (std::size_t i = 1; i < on.progress.size(); ++i)
          EXPECT_LE(on.progress[i].best_cost, on.progress[i - 1].best_cost);
        auto env = load_builtin_environment(scene);
        EXPECT_NEAR(on.final_cost, path_cost(*env->problem.metric, on.path), 1e-12);
        // Under these scenes' constant metrics the planner's own cost of its tree path is the base
        // cost (CARM only inflates it, s >= 1); the reported cost is never above it.
        EXPECT_LE(on.final_cost, on.final_internal_cost * (1.0 + 1e-12));
      }
    }
  }
  EXPECT_GT(left_without, 0u);
  EXPECT_GT(differing, 0);
}

// Off reproduces the search before the fix bit for bit. The expected values are those of main at
// d4e5e73 (before re-sorting existed), from
//   ritstar bench --envs random_world_2d,diagonal_3d,varying_3d --planners rit,bit,rit_no_carm
//     --trials 2 --max-batches 40 --time-limit 1000
// (the batch-limited runs of scripts/results-snapshot.sh; /work/baseline-main/planners/trials.csv,
// columns c_final, edges_considered, rewirings, vertices, neighbour_queries, path_waypoints).
TEST(DescendantResorting, OffReproducesTheSearchBeforeIt) {
  struct Expected {
    const char* planner;
    const char* scene;
    std::uint64_t seed;
    double c_final;
    std::uint64_t edges_considered, rewirings, vertices, neighbour_queries;
    std::size_t waypoints;
  };
  const Expected cases[] = {
      {"bit", "random_world_2d", 60, 0.9020072597945643, 3895, 848, 1886, 36661, 24},
      {"rit", "diagonal_3d", 61, 1.4801818558150495, 38737, 2288, 1691, 32290, 10},
      {"rit_no_carm", "varying_3d", 60, 1.545742584089235, 67277, 2916, 1945, 38500, 12},
  };
  for (const Expected& e : cases) {
    SCOPED_TRACE(std::string(e.planner) + " " + e.scene);
    const PlanResult r = run(e.planner, e.scene, e.seed, {{"resort_descendants", "false"}});
    EXPECT_EQ(r.final_cost, e.c_final);
    EXPECT_EQ(r.counters.edges_considered, e.edges_considered);
    EXPECT_EQ(r.counters.rewirings, e.rewirings);
    EXPECT_EQ(r.counters.vertices, e.vertices);
    EXPECT_EQ(r.counters.neighbour_queries, e.neighbour_queries);
    EXPECT_EQ(r.path.size(), e.waypoints);
  }
}

// With re-sorting on, the same seed gives the same search at any thread count.
TEST(DescendantResorting, SameResultsAtAnyThreadCount) {
  for (const std::string planner : {"rit", "bit"}) {
    SCOPED_TRACE(planner);
    const PlanResult one = run(planner, "diagonal_3d", 60, {{"threads", "1"}});
    ASSERT_GT(one.counters.resorted_vertices, 0u);
    for (const char* threads : {"2", "3"}) {
      SCOPED_TRACE(threads);
      const PlanResult many = run(planner, "diagonal_3d", 60, {{"threads", threads}});
      test_support::expect_same_run(many, one);
    }
  }
}

}  // namespace
}  // namespace ritstar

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

INSTANTIATE_TEST_SUITE_P(Robots, ManipulatorEnvironment, ::testing::ValuesIn(kManipulatorScenes),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace ritstar

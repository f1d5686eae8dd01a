// The OMPL bridge (ompl_adapter/ompl_bridge.hpp). With OMPL: every ompl_* planner solves free space
// and a few-box scene, its path passes our exact check and an independent slab test, its reported
// cost is our base-metric path cost, its progress and counters are recorded, both budgets stop it
// and one seed gives one result on any thread. Without OMPL: the names fail with exit code 2 and
// a message that says what to install.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <string>
#include <thread>

#include "core/model/error.hpp"
#include "ompl_adapter/ompl_bridge.hpp"
#include "experiments/app/planners.hpp"
#include "tests/support/binary_runner.hpp"

#ifdef RITSTAR_HAVE_OMPL
#include <algorithm>
#include <cmath>
#include <memory>

#include "core/evaluation/path_cost.hpp"
#include "tests/support/box_problems.hpp"
#endif

namespace ritstar {
namespace {

#ifdef RITSTAR_HAVE_OMPL

using test_support::Rect;
using Scene = test_support::BoxProblem;

std::unique_ptr<Scene> build_scene(const std::vector<double>& start, const std::vector<double>& goal,
                                   const MatrixX& g, std::vector<Rect> rects) {
  const int d = static_cast<int>(start.size());
  return test_support::make_box_problem(VectorX::Zero(d), VectorX::Ones(d), Eigen::Map<const VectorX>(start.data(), d),
                                   Eigen::Map<const VectorX>(goal.data(), d), g, std::move(rects), 0.0,
                                   "ompl_bridge_test");
}

std::unique_ptr<Scene> free_space_3d(MatrixX& g) {
  g.resize(3, 3);
  g << 2.0, 0.3, 0.1, 0.3, 1.5, -0.2, 0.1, -0.2, 3.0;
  return build_scene({0.1, 0.2, 0.3}, {0.9, 0.7, 0.8}, g, {});
}

std::unique_ptr<Scene> few_boxes_2d() {
  return build_scene({0.1, 0.5}, {0.9, 0.5}, MatrixX::Identity(2, 2),
                     {{0.30, 0.15, 0.40, 0.85}, {0.60, 0.00, 0.70, 0.45}, {0.60, 0.55, 0.70, 1.00}});
}

// Independently of Embree: points every 1e-4 along the segment stay out of the rectangle's
// interior (shrunk by 1e-9, so paths may touch its boundary).
bool enters_interior(const double* a, const double* b, const Rect& r) {
  const int steps = std::max(1, static_cast<int>(std::ceil(std::hypot(b[0] - a[0], b[1] - a[1]) / 1e-4)));
  for (int k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    const double x = a[0] + t * (b[0] - a[0]), y = a[1] + t * (b[1] - a[1]);
    if (x > r.x0 + 1e-9 && x < r.x1 - 1e-9 && y > r.y0 + 1e-9 && y < r.y1 - 1e-9) return true;
  }
  return false;
}

PlanResult plan(const std::string& name, const Problem& problem, std::uint64_t seed, int batches,
                double time_limit = 60.0) {
  PlannerSettings settings = find_planner(name).defaults;
  settings.max_batches = batches;
  settings.time_limit_s = time_limit;
  return make_planner(find_planner(name), settings)->solve(problem, seed);
}

class OmplPlanner : public ::testing::TestWithParam<std::string> {};

TEST_P(OmplPlanner, SolvesFreeSpaceAtTheStraightLineCost) {
  MatrixX g;
  auto s = free_space_3d(g);
  const VectorX delta = s->problem.goal - s->problem.start;
  const double optimum = std::sqrt(delta.dot(g * delta));
  const PlanResult r = plan(GetParam(), s->problem, 3, 20);
  ASSERT_TRUE(r.success);
  EXPECT_TRUE(r.path_valid_exact);
  EXPECT_LE(r.final_cost, optimum * 1.01);
  EXPECT_GE(r.final_cost, optimum * (1.0 - 1e-12));
  EXPECT_NEAR(r.final_cost, path_cost(*s->problem.metric, r.path), 1e-12);
  // A constant metric: OMPL's own (GL-n) cost of its path is the base-metric cost.
  EXPECT_NEAR(r.final_internal_cost, r.final_cost, 1e-9 * r.final_cost);
}

TEST_P(OmplPlanner, SolvesTheFewBoxSceneWithCheckedAndRecostedPaths) {
  auto s = few_boxes_2d();
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const PlanResult r = plan(GetParam(), s->problem, seed, 10);
    ASSERT_TRUE(r.success) << "seed " << seed;
    EXPECT_TRUE(r.path_valid_exact);
    ASSERT_GE(r.path.size(), 3u);  // the boxes force a detour
    for (std::size_t i = 0; i + 1 < r.path.size(); ++i)
      for (const auto& rect : s->rects) EXPECT_FALSE(enters_interior(r.path.at(i), r.path.at(i + 1), rect));
    EXPECT_EQ(r.path.at(0)[0], 0.1);
    EXPECT_EQ(r.path.at(r.path.size() - 1)[0], 0.9);
    EXPECT_NEAR(r.final_cost, path_cost(*s->problem.metric, r.path), 1e-12);
    EXPECT_NEAR(r.final_internal_cost, r.final_cost, 1e-9 * r.final_cost);
    EXPECT_GT(r.final_cost, 0.8);  // longer than the blocked straight line
    // Progress came from the planner's intermediate solutions, not only the final path.
    ASSERT_FALSE(r.progress.empty());
    EXPECT_EQ(r.progress.front().best_cost, r.initial_cost);
    EXPECT_EQ(r.progress.back().best_cost, r.final_cost);
    EXPECT_TRUE(std::isfinite(r.time_to_first_s));
    EXPECT_LE(r.time_to_first_s, r.wall_s);
    for (std::size_t i = 1; i < r.progress.size(); ++i) EXPECT_LT(r.progress[i].best_cost, r.progress[i - 1].best_cost);
    // Counters are filled by our checker and objective.
    EXPECT_GT(r.counters.collision_checks, 0u);
    EXPECT_GT(r.counters.edges_considered, 0u);
    EXPECT_GT(r.counters.rejected_collision, 0u);
    EXPECT_GT(r.counters.samples, 0u);
    EXPECT_GT(r.counters.time_collision_s, 0.0);
  }
}

TEST_P(OmplPlanner, StopsAtTheBatchBudgetOrTheTimeLimit) {
  auto s = few_boxes_2d();
  const PlanResult batches = plan(GetParam(), s->problem, 4, 5);
  ASSERT_TRUE(batches.success);
  // T batches of B = 100 samples: the planner stops as batch T + 1 starts.
  EXPECT_GE(batches.counters.batches, 5u);
  EXPECT_LE(batches.counters.batches, 6u);
  EXPECT_LE(batches.counters.samples, 6u * 100u + 2u);

  // With a batch budget out of reach the time limit is the budget (`bench --time-limit`).
  const PlanResult timed = plan(GetParam(), s->problem, 4, 1000000, 0.2);
  EXPECT_GE(timed.wall_s, 0.2);
  EXPECT_LT(timed.wall_s, 0.7);
  EXPECT_LT(timed.counters.batches, 1000000u);
}

TEST_P(OmplPlanner, OneSeedOneResultOnAnyThread) {
  auto s = few_boxes_2d();
  const PlanResult a = plan(GetParam(), s->problem, 9, 10);
  PlanResult b, c;
  std::thread tb([&] { b = plan(GetParam(), s->problem, 9, 10); });
  std::thread tc([&] { c = plan(GetParam(), s->problem, 10, 10); });
  tb.join();
  tc.join();
  EXPECT_EQ(a.path.waypoints, b.path.waypoints);
  EXPECT_EQ(a.final_cost, b.final_cost);
  EXPECT_EQ(a.counters.collision_checks, b.counters.collision_checks);
  EXPECT_EQ(a.counters.edges_considered, b.counters.edges_considered);
  EXPECT_EQ(a.counters.samples, b.counters.samples);
  EXPECT_NE(a.path.waypoints, c.path.waypoints);
}

TEST_P(OmplPlanner, RefusesSettingsItCannotHonour) {
  PlannerSettings carm = find_planner(GetParam()).defaults;
  carm.carm.enabled = true;
  EXPECT_THROW(make_planner(find_planner(GetParam()), carm), InputError);
  PlannerSettings cascade = find_planner(GetParam()).defaults;
  cascade.cascade = true;
  EXPECT_THROW(make_planner(find_planner(GetParam()), cascade), InputError);
}

std::vector<std::string> ompl_names() {
  std::vector<std::string> names;
  for (const auto name : kOmplPlannerNames) names.emplace_back(name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Ompl, OmplPlanner, ::testing::ValuesIn(ompl_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

TEST(OmplRegistry, EveryNameIsRegisteredInTheOmplFamily) {
  for (const auto name : kOmplPlannerNames) {
    const PlannerSpec& spec = find_planner(std::string(name));
    EXPECT_EQ(spec.family, PlannerFamily::kOmpl);
    EXPECT_FALSE(spec.defaults.carm.enabled);
  }
}

#else  // no OMPL in this build

TEST(OmplUnavailable, NamesGiveAnInputErrorSayingWhatToInstall) {
  for (const auto name : kOmplPlannerNames) {
    try {
      find_planner(std::string(name));
      ADD_FAILURE() << name << " was found in a build without OMPL";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("not available in this build: install libompl-dev"), std::string::npos);
    }
  }
}

TEST(OmplUnavailable, BenchExitsWithCodeTwo) {
  const test_support::Outcome o = test_support::run_ritstar("bench --envs random_world_2d --planners ompl_bit --trials 1");
  ASSERT_NE(o.exit_code, -1);  // exited, not killed
  EXPECT_EQ(o.exit_code, 2);
}

#endif

}  // namespace
}  // namespace ritstar

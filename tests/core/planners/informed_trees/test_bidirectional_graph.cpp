// The graph AIT*, EIT* and APT* share (core/planners/informed_trees/bidirectional_graph.hpp): its edge
// queue and its random geometric graph.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/planners/informed_trees/bidirectional_graph.hpp"
#include "core/planners/settings.hpp"
#include "core/search/planning_support.hpp"
#include "tests/support/box_problems.hpp"

namespace ritstar {
namespace {

// A wall with one gap in the unit square (identity metric): the straight line is blocked.
std::unique_ptr<test_support::BoxProblem> wall_scene() {
  return test_support::make_box_problem(VectorX::Zero(2), VectorX::Ones(2), (VectorX(2) << 0.1, 0.5).finished(),
                                        (VectorX(2) << 0.9, 0.5).finished(), MatrixX::Identity(2, 2),
                                        {{0.45, 0.0, 0.55, 0.8}}, 0.0, "wall");
}

TEST(EdgeQueue, OrdersByKeyThenEdgeAndUpdatesInPlace) {
  EdgeQueue<std::array<double, 2>> q;
  q.reserve_states(5);
  EXPECT_TRUE(q.insert_or_update(0, 1, {2.0, 0.0}));
  EXPECT_TRUE(q.insert_or_update(3, 1, {1.0, 5.0}));
  EXPECT_TRUE(q.insert_or_update(2, 4, {1.0, 5.0}));
  EXPECT_EQ(q.size(), 3u);
  EXPECT_EQ(q.top().u, 2u);  // equal keys: the smaller source first
  EXPECT_FALSE(q.insert_or_update(0, 1, {0.5, 0.0}));  // an update, not a second entry
  EXPECT_EQ(q.size(), 3u);
  EXPECT_EQ(q.top().u, 0u);
  EXPECT_EQ(q.count_into(1), 2u);
  ASSERT_NE(q.find(3, 1), nullptr);
  EXPECT_EQ((*q.find(3, 1))[1], 5.0);
  EXPECT_EQ(q.find(1, 3), nullptr);  // directed
  q.erase(3, 1);
  EXPECT_EQ(q.sources_into(1), std::vector<std::uint32_t>{0});
  const auto first = q.pop();
  EXPECT_EQ(first.u, 0u);
  EXPECT_EQ(first.v, 1u);
  EXPECT_EQ(q.count_into(1), 0u);
  EXPECT_EQ(q.pop().v, 4u);
  EXPECT_TRUE(q.empty());
}

TEST(BidirectionalGraph, RggIsSymmetricWithOmplsNeighbourCount) {
  auto env = wall_scene();
  PlannerSettings s;
  s.batch_size = 200;
  RggSettings rgg;  // k-nearest, f = 1
  BidirectionalGraph graph(env->problem, s, rgg, 7, {});
  // Before any sample the graph is {start, goal}, connected (OMPL's first search).
  EXPECT_EQ(graph.neighbours(BidirectionalGraph::kStart), std::vector<std::uint32_t>{BidirectionalGraph::kGoal});
  graph.add_batch();
  ASSERT_EQ(graph.counters().samples, 200u);
  ASSERT_EQ(graph.size(), 202u);
  // k = ceil(f (e + e/d) log n) with n = 200 samples; the query returns the state itself too.
  const auto k = static_cast<std::size_t>(std::ceil((std::exp(1.0) + std::exp(1.0) / 2) * std::log(200.0)));
  for (std::uint32_t i = 0; i < graph.size(); ++i) {
    const auto& list = graph.neighbours(i);
    EXPECT_GE(list.size(), k - 1) << i;
    for (const std::uint32_t j : list) {
      EXPECT_NE(j, i);
      const auto& back = graph.neighbours(j);
      EXPECT_TRUE(std::binary_search(back.begin(), back.end(), i)) << i << " " << j;
    }
  }
  // The heuristic is scaled by sqrt(lambda_min) = 1 here: plain Euclidean distance.
  EXPECT_NEAR(graph.c_hat(BidirectionalGraph::kStart, BidirectionalGraph::kGoal), 0.8, 1e-12);
  EXPECT_EQ(graph.full_checks(BidirectionalGraph::kStart, BidirectionalGraph::kGoal), 16u);  // 0.8 / 0.05
}

// The k-nearest lists are kept from batch to batch (merged with the new states, pruned states
// dropped, queried again only when short): after every batch, including batches that prune
// after a solution, the graph must be the symmetric closure of a full k-nearest query over the
// live states, ties by (squared distance, id).
TEST(BidirectionalGraph, KeptNearestListsEqualAFullQueryEveryBatch) {
  auto env = wall_scene();
  PlannerSettings s;
  s.batch_size = 60;
  RggSettings rgg;  // k-nearest, f = 1
  BidirectionalGraph graph(env->problem, s, rgg, 11, {});
  std::size_t pruned_batches = 0;
  for (int batch = 0; batch < 12; ++batch) {
    if (batch == 4) graph.connect(BidirectionalGraph::kStart, BidirectionalGraph::kGoal, 1.3);  // a solution: pruning
    if (batch == 8) graph.connect(BidirectionalGraph::kStart, BidirectionalGraph::kGoal, 0.95);
    const auto pruned_before = graph.counters().pruned_vertices;
    graph.add_batch();
    if (graph.counters().pruned_vertices > pruned_before) ++pruned_batches;
    std::vector<std::uint32_t> live;
    for (std::uint32_t i = 0; i < graph.size(); ++i)
      if (graph.live(i)) live.push_back(i);
    const double n = static_cast<double>(live.size() - 2);
    const auto k = static_cast<std::size_t>(std::ceil((std::exp(1.0) + std::exp(1.0) / 2) * std::log(n)));
    std::vector<std::vector<std::uint32_t>> expected(graph.size());
    for (const std::uint32_t i : live) {
      std::vector<std::pair<double, std::uint32_t>> order;
      for (const std::uint32_t j : live)
        order.emplace_back(squared_distance(graph.coordinates(i), graph.coordinates(j), 2), j);
      std::sort(order.begin(), order.end());
      for (std::size_t m = 0; m < std::min(k, order.size()); ++m) {
        const std::uint32_t j = order[m].second;
        if (j == i) continue;
        expected[i].push_back(j);
        expected[j].push_back(i);
      }
    }
    for (const std::uint32_t i : live) {
      auto& e = expected[i];
      std::sort(e.begin(), e.end());
      e.erase(std::unique(e.begin(), e.end()), e.end());
      EXPECT_EQ(graph.neighbours(i), e) << "batch " << batch << " state " << i;
    }
  }
  EXPECT_GE(pruned_batches, 2u);  // the kept lists lost states
}

}  // namespace
}  // namespace ritstar

#pragma once
// Checks that two planner runs are the same search: the result, the path, the counters that the
// search's decisions determine (not the timings) and the progress trace, bit for bit.
#include <gtest/gtest.h>

#include "core/model/result.hpp"

namespace ritstar::test_support {

inline void expect_same_run(const PlanResult& a, const PlanResult& b) {
  ASSERT_EQ(a.success, b.success);
  EXPECT_EQ(a.final_cost, b.final_cost);
  EXPECT_EQ(a.final_internal_cost, b.final_internal_cost);
  EXPECT_EQ(a.path.waypoints, b.path.waypoints);
  EXPECT_EQ(a.counters.samples, b.counters.samples);
  EXPECT_EQ(a.counters.edges_considered, b.counters.edges_considered);
  EXPECT_EQ(a.counters.rejected_l1, b.counters.rejected_l1);
  EXPECT_EQ(a.counters.rewirings, b.counters.rewirings);
  EXPECT_EQ(a.counters.resorted_vertices, b.counters.resorted_vertices);
  EXPECT_EQ(a.counters.neighbour_queries, b.counters.neighbour_queries);
  EXPECT_EQ(a.counters.vertices, b.counters.vertices);
  ASSERT_EQ(a.progress.size(), b.progress.size());
  for (std::size_t i = 0; i < a.progress.size(); ++i) EXPECT_EQ(a.progress[i].best_cost, b.progress[i].best_cost);
}

}  // namespace ritstar::test_support
